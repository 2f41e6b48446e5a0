# One library per layer, added bottom-up; each may only link the layers below it.
#   sys      — operating-system helpers (run-time library loading), used by platform and image
#   pixels   — the RGBA8 image type (header-only), shared by render and image
#   orient   — the lecture's mathematics (header-first, no GL, no I/O)
#   measure  — the comparison criteria measured on the spot (compare and the comparison view)
#   scene    — scene state and its strict JSON form
#   render   — GL 3.3 core renderer (glad generated at build time), no window system
#   platform — GL contexts: OSMesa (dlopened), EGL surfaceless; the GLFW window (its own target)
#   image    — PNG I/O through OpenImageIO, in a plugin loaded only when images are written
#   app      — the interactive demo
#   cli      — the sub-commands: the calculator (orientlab_cli), render and golden (orientlab_cli_offscreen)
#   gl_module — the module orientlab-gl.so (window, render, golden) and the executable's loader for it
foreach(layer sys pixels orient measure scene render platform image app cli gl_module)
  add_subdirectory(${layer})
endforeach()

add_executable(orientlab main.cpp)
target_include_directories(orientlab PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# --version: the project version and the commit (cmake/version.cmake writes the header).
target_include_directories(orientlab PRIVATE ${PROJECT_BINARY_DIR}/generated)
# The calculator and the module loader only: `ldd build/orientlab` lists the C/C++ runtime and nothing else
# (tests/cli: cli.runtime_libraries_linked). --as-needed drops libdl, whose dlopen is in libc since glibc 2.34.
target_link_libraries(orientlab PRIVATE orientlab_options orientlab_cli orientlab_gl_loader)
target_link_options(orientlab PRIVATE -Wl,--as-needed)
add_dependencies(orientlab orientlab-gl orientlab-image)
