# The installed program (label "install"): `cmake --install` into a prefix under the build tree, the prefix
# moved, then orientlab run from another folder. The setup test is their fixture.
if(NOT ORIENTLAB_INSTALL_FILES)
  return()
endif()
set(_work ${CMAKE_BINARY_DIR}/install-test)
set(_script ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh)
add_test(NAME install.setup COMMAND ${_script} setup ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${_work})
set_tests_properties(install.setup PROPERTIES LABELS install FIXTURES_SETUP installed TIMEOUT 120)
foreach(t files version convert render window completion)
  add_test(NAME install.${t} COMMAND ${_script} ${t} ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${_work})
  set_tests_properties(install.${t} PROPERTIES LABELS install FIXTURES_REQUIRED installed TIMEOUT 120
                       SKIP_RETURN_CODE 77)
endforeach()
# The window test drives a real X server: alone, as the window tests are.
set_tests_properties(install.window PROPERTIES LABELS "install;window" RUN_SERIAL TRUE)
