# Renderer tests: everything through an offscreen context (OSMesa and EGL), no display.
add_executable(orientlab_render_tests
  test_backdrop.cpp test_gl.cpp test_mesh_loader.cpp test_overlays.cpp test_partial_resolve.cpp test_render_content.cpp
  test_screen_bounds.cpp test_util.cpp)
target_link_libraries(orientlab_render_tests PRIVATE orientlab_platform GTest::gtest_main orientlab_options)
include(GoogleTest)
gtest_discover_tests(orientlab_render_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS render)

# Test-only tool: dumps reference frames as raw RGBA for a developer to look at.
add_executable(orientlab_render_dump render_dump.cpp)
target_link_libraries(orientlab_render_dump PRIVATE orientlab_platform orientlab_options)

# The committed airplane is what scripts/make_airplane.py generates (edit the script, not the OBJ).
add_test(NAME render.airplane_asset_matches_generator
  COMMAND sh -c "d=$(mktemp -d) && /usr/bin/python3 '${PROJECT_SOURCE_DIR}/scripts/make_airplane.py' \"$d\" && cmp \"$d/airplane.obj\" '${PROJECT_SOURCE_DIR}/assets/airplane.obj' && cmp \"$d/airplane.mtl\" '${PROJECT_SOURCE_DIR}/assets/airplane.mtl'; r=$?; rm -rf \"$d\"; exit $r")
set_tests_properties(render.airplane_asset_matches_generator PROPERTIES LABELS render)
