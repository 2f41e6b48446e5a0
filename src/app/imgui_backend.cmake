# Dear ImGui's GLFW and OpenGL 3 backends, compiled here from Debian's libimgui-dev sources.
# Why not the prebuilt ones inside libimgui.a: its OpenGL 3 backend dlopens libGL through its own
# loader and aborts under OSMesa; compiled with IMGUI_IMPL_OPENGL_LOADER_CUSTOM after <glad/gl.h>
# it uses glad's function pointers, so the same ImGui drawing works in the window and offscreen.
# Our objects define every ImGui_Impl* symbol we call, so the linker never pulls libimgui.a's copies.
find_path(ORIENTLAB_IMGUI_BACKEND_DIR imgui_impl_opengl3.cpp
  PATHS /usr/share/doc/libimgui-dev/examples/backends
  DOC "Directory with Dear ImGui's backend sources (Debian: libimgui-dev)" REQUIRED NO_DEFAULT_PATH)

add_library(orientlab_imgui_backend STATIC
  ${ORIENTLAB_IMGUI_BACKEND_DIR}/imgui_impl_opengl3.cpp
  ${ORIENTLAB_IMGUI_BACKEND_DIR}/imgui_impl_glfw.cpp)
target_include_directories(orientlab_imgui_backend SYSTEM PUBLIC /usr/include/imgui/backends)
target_link_libraries(orientlab_imgui_backend PUBLIC PkgConfig::IMGUI orientlab_glad glfw)
set_source_files_properties(${ORIENTLAB_IMGUI_BACKEND_DIR}/imgui_impl_opengl3.cpp PROPERTIES
  COMPILE_DEFINITIONS IMGUI_IMPL_OPENGL_LOADER_CUSTOM
  COMPILE_OPTIONS "-include;glad/gl.h")
# Third-party code: compiled as shipped, without our warning set (and with the sanitizers' flags
# only through the link, which orientlab_options' users bring).
set_target_properties(orientlab_imgui_backend PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(orientlab_imgui_backend PRIVATE -w)
if(ORIENTLAB_SANITIZE)
  target_compile_options(orientlab_imgui_backend PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
endif()
