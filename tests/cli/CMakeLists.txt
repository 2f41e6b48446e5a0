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

# The calculator's process: only the C/C++ runtime linked, nothing of the window, GL, ImGui or OpenImageIO
# mapped while it runs; without orientlab-gl.so beside it, a GL sub-command fails clearly (exit 2).
foreach(t linked missing_module)
  add_test(NAME cli.runtime_libraries_${t}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/runtime_libraries_test.py ${t} $<TARGET_FILE:orientlab>)
  set_tests_properties(cli.runtime_libraries_${t} PROPERTIES LABELS cli TIMEOUT 60)
endforeach()
