# The calculator driven as a user would: build/orientlab run as a subprocess with stdin piped,
# plus unit tests of its I/O helpers and a reference check against Eigen on thousands of cases.
include(GoogleTest)

add_executable(cli_io_test io_test.cpp degrees_test.cpp)
target_link_libraries(cli_io_test PRIVATE orientlab_cli GTest::gtest_main)
gtest_discover_tests(cli_io_test DISCOVERY_TIMEOUT 30)

add_executable(cli_binary_test
  run_binary.cpp
  convert_test.cpp
  interpolate_test.cpp
  integrate_test.cpp
  compare_test.cpp
  reference_test.cpp
  operations_test.cpp
  operations_reference_test.cpp
)
target_link_libraries(cli_binary_test PRIVATE orientlab_options Eigen3::Eigen nlohmann_json::nlohmann_json
                                              GTest::gtest_main)
target_compile_definitions(cli_binary_test PRIVATE ORIENTLAB_BINARY="$<TARGET_FILE:orientlab>")
add_dependencies(cli_binary_test orientlab)
gtest_discover_tests(cli_binary_test DISCOVERY_TIMEOUT 30 PROPERTIES LABELS cli)
