# The browser front end (cmake/web.cmake): Dear ImGui from Debian's source package, the demo's app
# and views as on the desktop, and src/web/ in place of the desktop's window, offscreen panel and
# PNG writer. Output: build-web/web/ with index.html, orientlab.js and orientlab.wasm.
set(imgui_dir ${ORIENTLAB_IMGUI_SOURCE_DIR})
add_library(orientlab_web_imgui STATIC
  ${imgui_dir}/imgui.cpp ${imgui_dir}/imgui_draw.cpp ${imgui_dir}/imgui_tables.cpp ${imgui_dir}/imgui_widgets.cpp
  ${imgui_dir}/backends/imgui_impl_glfw.cpp ${imgui_dir}/backends/imgui_impl_opengl3.cpp)
target_include_directories(orientlab_web_imgui SYSTEM PUBLIC ${imgui_dir} ${imgui_dir}/backends)
target_compile_options(orientlab_web_imgui PRIVATE -w)  # third-party code, compiled as shipped

# The app's sources but its desktop front ends: window_main.cpp (the GLFW loop: main.cpp here),
# offscreen_panel.cpp (OSMesa) and screenshot.cpp (the image plugin: screenshot.cpp here).
set(app_dir ${PROJECT_SOURCE_DIR}/src/app)
file(GLOB lecture_sources CONFIGURE_DEPENDS ${app_dir}/lecture/*.cpp)
add_executable(orientlab_web
  main.cpp browser_window.cpp screenshot.cpp page_api.cpp png_scene.cpp
  ${app_dir}/arcball.cpp ${app_dir}/demo_model.cpp ${app_dir}/rep_state.cpp ${app_dir}/scene_bridge.cpp ${app_dir}/settings.cpp
  ${app_dir}/animate.cpp ${app_dir}/frame_cache.cpp ${app_dir}/frame_stats.cpp ${app_dir}/input.cpp
  ${app_dir}/options.cpp ${app_dir}/overlay.cpp ${app_dir}/panel.cpp ${app_dir}/panel_rep.cpp
  ${app_dir}/gimbal_wording.cpp ${app_dir}/number_text.cpp ${app_dir}/ui_sliders.cpp
  ${app_dir}/ui_text.cpp ${app_dir}/ui_wrapping.cpp ${app_dir}/state_dump.cpp ${app_dir}/ui_style.cpp ${app_dir}/layout.cpp
  ${app_dir}/canvas.cpp ${app_dir}/frame.cpp ${app_dir}/presentation.cpp ${app_dir}/imgui_context.cpp
  ${app_dir}/window_damage.cpp ${lecture_sources})
target_include_directories(orientlab_web PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(orientlab_web PRIVATE orientlab_options orientlab_orient orientlab_scene orientlab_sys
  orientlab_measure orientlab_render orientlab_render_scene orientlab_web_imgui
  glm::glm nlohmann_json::nlohmann_json CLI11::CLI11)
set(web_out ${CMAKE_BINARY_DIR}/web)
set(dejavu /usr/share/fonts/truetype/dejavu)  # at the desktop's path (ui_style.cpp): fonts-dejavu-core
set_target_properties(orientlab_web PROPERTIES OUTPUT_NAME orientlab SUFFIX .js RUNTIME_OUTPUT_DIRECTORY ${web_out})
# WebGL2 only (the renderer is GLSL ES 3.00); the page starts the program itself (page.js) with the
# URL's parameters as its options; the fonts come in the page's files, where ui_style.cpp reads them.
target_link_options(orientlab_web PRIVATE
  -sUSE_GLFW=3 -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2 -sALLOW_MEMORY_GROWTH=1
  -sEXPORTED_FUNCTIONS=_main,_free,_malloc
  -sEXPORTED_RUNTIME_METHODS=callMain,ccall,UTF8ToString,FS
  # No WebGL extension is enabled at the start (WebGL2's core is all the renderer and ImGui use):
  # asking the browser for each costs the start a wait on its GPU process.
  -sGL_SUPPORT_AUTOMATIC_ENABLE_EXTENSIONS=0
  -sINVOKE_RUN=0 -sEXIT_RUNTIME=0 -sMODULARIZE=0
  "SHELL:--embed-file ${dejavu}/DejaVuSans.ttf@${dejavu}/DejaVuSans.ttf"
  "SHELL:--embed-file ${dejavu}/DejaVuSansMono.ttf@${dejavu}/DejaVuSansMono.ttf")
foreach(page_file index.html page.js files.js touch.js settings.js)
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/${page_file} ${web_out}/${page_file} COPYONLY)
endforeach()
