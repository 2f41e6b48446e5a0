# Unit tests of the demo's pure logic (no display): the arcball and the representation state.
include(GoogleTest)
add_executable(app_unit_tests arcball_test.cpp rep_state_test.cpp)
target_link_libraries(app_unit_tests PRIVATE orientlab_options orientlab_app_core GTest::gtest_main)
gtest_discover_tests(app_unit_tests TEST_PREFIX "app." PROPERTIES LABELS "unit")
