# The browser build: Emscripten (Debian's emscripten, configured through `emcmake cmake` by
# scripts/web.sh) into build-web/, WebGL2 through Emscripten's GLFW. The layers below the front
# ends are the desktop's own folders; the header-only Debian packages are the desktop's too; Dear
# ImGui is compiled from Debian's source package (ORIENTLAB_IMGUI_SOURCE_DIR). Nothing is downloaded.
set(ORIENTLAB_IMGUI_SOURCE_DIR "" CACHE PATH "Dear ImGui's sources: Debian's source package (apt-get source imgui)")
if(NOT EXISTS "${ORIENTLAB_IMGUI_SOURCE_DIR}/imgui.cpp" OR NOT EXISTS "${ORIENTLAB_IMGUI_SOURCE_DIR}/backends/imgui_impl_opengl3.cpp")
  message(FATAL_ERROR "ORIENTLAB_IMGUI_SOURCE_DIR='${ORIENTLAB_IMGUI_SOURCE_DIR}' holds no Dear ImGui sources "
                      "(scripts/web-deps.sh unpacks Debian's source package)")
endif()

# C++ exceptions as WebAssembly exceptions (by Emscripten's default no catch sees a throw): every error
# path of the layers below (a bad scene, a malformed settings file) is a throw caught where it is reported.
add_compile_options(-fwasm-exceptions)
add_link_options(-fwasm-exceptions)

# /usr/include itself would put glibc's headers before Emscripten's: the few header-only packages
# are seen through a folder of links to them.
set(_host_include ${CMAKE_BINARY_DIR}/host-include)
file(MAKE_DIRECTORY ${_host_include})
foreach(header glm nlohmann CLI tiny_obj_loader.h)
  if(NOT EXISTS /usr/include/${header})
    message(FATAL_ERROR "/usr/include/${header} is missing: scripts/setup-deps.sh installs it")
  endif()
  file(CREATE_LINK /usr/include/${header} ${_host_include}/${header} SYMBOLIC)
endforeach()
foreach(target glm::glm nlohmann_json::nlohmann_json CLI11::CLI11)
  add_library(${target} INTERFACE IMPORTED)
  target_include_directories(${target} SYSTEM INTERFACE ${_host_include})
endforeach()

# tinyobjloader is one header; the desktop links Debian's compiled copy, the browser compiles it here.
add_library(orientlab_web_tinyobjloader STATIC ${PROJECT_SOURCE_DIR}/src/web/tinyobjloader.cpp)
target_include_directories(orientlab_web_tinyobjloader SYSTEM PUBLIC ${_host_include})
target_compile_options(orientlab_web_tinyobjloader PRIVATE -w)
add_library(tinyobjloader::tinyobjloader ALIAS orientlab_web_tinyobjloader)

add_library(Threads::Threads INTERFACE IMPORTED)  # the browser build runs on one thread

foreach(layer sys pixels orient measure scene render)
  add_subdirectory(src/${layer})
endforeach()
add_subdirectory(src/web)
