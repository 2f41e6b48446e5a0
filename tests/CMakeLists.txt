# Each area adds its own tests; `ctest` (through scripts/test.sh) runs them all.
foreach(area architecture sys orient cli scene render image golden app window install bench web)
  add_subdirectory(${area})
endforeach()
