# Golden-image regression (docs/rendering-and-goldens.md):
#   golden.check            `orientlab golden check` over scenes/*.json against *.png
#   golden_tests (gtest)    determinism, the 0.5° sensitivity proof, `orientlab render` driven as a user would
include(GoogleTest)

add_test(NAME golden.check
         COMMAND orientlab golden check --scenes ${CMAKE_CURRENT_SOURCE_DIR}/scenes
                 --golden ${CMAKE_CURRENT_SOURCE_DIR} --report ${CMAKE_BINARY_DIR}/golden-report)
set_tests_properties(golden.check PROPERTIES LABELS golden)

add_executable(golden_tests determinism_test.cpp sensitivity_test.cpp render_cli_test.cpp golden_cli_test.cpp
               animation_test.cpp hostile_cli_test.cpp)
target_include_directories(golden_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(golden_tests PRIVATE orientlab_cli_offscreen orientlab_scene orientlab_image orientlab_platform
                      orientlab_options GTest::gtest_main)
target_compile_definitions(golden_tests PRIVATE ORIENTLAB_EXE="$<TARGET_FILE:orientlab>"
                           ORIENTLAB_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(golden_tests orientlab)
gtest_discover_tests(golden_tests DISCOVERY_TIMEOUT 30 TEST_PREFIX "golden." PROPERTIES LABELS golden)

# The EGL surfaceless context must give the same pixels as OSMesa (both llvmpipe).
add_test(NAME golden.check.egl
         COMMAND orientlab golden check --backend egl --scenes ${CMAKE_CURRENT_SOURCE_DIR}/scenes
                 --golden ${CMAKE_CURRENT_SOURCE_DIR} --report ${CMAKE_BINARY_DIR}/golden-report-egl)
set_tests_properties(golden.check.egl PROPERTIES LABELS golden)
