include(GoogleTest)
add_executable(image_tests png_test.cpp)
target_link_libraries(image_tests PRIVATE orientlab_image orientlab_options GTest::gtest_main)
gtest_discover_tests(image_tests DISCOVERY_TIMEOUT 30 TEST_PREFIX "image." PROPERTIES LABELS unit)

if(ORIENTLAB_BUILD_BENCHMARKS)
  # A benchmark, not a test: run build/image_bench by hand (docs/performance.md).
  add_executable(image_bench png_bench.cpp)
  target_link_libraries(image_bench PRIVATE orientlab_image orientlab_options benchmark::benchmark)
endif()
