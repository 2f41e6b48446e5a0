# Each area adds its own tests; `ctest` (through scripts/test.sh) runs them all.
foreach(area sys orient cli scene render image golden app window install bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
