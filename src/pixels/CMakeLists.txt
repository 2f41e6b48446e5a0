# pixels — the RGBA8 image type the renderer reads back into and the image layer reads and writes.
add_library(orientlab_pixels INTERFACE)
target_include_directories(orientlab_pixels INTERFACE ${PROJECT_SOURCE_DIR}/src)
