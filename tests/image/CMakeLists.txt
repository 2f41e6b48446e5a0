include(GoogleTest)
add_executable(image_tests png_test.cpp)
target_link_libraries(image_tests PRIVATE orientlab_image orientlab_options GTest::gtest_main)
gtest_discover_tests(image_tests DISCOVERY_TIMEOUT 30)
