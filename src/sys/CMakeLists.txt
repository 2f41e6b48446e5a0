# orientlab_sys — operating-system helpers below every layer (no GL, no maths): run-time library loading, where modules are.
add_library(orientlab_sys STATIC dynamic_library.cpp module_path.cpp)
target_include_directories(orientlab_sys PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(orientlab_sys PUBLIC orientlab_options PRIVATE ${CMAKE_DL_LIBS})
