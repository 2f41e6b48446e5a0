# glad: the GL 3.3 core loader, generated at BUILD time into the build tree (nothing vendored,
# nothing downloaded). Debian's python3-glad is only visible to /usr/bin/python3, and without
# --reproducible glad tries the network. Target: orientlab_glad (static C library, PIC).
if(EMSCRIPTEN)  # the browser's WebGL2 needs no loader (render/gl.hpp includes <GLES3/gl3.h>)
  add_library(orientlab_glad INTERFACE)
  return()
endif()
set(ORIENTLAB_GLAD_DIR ${CMAKE_BINARY_DIR}/glad)
set(ORIENTLAB_GLAD_PYTHON /usr/bin/python3 CACHE FILEPATH "Python that can import glad (python3-glad)")
add_custom_command(
  OUTPUT ${ORIENTLAB_GLAD_DIR}/src/gl.c ${ORIENTLAB_GLAD_DIR}/include/glad/gl.h
         ${ORIENTLAB_GLAD_DIR}/include/KHR/khrplatform.h
  COMMAND ${ORIENTLAB_GLAD_PYTHON} -m glad --quiet --reproducible --api gl:core=3.3 --extensions=
          --out-path ${ORIENTLAB_GLAD_DIR} c
  COMMENT "Generating the glad GL 3.3 core loader"
  VERBATIM)
add_library(orientlab_glad STATIC ${ORIENTLAB_GLAD_DIR}/src/gl.c)
target_include_directories(orientlab_glad SYSTEM PUBLIC ${ORIENTLAB_GLAD_DIR}/include)
set_target_properties(orientlab_glad PROPERTIES POSITION_INDEPENDENT_CODE ON C_STANDARD 99)
target_link_libraries(orientlab_glad PUBLIC ${CMAKE_DL_LIBS})
