# orientlab_platform — GL contexts. OSMesa is dlopened (never linked: it pulls in LLVM, ~50 ms at
# every start of the calculator); EGL is linked (cheap).
add_library(orientlab_platform STATIC
  allocator.cpp offscreen_context.cpp osmesa_context.cpp egl_context.cpp offscreen_render.cpp)
target_include_directories(orientlab_platform PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_include_directories(orientlab_platform PRIVATE ${OSMESA_INCLUDE_DIRS})
target_link_libraries(orientlab_platform PUBLIC orientlab_render PRIVATE PkgConfig::EGL orientlab_sys
                      orientlab_options)

# orientlab_platform_window — the interactive demo's GL context: a GLFW window (X11 / Wayland through GLFW).
add_library(orientlab_platform_window STATIC glfw_window.cpp)
target_include_directories(orientlab_platform_window PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(orientlab_platform_window PUBLIC orientlab_render PRIVATE orientlab_platform glfw
                      ${CMAKE_DL_LIBS} orientlab_options)
