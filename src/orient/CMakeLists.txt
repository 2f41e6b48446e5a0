# orientlab_orient — the lecture's mathematics, header-only (templated on the scalar type).
# Include as #include "orient/orient.hpp" (or one header per concept).
add_library(orientlab_orient INTERFACE)
target_include_directories(orientlab_orient INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(orientlab_orient INTERFACE glm::glm orientlab_options)
