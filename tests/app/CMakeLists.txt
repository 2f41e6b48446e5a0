# Unit tests of the demo's pure logic (no display, no GL, no ImGui): the model and its commands, the
# arcball, the representation state.
include(GoogleTest)
add_executable(app_unit_tests arcball_test.cpp demo_model_test.cpp rep_state_test.cpp settings_test.cpp)
target_link_libraries(app_unit_tests PRIVATE orientlab_options orientlab_app_core GTest::gtest_main)
gtest_discover_tests(app_unit_tests TEST_PREFIX "app." PROPERTIES LABELS "unit")

# The panel drawn offscreen (OSMesa, no display) for golden frames "with the UI panel".
add_executable(app_offscreen_panel_tests offscreen_panel_test.cpp slide_pictures_test.cpp tile_fit_test.cpp)
target_link_libraries(app_offscreen_panel_tests PRIVATE orientlab_options orientlab_app orientlab_platform orientlab_image GTest::gtest_main)
gtest_discover_tests(app_offscreen_panel_tests TEST_PREFIX "app." PROPERTIES LABELS "render")

# The lecture views' logic and lecture mode, headless: no display, no GL.
add_executable(app_lecture_tests lecture_views_test.cpp tile_arcball_test.cpp view_text_test.cpp panel_widgets_test.cpp
                                 explore_figures_test.cpp euler_steps_test.cpp)
target_link_libraries(app_lecture_tests PRIVATE orientlab_options orientlab_app GTest::gtest_main)
gtest_discover_tests(app_lecture_tests TEST_PREFIX "app." PROPERTIES LABELS "unit")

# Where the window is drawn again (window_damage.hpp): ImGui draw data by hand, no display, no GL.
add_executable(app_window_damage_tests window_damage_test.cpp)
target_link_libraries(app_window_damage_tests PRIVATE orientlab_options orientlab_app GTest::gtest_main)
gtest_discover_tests(app_window_damage_tests TEST_PREFIX "app." PROPERTIES LABELS "unit")
