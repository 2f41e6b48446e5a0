# The calculator driven as a user would: build/orientlab run as a subprocess with stdin piped,
# plus unit tests of its I/O helpers and a reference check against Eigen on thousands of cases.
include(GoogleTest)

add_executable(cli_io_tests io_test.cpp degrees_test.cpp)
target_link_libraries(cli_io_tests PRIVATE orientlab_cli GTest::gtest_main)
gtest_discover_tests(cli_io_tests DISCOVERY_TIMEOUT 30 TEST_PREFIX "cli." PROPERTIES LABELS unit)

add_executable(cli_binary_tests
  run_binary.cpp
  convert_test.cpp
  interpolate_test.cpp
  integrate_test.cpp
  compare_test.cpp
  reference_test.cpp
  operations_test.cpp
  operations_reference_test.cpp
)
target_link_libraries(cli_binary_tests PRIVATE orientlab_options Eigen3::Eigen nlohmann_json::nlohmann_json
                                              GTest::gtest_main)
target_compile_definitions(cli_binary_tests PRIVATE ORIENTLAB_BINARY="$<TARGET_FILE:orientlab>")
add_dependencies(cli_binary_tests orientlab)
gtest_discover_tests(cli_binary_tests DISCOVERY_TIMEOUT 30 TEST_PREFIX "cli." PROPERTIES LABELS cli)
