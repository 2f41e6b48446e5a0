# orientlab_render — the GL 3.3 core renderer. Knows no window system; a context must be current.
include(glad)
include(embed)

file(GLOB ORIENTLAB_SHADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.glsl)
orientlab_embed_text(${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp
  FUNCTION render::embedded::shader_files BASE_DIR ${PROJECT_SOURCE_DIR}/shaders FILES ${ORIENTLAB_SHADERS})
orientlab_embed_text(${CMAKE_CURRENT_BINARY_DIR}/embedded_assets.cpp
  FUNCTION render::embedded::asset_files BASE_DIR ${PROJECT_SOURCE_DIR}/assets
  FILES ${PROJECT_SOURCE_DIR}/assets/airplane.obj ${PROJECT_SOURCE_DIR}/assets/airplane.mtl)

add_library(orientlab_render STATIC
  backdrop_cache.cpp embedded.cpp line_batch.cpp mesh.cpp mesh_data.cpp mesh_loader.cpp overlays.cpp read_pixels.cpp render_target.cpp renderer.cpp
  resolve_regions.cpp screen_bounds.cpp shader.cpp shapes.cpp view.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_assets.cpp)
target_include_directories(orientlab_render PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(orientlab_render PUBLIC orientlab_glad glm::glm orientlab_orient orientlab_pixels PRIVATE tinyobjloader::tinyobjloader orientlab_sys
                      orientlab_options)

# The scene → FrameDesc mapping (render may know the scene layer; the scene layer knows no GL). Its own small
# target so the renderer itself does not depend on the scene layer.
add_library(orientlab_render_scene STATIC frame_from_scene.cpp)
target_link_libraries(orientlab_render_scene PUBLIC orientlab_render orientlab_scene PRIVATE orientlab_options)
