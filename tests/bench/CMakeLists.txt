# Google Benchmark harness: orient vs GLM and Eigen. Built by default, never run by ctest as a
# timing test (only a 10 ms smoke run, labelled "bench", to keep it from rotting).
#   cmake --build build --target orientlab_bench && ./build/orientlab_bench
if(ORIENTLAB_BUILD_BENCHMARKS)
  add_executable(orientlab_bench orient_bench.cpp)
  target_link_libraries(orientlab_bench PRIVATE orientlab_orient Eigen3::Eigen benchmark::benchmark)
  add_test(NAME bench.smoke
           COMMAND orientlab_bench --benchmark_min_time=0.001 --benchmark_filter=Compose)
  set_tests_properties(bench.smoke PROPERTIES LABELS bench TIMEOUT 60)
endif()

# Render frame time at 512² with readback (OSMesa and EGL), run by hand, not in ctest:
#   cmake --build build --target orientlab_render_bench && ./build/orientlab_render_bench
if(ORIENTLAB_BUILD_BENCHMARKS)
  add_executable(orientlab_render_bench render_bench.cpp)
  target_link_libraries(orientlab_render_bench PRIVATE orientlab_platform benchmark::benchmark orientlab_options)
endif()

# The window's frame for the lecture's busiest views, offscreen, its 3D view and UI apart (run by hand):
#   cmake --build build --target orientlab_lecture_bench && ./build/orientlab_lecture_bench
if(ORIENTLAB_BUILD_BENCHMARKS)
  add_executable(orientlab_lecture_bench lecture_bench.cpp)
  target_link_libraries(orientlab_lecture_bench PRIVATE orientlab_app orientlab_platform benchmark::benchmark
                                                        orientlab_options)
endif()
