# orientlab_cli — the headless calculator's sub-commands (convert, interpolate, integrate, compare)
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
)
target_include_directories(orientlab_cli PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(orientlab_cli PUBLIC orientlab_options PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json orientlab_sys)
if(TARGET orientlab_orient)
  target_link_libraries(orientlab_cli PUBLIC orientlab_orient orientlab_measure)
endif()

# `render` and `golden` (offscreen images): scene, renderer, offscreen contexts and the image-plugin loader.
# Still nothing that costs start-up time: OSMesa and OpenImageIO are dlopened on first use (EGL is cheap).
target_sources(orientlab_cli PRIVATE render.cpp golden.cpp golden_compare.cpp golden_report.cpp scene_render.cpp)
target_link_libraries(orientlab_cli PUBLIC orientlab_scene orientlab_render_scene orientlab_platform orientlab_image)
if(TARGET orientlab_app)  # scenes with "ui_panel": true are drawn with the demo's own panel (app::render_with_panel)
  target_link_libraries(orientlab_cli PRIVATE orientlab_app)
  target_compile_definitions(orientlab_cli PRIVATE ORIENTLAB_HAVE_APP_PANEL=1)
else()
  target_compile_definitions(orientlab_cli PRIVATE ORIENTLAB_HAVE_APP_PANEL=0)
endif()
