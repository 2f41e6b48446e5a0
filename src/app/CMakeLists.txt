# orientlab_app — the interactive demo: GLFW window, arcball, the representation the
# orientation is stored in, ImGui panels, screenshots. `orientlab` with no sub-command runs it.
include(${CMAKE_CURRENT_SOURCE_DIR}/imgui_backend.cmake)

# Pure logic, no GL and no window: unit-tested without a display (tests/app).
add_library(orientlab_app_core STATIC
  arcball.cpp
  demo_model.cpp
  rep_state.cpp
  scene_bridge.cpp
  settings.cpp
  lecture/integration_model.cpp
  lecture/interpolation_model.cpp)
target_include_directories(orientlab_app_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(orientlab_app_core PUBLIC orientlab_options orientlab_orient orientlab_scene glm::glm
  PRIVATE nlohmann_json::nlohmann_json orientlab_sys)

# The views (src/app/lecture/, one registration line in registry.cpp): every .cpp in the folder,
# so adding a view touches only that folder. The *_model.cpp files are pure logic in app_core.
file(GLOB lecture_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lecture/*.cpp)
list(FILTER lecture_sources EXCLUDE REGEX "_model\\.cpp$")

add_library(orientlab_app STATIC
  animate.cpp
  canvas.cpp
  frame.cpp
  frame_cache.cpp
  frame_stats.cpp
  imgui_context.cpp
  input.cpp
  offscreen_panel.cpp
  options.cpp
  overlay.cpp
  panel.cpp
  panel_rep.cpp
  gimbal_wording.cpp
  number_text.cpp
  ui_sliders.cpp
  ui_text.cpp
  ui_wrapping.cpp
  presentation.cpp
  screenshot.cpp
  state_dump.cpp
  ui_style.cpp
  layout.cpp
  window_damage.cpp
  window_main.cpp
  ${lecture_sources})
target_include_directories(orientlab_app PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(orientlab_app PUBLIC orientlab_options orientlab_app_core orientlab_imgui_backend
  orientlab_platform orientlab_platform_window orientlab_render orientlab_render_scene orientlab_image orientlab_scene
  orientlab_measure  # the comparison view shows `orientlab compare`'s own figures
  glfw nlohmann_json::nlohmann_json CLI11::CLI11 Threads::Threads)
