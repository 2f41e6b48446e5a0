# image — PNG with the scene embedded, and image comparison.
# OpenImageIO is linked ONLY into the MODULE orientlab-image (build/orientlab-image.so); orientlab_image is a
# small loader that dlopens it on first use, so `orientlab convert` never pays OIIO's ~0.26 s start-up.
add_library(orientlab-image MODULE oiio_plugin.cpp)
set_target_properties(orientlab-image PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden)
target_compile_definitions(orientlab-image PRIVATE "ORIENTLAB_IMAGE_EXPORT")
target_include_directories(orientlab-image PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(orientlab-image PRIVATE orientlab_options OpenImageIO::OpenImageIO)
install(TARGETS orientlab-image LIBRARY DESTINATION ${ORIENTLAB_MODULE_INSTALL_DIR})

add_library(orientlab_image STATIC loader.cpp)
target_include_directories(orientlab_image PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(orientlab_image PUBLIC orientlab_options orientlab_pixels PRIVATE orientlab_sys)
# Whoever links the loader needs the plugin built beside it.
add_dependencies(orientlab_image orientlab-image)
