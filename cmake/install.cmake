# `cmake --install build --prefix P`: the program, its modules, its data, and the files a desktop needs.
#   P/bin/orientlab                      P/lib/orientlab/*.so (found relative to the executable: src/sys/module_path)
#   P/share/orientlab/scenes, meshes     example scenes (the golden-image scenes and their OBJ)
#   P/share/applications/orientlab.desktop, P/share/icons/hicolor/SIZE/apps/orientlab.png (rendered by orientlab)
#   P/share/man/man1/orientlab.1.gz      (help2man, from the --help texts)
#   P/share/doc/orientlab/copyright, changelog.gz, P/share/lintian/overrides/orientlab (for the Debian package)
#   P/share/bash-completion/completions/orientlab   (from the --help texts)
# The icon, man page and completion are made at build time by the built binary, so they follow its sub-commands.
option(ORIENTLAB_INSTALL_FILES "Generate the icon, man page and bash completion at build time" ON)

install(TARGETS orientlab RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/tests/golden/scenes DESTINATION share/orientlab FILES_MATCHING PATTERN "*.json")
install(FILES ${PROJECT_SOURCE_DIR}/tests/golden/meshes/colour_cube.obj DESTINATION share/orientlab/meshes)
install(FILES ${PROJECT_SOURCE_DIR}/packaging/orientlab.desktop DESTINATION share/applications)
install(FILES ${PROJECT_SOURCE_DIR}/packaging/copyright DESTINATION share/doc/orientlab)

if(NOT ORIENTLAB_INSTALL_FILES)
  return()
endif()

find_program(HELP2MAN help2man REQUIRED)  # apt: help2man (scripts/setup-deps.sh)
set(_gen ${PROJECT_BINARY_DIR}/share)
# The generators run the built program: under a sanitizer build its leak report must not fail the build.
set(_run ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0)

# The icon: orientlab's own airplane, rendered offscreen (OSMesa) at each size.
set(_icons)
foreach(size 128 256)  # smaller, the axis letters (a fixed pixel size) would cover the airplane
  set(_png ${_gen}/icons/hicolor/${size}x${size}/apps/orientlab.png)
  add_custom_command(OUTPUT ${_png}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${_gen}/icons/hicolor/${size}x${size}/apps
    COMMAND ${_run} $<TARGET_FILE:orientlab> render --scene ${PROJECT_SOURCE_DIR}/packaging/icon.json
            --width ${size} --height ${size} --out ${_png} --force > /dev/null
    DEPENDS orientlab orientlab-gl orientlab-image ${PROJECT_SOURCE_DIR}/packaging/icon.json
    COMMENT "Rendering the ${size}x${size} icon" VERBATIM)
  list(APPEND _icons ${_png})
  install(FILES ${_png} DESTINATION share/icons/hicolor/${size}x${size}/apps)
endforeach()

# The man page and the bash completion, from `orientlab --help` and each sub-command's --help.
set(_h2m ${_gen}/orientlab-sub-commands.h2m)
set(_completion ${_gen}/bash-completion/orientlab)
set(_man ${_gen}/man/orientlab.1)
add_custom_command(OUTPUT ${_h2m} ${_completion} ${_man}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${_gen}/bash-completion ${_gen}/man
  COMMAND ${_run} /usr/bin/python3 ${PROJECT_SOURCE_DIR}/packaging/help_files.py $<TARGET_FILE:orientlab> ${_h2m} ${_completion}
  COMMAND ${_run} ${HELP2MAN} --locale=C.UTF-8 --no-info --section 1 --name "orientation representations, shown live and computed exactly"
          --include ${_h2m} --output ${_man} $<TARGET_FILE:orientlab>
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/packaging/help_files.py --escape-man ${_man}
  DEPENDS orientlab orientlab-gl ${PROJECT_SOURCE_DIR}/packaging/help_files.py
  COMMENT "Writing the man page and the bash completion from the --help texts" VERBATIM)
add_custom_target(orientlab_install_files ALL DEPENDS ${_icons} ${_man} ${_completion})
# Debian policy: manual pages and the changelog compressed (gzip -n: no name or time stamp inside).
add_custom_command(OUTPUT ${_man}.gz COMMAND gzip -9nkf ${_man} DEPENDS ${_man} VERBATIM)
set(_changelog ${_gen}/changelog)
configure_file(${PROJECT_SOURCE_DIR}/packaging/changelog.in ${_changelog} @ONLY)
add_custom_command(OUTPUT ${_changelog}.gz COMMAND gzip -9nkf ${_changelog} DEPENDS ${_changelog} VERBATIM)
add_custom_target(orientlab_compressed_docs ALL DEPENDS ${_man}.gz ${_changelog}.gz)
install(FILES ${_man}.gz DESTINATION share/man/man1)
install(FILES ${_changelog}.gz DESTINATION share/doc/orientlab)
install(FILES ${PROJECT_SOURCE_DIR}/packaging/lintian-overrides DESTINATION share/lintian/overrides RENAME orientlab)
install(FILES ${_completion} DESTINATION share/bash-completion/completions)
