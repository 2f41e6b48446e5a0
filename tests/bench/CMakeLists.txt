# Benchmarks (Google Benchmark): run by hand, never part of ctest. Each area adds its own target.
if(NOT ORIENTLAB_BUILD_BENCHMARKS)
  return()
endif()

# Render frame time at 512² with readback, OSMesa and EGL.
add_executable(orientlab_render_bench render_bench.cpp)
target_link_libraries(orientlab_render_bench PRIVATE orientlab_platform benchmark::benchmark orientlab_options)
