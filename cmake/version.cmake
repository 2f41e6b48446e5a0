# The commit orientlab is built from, for `orientlab --version`: `git describe` at configure time, "unknown" outside
# a git checkout (a source tarball) or without git. -DORIENTLAB_GIT_COMMIT=... overrides it (a packager's build).
# CMake re-configures when HEAD moves (a commit, a checkout), so the text names the commit that was built; changes
# not yet committed are marked "-dirty" as of that configure.
set(ORIENTLAB_GIT_COMMIT "" CACHE STRING "Commit named by --version (empty: ask git at configure time)")

set(_commit "${ORIENTLAB_GIT_COMMIT}")
if(_commit STREQUAL "")
  set(_commit "unknown")
  find_package(Git QUIET)
  if(GIT_FOUND)
    execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --abbrev=12
                    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                    OUTPUT_VARIABLE _describe OUTPUT_STRIP_TRAILING_WHITESPACE
                    RESULT_VARIABLE _rc ERROR_QUIET)
    execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --absolute-git-dir
                    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                    OUTPUT_VARIABLE _git_dir OUTPUT_STRIP_TRAILING_WHITESPACE
                    RESULT_VARIABLE _rc_dir ERROR_QUIET)
    # Only a checkout of this project itself: a tarball unpacked inside some other repository names no commit.
    execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --show-toplevel
                    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                    OUTPUT_VARIABLE _top OUTPUT_STRIP_TRAILING_WHITESPACE
                    RESULT_VARIABLE _rc_top ERROR_QUIET)
    if(_rc EQUAL 0 AND _rc_dir EQUAL 0 AND _rc_top EQUAL 0 AND NOT _describe STREQUAL "")
      file(REAL_PATH "${_top}" _top_real)
      file(REAL_PATH "${PROJECT_SOURCE_DIR}" _src_real)
      if(_top_real STREQUAL _src_real)
        set(_commit "${_describe}")
        if(EXISTS "${_git_dir}/logs/HEAD")
          set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_git_dir}/logs/HEAD")
        endif()
      endif()
    endif()
  endif()
endif()
set(ORIENTLAB_COMMIT_TEXT "${_commit}")
# The package changelog's date: the commit's (RFC 2822), so a rebuild of one commit gives the same package.
set(ORIENTLAB_COMMIT_DATE "Thu, 01 Jan 1970 00:00:00 +0000")
if(NOT _commit STREQUAL "unknown" AND GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} log -1 --format=%aD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE _date OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _rc_date ERROR_QUIET)
  if(_rc_date EQUAL 0 AND NOT _date STREQUAL "")
    set(ORIENTLAB_COMMIT_DATE "${_date}")
  endif()
endif()
message(STATUS "orientlab ${PROJECT_VERSION}, commit ${ORIENTLAB_COMMIT_TEXT}")
configure_file(${PROJECT_SOURCE_DIR}/src/version.h.in ${PROJECT_BINARY_DIR}/generated/orientlab_version.h @ONLY)
