# Embeds text files (shaders, built-in assets) into the binary at build time as raw string
# constants, so orientlab runs from any directory. Regenerated whenever one of the files changes.
#
#   orientlab_embed_text(OUT_CPP FUNCTION render::embedded::shader_files BASE_DIR dir FILES a b ...)
#
# writes OUT_CPP defining `std::span<const EmbeddedFile> FUNCTION()` (declared in
# src/render/embedded.hpp); each entry's name is the path relative to BASE_DIR.
set(ORIENTLAB_EMBED_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/embed_files.cmake)

function(orientlab_embed_text out_cpp)
  cmake_parse_arguments(ARG "" "FUNCTION;BASE_DIR" "FILES" ${ARGN})
  set(names)
  foreach(f IN LISTS ARG_FILES)
    file(RELATIVE_PATH rel ${ARG_BASE_DIR} ${f})
    list(APPEND names ${rel})
  endforeach()
  string(REPLACE ";" "|" files_arg "${ARG_FILES}")
  string(REPLACE ";" "|" names_arg "${names}")
  add_custom_command(
    OUTPUT ${out_cpp}
    COMMAND ${CMAKE_COMMAND} -DOUT=${out_cpp} -DFUNCTION=${ARG_FUNCTION}
            "-DFILES=${files_arg}" "-DNAMES=${names_arg}" -P ${ORIENTLAB_EMBED_SCRIPT}
    DEPENDS ${ARG_FILES} ${ORIENTLAB_EMBED_SCRIPT}
    COMMENT "Embedding ${names}"
    VERBATIM)
endfunction()
