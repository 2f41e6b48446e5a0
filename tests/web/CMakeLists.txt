# The browser build in headless Chromium (web_test.py), label `web`. Registered only when told where
# the built page is: `-DORIENTLAB_WEB_DIR=build-web/web` (scripts/web.sh --build-only builds it; .ci/run
# does both). The desktop orientlab checks the page's screenshots. RUN_SERIAL: each test runs a browser
# rendering in software.
# The page's PNG chunk reader, built for the host (a unit test, whether or not the page is built).
include(GoogleTest)
add_executable(web_png_scene_tests png_scene_test.cpp ${PROJECT_SOURCE_DIR}/src/web/png_scene.cpp)
target_include_directories(web_png_scene_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(web_png_scene_tests PRIVATE ORIENTLAB_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden")
target_link_libraries(web_png_scene_tests PRIVATE orientlab_image orientlab_options GTest::gtest_main)
gtest_discover_tests(web_png_scene_tests DISCOVERY_TIMEOUT 30 TEST_PREFIX "web." PROPERTIES LABELS unit)

set(ORIENTLAB_WEB_DIR "" CACHE PATH "The built page (scripts/web.sh --build-only): registers the web tests")
if(NOT ORIENTLAB_WEB_DIR)
  return()
endif()
if(NOT EXISTS ${ORIENTLAB_WEB_DIR}/orientlab.wasm)
  message(FATAL_ERROR "ORIENTLAB_WEB_DIR=${ORIENTLAB_WEB_DIR} holds no built page: run scripts/web.sh --build-only")
endif()
foreach(t loads drag keys pagedown from_png lecture_steps open_file touch settings)
  add_test(NAME web.${t}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/web_test.py ${t} --web ${ORIENTLAB_WEB_DIR}
                   --orientlab $<TARGET_FILE:orientlab> --golden ${PROJECT_SOURCE_DIR}/tests/golden)
  set_tests_properties(web.${t} PROPERTIES LABELS "web" TIMEOUT 900 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
endforeach()
