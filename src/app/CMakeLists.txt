# orientlab_app — the interactive demo (issue 4): GLFW window, arcball, the representation the
# orientation is stored in, ImGui panels, screenshots. `orientlab` with no sub-command runs it.
include(${CMAKE_CURRENT_SOURCE_DIR}/imgui_backend.cmake)

# Pure logic, no GL and no window: unit-tested without a display (tests/app).
add_library(orientlab_app_core STATIC
  arcball.cpp
  rep_state.cpp
  scene_bridge.cpp
  settings.cpp
  lecture/integration_model.cpp
  lecture/interpolation_model.cpp)
target_include_directories(orientlab_app_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(orientlab_app_core PUBLIC orientlab_options orientlab_orient orientlab_scene glm::glm
  PRIVATE nlohmann_json::nlohmann_json)

add_library(orientlab_app STATIC
  ../platform/glfw_window.cpp
  animate.cpp
  frame_cache.cpp
  frame_stats.cpp
  input.cpp
  offscreen_panel.cpp
  options.cpp
  overlay.cpp
  panel.cpp
  panel_rep.cpp
  panel_widgets.cpp
  screenshot.cpp
  state_dump.cpp
  ui_style.cpp
  view.cpp
  lecture/comparison.cpp
  lecture/host.cpp
  lecture/integration.cpp
  lecture/interpolation.cpp
  lecture/lecture.cpp
  lecture/plot.cpp
  lecture/quaternion.cpp
  lecture/registry.cpp
  lecture/rotation_between.cpp
  lecture/tiles.cpp
  views.cpp
  window_main.cpp)
target_include_directories(orientlab_app PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(orientlab_app PUBLIC orientlab_options orientlab_app_core orientlab_imgui_backend
  orientlab_platform orientlab_render orientlab_render_scene orientlab_image orientlab_scene
  orientlab_measure  # the comparison view shows `orientlab compare`'s own figures
  glfw nlohmann_json::nlohmann_json CLI11::CLI11 Threads::Threads)
