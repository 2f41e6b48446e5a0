# libFuzzer harnesses (the `fuzz` preset: Clang, -fsanitize=fuzzer,address,undefined). This tree builds
# only what they need: the math, the scene layer, the image loader and its plugin, the calculator's
# sub-commands and the OBJ loader — no GL, no window, no tests. tests/fuzz/run.sh runs them.
foreach(layer sys pixels orient scene image)
  add_subdirectory(${PROJECT_SOURCE_DIR}/src/${layer} ${CMAKE_BINARY_DIR}/src/${layer})
endforeach()

# The calculator's sub-commands without `compare`, `render` and `golden` (src/cli links those too).
set(cli_dir ${PROJECT_SOURCE_DIR}/src/cli)
add_library(orientlab_fuzz_calc STATIC
  ${cli_dir}/args.cpp ${cli_dir}/number_io.cpp ${cli_dir}/line_input.cpp ${cli_dir}/record_input.cpp
  ${cli_dir}/rep_io.cpp ${cli_dir}/output_options.cpp ${cli_dir}/answer.cpp ${cli_dir}/convert.cpp
  ${cli_dir}/interpolate.cpp ${cli_dir}/integrate.cpp)
target_include_directories(orientlab_fuzz_calc PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(orientlab_fuzz_calc PUBLIC orientlab_orient orientlab_options PRIVATE CLI11::CLI11 orientlab_sys)

# The OBJ loader alone (src/render links glad and the renderer).
include(embed)
orientlab_embed_text(${CMAKE_CURRENT_BINARY_DIR}/embedded_assets.cpp
  FUNCTION render::embedded::asset_files BASE_DIR ${PROJECT_SOURCE_DIR}/assets
  FILES ${PROJECT_SOURCE_DIR}/assets/airplane.obj ${PROJECT_SOURCE_DIR}/assets/airplane.mtl)
add_library(orientlab_fuzz_mesh STATIC ${PROJECT_SOURCE_DIR}/src/render/mesh_loader.cpp
  ${PROJECT_SOURCE_DIR}/src/render/mesh_data.cpp ${PROJECT_SOURCE_DIR}/src/render/embedded.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_assets.cpp)
target_include_directories(orientlab_fuzz_mesh PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(orientlab_fuzz_mesh PUBLIC glm::glm orientlab_options PRIVATE tinyobjloader::tinyobjloader orientlab_sys)

# The page's PNG chunk reader (src/web: the rest of the browser front end is not built here).
add_library(orientlab_fuzz_png_scene STATIC ${PROJECT_SOURCE_DIR}/src/web/png_scene.cpp)
target_include_directories(orientlab_fuzz_png_scene PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(orientlab_fuzz_png_scene PRIVATE orientlab_options)

function(orientlab_fuzzer name)
  add_executable(${name}_fuzz ${name}_fuzz.cpp)
  target_link_libraries(${name}_fuzz PRIVATE orientlab_options ${ARGN})
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
endfunction()
orientlab_fuzzer(scene orientlab_scene)
orientlab_fuzzer(calc orientlab_fuzz_calc)
orientlab_fuzzer(number orientlab_fuzz_calc)
orientlab_fuzzer(obj orientlab_fuzz_mesh)
orientlab_fuzzer(png orientlab_image orientlab_scene)
orientlab_fuzzer(png_scene orientlab_fuzz_png_scene orientlab_scene)
