# Unit and property tests of src/orient/ (fast: the whole suite runs in seconds, asan included).
include(GoogleTest)
set(ORIENT_TESTS
  quaternion_test
  euler_test
  convert_test
  matrix_test
  property_test
  rotation_between_test
  operations_test
  mean_test
  align_test
  interpolate_test
  integrate_test
  gimbal_test
  op_count_test
)
foreach(t ${ORIENT_TESTS})
  add_executable(orient_${t} ${t}.cpp)
  target_link_libraries(orient_${t} PRIVATE orientlab_orient Eigen3::Eigen GTest::gtest_main)
  gtest_discover_tests(orient_${t} DISCOVERY_TIMEOUT 30 TEST_PREFIX "orient." PROPERTIES LABELS unit)
endforeach()
