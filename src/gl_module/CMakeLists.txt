# orientlab-gl — the MODULE build/orientlab-gl.so: the window, `render` and `golden`, with everything they
# link (the app, ImGui, GLFW, the renderer and its contexts, the image loader). build/orientlab dlopens it
# only for those sub-commands, so the calculator's process maps no window system, GL, ImGui or OpenImageIO.
add_library(orientlab-gl MODULE entry.cpp)
set_target_properties(orientlab-gl PROPERTIES PREFIX "")
target_compile_definitions(orientlab-gl PRIVATE ORIENTLAB_GL_MODULE_EXPORT)
target_include_directories(orientlab-gl PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(orientlab-gl PRIVATE orientlab_options orientlab_app orientlab_cli_offscreen)
# The module's one exported symbol is its entry table; everything statically linked into it stays local,
# so nothing in it can be bound to (or by) another copy in the process.
target_link_options(orientlab-gl PRIVATE "-Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map")
if(NOT ORIENTLAB_SANITIZE)  # a symbol missing at link time, not at dlopen (the sanitizers' come from the executable)
  target_link_options(orientlab-gl PRIVATE "-Wl,--no-undefined")
endif()
set_target_properties(orientlab-gl PROPERTIES LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exports.map)

# The executable's side: finds the module and runs its entry points. Only orientlab_sys below it.
add_library(orientlab_gl_loader STATIC loader.cpp)
target_include_directories(orientlab_gl_loader PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(orientlab_gl_loader PUBLIC orientlab_options PRIVATE orientlab_sys)

install(TARGETS orientlab-gl LIBRARY DESTINATION ${ORIENTLAB_MODULE_INSTALL_DIR})
