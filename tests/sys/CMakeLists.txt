include(GoogleTest)
add_executable(sys_tests dynamic_library_test.cpp module_path_test.cpp files_test.cpp)
target_link_libraries(sys_tests PRIVATE orientlab_sys GTest::gtest_main)
gtest_discover_tests(sys_tests TEST_PREFIX "sys." PROPERTIES LABELS unit)
