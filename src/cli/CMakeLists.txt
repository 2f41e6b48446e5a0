# orientlab_cli — the headless calculator's sub-commands (convert, interpolate, integrate, compare, compose,
# rotate, inverse, between, mean, align) and their shared I/O helpers. Only the math (orient, measure), the
# file helpers (sys) and header-only CLI11 / nlohmann_json: build/orientlab links this and nothing that costs
# start-up time, so a one-shot `convert` stays in a few ms.
add_library(orientlab_cli STATIC
  args.cpp
  number_io.cpp
  line_input.cpp
  record_input.cpp
  rep_io.cpp
  convert.cpp
  interpolate.cpp
  integrate.cpp
  compare.cpp
  output_options.cpp
  answer.cpp
  rotation_command.cpp
  compose.cpp
  rotate.cpp
  inverse.cpp
  between.cpp
  mean.cpp
  align.cpp
)
target_include_directories(orientlab_cli PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(orientlab_cli PUBLIC orientlab_options orientlab_orient orientlab_measure
                      PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json orientlab_sys)

# orientlab_cli_offscreen — `render` and `golden` (offscreen images, animations, lecture figures): scene,
# renderer, offscreen contexts, the image-plugin loader, and the demo's code for scenes with "ui_panel" or
# "lecture" (app::render_with_panel). Linked into the module orientlab-gl.so (src/gl_module), not into
# build/orientlab.
add_library(orientlab_cli_offscreen STATIC render.cpp figures.cpp golden.cpp golden_compare.cpp golden_report.cpp
            scene_render.cpp)
target_include_directories(orientlab_cli_offscreen PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(orientlab_cli_offscreen PUBLIC orientlab_cli orientlab_scene orientlab_render_scene
                      orientlab_platform orientlab_image PRIVATE orientlab_app orientlab_sys CLI11::CLI11
                      nlohmann_json::nlohmann_json)
