# Renderer tests: everything through an offscreen context (OSMesa and EGL), no display.
add_executable(render_tests
  backdrop_test.cpp gl_test.cpp mesh_loader_test.cpp overlays_test.cpp partial_resolve_test.cpp render_content_test.cpp
  screen_bounds_test.cpp render_test_util.cpp)
target_link_libraries(render_tests PRIVATE orientlab_platform GTest::gtest_main orientlab_options)
# gl_test checks that every file in shaders/ is embedded and compiles.
target_compile_definitions(render_tests PRIVATE ORIENTLAB_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
include(GoogleTest)
gtest_discover_tests(render_tests DISCOVERY_MODE PRE_TEST TEST_PREFIX "render." PROPERTIES LABELS render)

# Test-only tool: dumps reference frames as raw RGBA for a developer to look at.
add_executable(orientlab_render_dump render_dump.cpp)
target_link_libraries(orientlab_render_dump PRIVATE orientlab_platform orientlab_options)

# The committed airplane is what scripts/make_airplane.py generates (edit the script, not the OBJ).
add_test(NAME render.airplane_asset_matches_generator
  COMMAND sh -c "d=$(mktemp -d) && /usr/bin/python3 '${PROJECT_SOURCE_DIR}/scripts/make_airplane.py' \"$d\" && cmp \"$d/airplane.obj\" '${PROJECT_SOURCE_DIR}/assets/airplane.obj' && cmp \"$d/airplane.mtl\" '${PROJECT_SOURCE_DIR}/assets/airplane.mtl'; r=$?; rm -rf \"$d\"; exit $r")
set_tests_properties(render.airplane_asset_matches_generator PROPERTIES LABELS render)
