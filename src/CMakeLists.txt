# One library per layer, added bottom-up; each may only link the layers below it.
#   sys      — operating-system helpers (run-time library loading), used by platform and image
#   orient   — the lecture's mathematics (header-first, no GL, no I/O)
#   measure  — the comparison criteria measured on the spot (compare and the comparison view)
#   scene    — scene state and its strict JSON form
#   render   — GL 3.3 core renderer (glad generated at build time), no window system
#   platform — GL contexts: OSMesa (dlopened), EGL surfaceless; the GLFW window (its own target)
#   image    — PNG I/O through OpenImageIO, in a plugin loaded only when images are written
#   app      — the interactive demo
#   cli      — the sub-commands
foreach(layer sys orient measure scene render platform image app cli)
  add_subdirectory(${layer})
endforeach()

add_executable(orientlab main.cpp)
target_include_directories(orientlab PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# --version: the project version and the commit (cmake/version.cmake writes the header).
target_include_directories(orientlab PRIVATE ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(orientlab PRIVATE orientlab_options orientlab_cli orientlab_app)
