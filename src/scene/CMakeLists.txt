# scene — the scene state, its strict JSON form, and its resolution into the body's 3×3 map (uses orient).
add_library(orientlab_scene STATIC json_read.cpp json_write.cpp orientation.cpp resolve.cpp)
target_include_directories(orientlab_scene PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(orientlab_scene PUBLIC orientlab_orient orientlab_options PRIVATE orientlab_sys nlohmann_json::nlohmann_json)
