# All dependencies are Debian 12 packages (scripts/setup-deps.sh installs them).
# Nothing is downloaded at build time.
find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(glfw3 REQUIRED)
find_package(tinyobjloader REQUIRED)   # Debian's config has no version file: ask for none
find_package(Threads REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
# libOSMesa is NOT linked: it pulls in LLVM (~50 ms at every process start) and the
# calculator must start in a few ms. platform/osmesa_context dlopens it on demand.
pkg_check_modules(OSMESA REQUIRED osmesa)

find_package(OpenImageIO REQUIRED)
# Debian's OpenImageIO config lists /usr/include/opencv4, which does not exist without
# OpenCV's -dev package; CMake refuses a missing include dir, so drop it.
get_target_property(_oiio_inc OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
list(FILTER _oiio_inc EXCLUDE REGEX "opencv4")
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_oiio_inc}")

# Eigen is a reference the tests and benchmarks check orient against; the program never uses it.
if(ORIENTLAB_BUILD_TESTS OR ORIENTLAB_BUILD_BENCHMARKS)
  find_package(Eigen3 REQUIRED NO_MODULE)
endif()
if(ORIENTLAB_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(ORIENTLAB_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
