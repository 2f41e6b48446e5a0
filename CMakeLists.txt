# orientlab — orientation representation, shown live and tested offscreen.
# Layers (each knows only the ones below it): orient (math) → scene (state + JSON)
# → render (GL 3.3 core) → front ends (window, offscreen, CLI): one command build/orientlab, whose
# GL front ends live in the module build/orientlab-gl.so.
cmake_minimum_required(VERSION 3.25)
project(orientlab VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The static libraries are linked into the modules (orientlab-gl.so) as well as into executables.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ORIENTLAB_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(ORIENTLAB_BUILD_TESTS "Build the test suite" ON)
option(ORIENTLAB_BUILD_BENCHMARKS "Build the Google Benchmark harness" ON)
option(ORIENTLAB_WERROR "Treat warnings as errors (the ci preset)" OFF)
option(ORIENTLAB_FUZZ "Build only the libFuzzer harnesses of tests/fuzz (the fuzz preset, Clang)" OFF)

# Every target of ours links this: warnings are errors of taste, not build breakers,
# but the tree is kept clean at -Wall -Wextra -Wpedantic.
add_library(orientlab_options INTERFACE)
target_compile_options(orientlab_options INTERFACE -Wall -Wextra -Wpedantic)
if(ORIENTLAB_WERROR)  # CI builds this way, so a new warning fails it (the tree stays warning-clean)
  target_compile_options(orientlab_options INTERFACE -Werror)
endif()
if(ORIENTLAB_SANITIZE)
  target_compile_options(orientlab_options INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(orientlab_options INTERFACE -fsanitize=address,undefined)
endif()
if(ORIENTLAB_FUZZ)  # coverage for libFuzzer in every library; the harnesses link its runtime
  target_compile_options(orientlab_options INTERFACE -g
    -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(orientlab_options INTERFACE -fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
if(EMSCRIPTEN)  # the browser build (scripts/web.sh): its own dependencies and front end, docs/web.md
  include(web)
  return()
endif()
include(dependencies)
include(version)

# Everything the program produces sits at the top of the build tree: build/orientlab
# and its modules beside it (orientlab-gl.so, orientlab-image.so).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# Loadable modules install here; src/sys/module_path.cpp finds them at <exe dir>/../lib/orientlab/.
set(ORIENTLAB_MODULE_INSTALL_DIR lib/orientlab)
if(ORIENTLAB_FUZZ)
  add_subdirectory(tests/fuzz)  # with the few layers the harnesses need
  return()
endif()
add_subdirectory(src)
include(install)
include(package)

if(ORIENTLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
