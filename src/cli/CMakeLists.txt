# orientlab_cli — the headless calculator's sub-commands (convert, interpolate, integrate, compare,
# compose, rotate, inverse, between, mean, align)
# and their shared I/O helpers. Links only the math (orientlab_orient) and CLI11: nothing that
# costs start-up time (no GL, no OpenImageIO, no OSMesa), so a one-shot `convert` stays in ~ms.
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

# `render` and `golden` (offscreen images): scene, renderer, offscreen contexts and the image-plugin loader.
# Still nothing that costs start-up time: OSMesa and OpenImageIO are dlopened on first use (EGL is cheap).
target_sources(orientlab_cli PRIVATE render.cpp figures.cpp golden.cpp golden_compare.cpp golden_report.cpp scene_render.cpp)
target_link_libraries(orientlab_cli PUBLIC orientlab_scene orientlab_render_scene orientlab_platform orientlab_image
                      PRIVATE orientlab_app)  # scenes with "ui_panel" or "lecture" are drawn by app::render_with_panel
