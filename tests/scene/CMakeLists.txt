include(GoogleTest)
add_executable(scene_tests json_test.cpp hostile_json_test.cpp resolve_test.cpp)
target_link_libraries(scene_tests PRIVATE orientlab_scene orientlab_options GTest::gtest_main)
gtest_discover_tests(scene_tests DISCOVERY_TIMEOUT 30 TEST_PREFIX "scene." PROPERTIES LABELS unit)
