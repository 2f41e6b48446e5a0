# orientlab_app — the interactive demo (issue 4): GLFW window, arcball, the representation the
# orientation is stored in, ImGui panels, screenshots. `orientlab` with no sub-command runs it.
if(NOT TARGET orientlab_glad)
  include(/tmp/app_glad.cmake)  # TEMPORARY until render lands orientlab_glad
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/imgui_backend.cmake)

# Pure logic, no GL and no window: unit-tested without a display.
add_library(orientlab_app_core STATIC
  arcball.cpp
  rep_state.cpp)
target_include_directories(orientlab_app_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(orientlab_app_core PUBLIC orientlab_options orientlab_orient glm::glm)

add_library(orientlab_app STATIC
  ../platform/glfw_window.cpp
  frame_stats.cpp
  options.cpp
  settings.cpp
  window_main.cpp)
target_include_directories(orientlab_app PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(orientlab_app PUBLIC orientlab_options orientlab_app_core orientlab_imgui_backend
  glfw nlohmann_json::nlohmann_json CLI11::CLI11)
