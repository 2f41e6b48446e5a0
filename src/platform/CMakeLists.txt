# orientlab_platform — GL contexts. OSMesa is dlopened (never linked: it pulls in LLVM, ~50 ms at
# every start of the calculator); EGL is linked (cheap). The GLFW window lives here too.
add_library(orientlab_platform STATIC
  allocator.cpp offscreen_context.cpp osmesa_context.cpp egl_context.cpp offscreen_render.cpp)
target_include_directories(orientlab_platform PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_include_directories(orientlab_platform PRIVATE ${OSMESA_INCLUDE_DIRS})
target_link_libraries(orientlab_platform PUBLIC orientlab_render PRIVATE PkgConfig::EGL orientlab_sys
                      orientlab_options)
