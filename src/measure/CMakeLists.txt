# orientlab_measure — the lecture's comparison criteria measured on this machine (counted operations,
# timing loops, interpolation and integration figures). Only the math below it: both `orientlab compare`
# and the app's comparison view show these same figures.
add_library(orientlab_measure STATIC criteria.cpp)
target_include_directories(orientlab_measure PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(orientlab_measure PUBLIC orientlab_options orientlab_orient)
