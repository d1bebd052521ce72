# The server's provenance, from one place: the version is project(lemmm VERSION ...) of the top-level
# CMakeLists.txt, the API version is LEMMM_API_VERSION below (the /v1/ of the paths), and the git commit is
# `git rev-parse HEAD` at configure time, or LEMMM_GIT_COMMIT when given (the Dockerfile's build has no
# .git and passes its REVISION build argument). Only service/src/provenance.cpp includes the generated
# header, so a new commit recompiles one file.
set(LEMMM_API_VERSION 1)
set(LEMMM_GIT_COMMIT "" CACHE STRING "git commit compiled into lemmm-server (empty: git rev-parse HEAD at configure time)")

set(_lemmm_commit "${LEMMM_GIT_COMMIT}")
if(_lemmm_commit STREQUAL "")
  find_package(Git QUIET)
  if(GIT_FOUND)
    execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse HEAD
                    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE _lemmm_commit
                    OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE _git_rc)
    if(NOT _git_rc EQUAL 0)
      set(_lemmm_commit "")
    else()
      # Configure again when HEAD moves (a commit, a checkout), so that the commit compiled in stays current.
      execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --git-path HEAD --symbolic-full-name HEAD
                      WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE _git_paths
                      OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
      string(REPLACE "\n" ";" _git_paths "${_git_paths}")
      list(LENGTH _git_paths _n)
      if(_n EQUAL 2)
        list(GET _git_paths 0 _head)
        list(GET _git_paths 1 _ref)
        execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --git-path ${_ref}
                        WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE _ref_path
                        OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
        foreach(_p ${_head} ${_ref_path})
          if(NOT IS_ABSOLUTE "${_p}")
            set(_p "${CMAKE_SOURCE_DIR}/${_p}")
          endif()
          if(EXISTS "${_p}")
            set_property(DIRECTORY ${CMAKE_SOURCE_DIR} APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_p}")
          endif()
        endforeach()
      endif()
    endif()
  endif()
endif()
if(NOT _lemmm_commit MATCHES "^[0-9a-zA-Z._+-]*$")
  message(FATAL_ERROR "LEMMM_GIT_COMMIT must be a commit id ([0-9a-zA-Z._+-]), got '${_lemmm_commit}'")
endif()
set(LEMMM_BUILD_COMMIT "${_lemmm_commit}")
message(STATUS "lemmm ${PROJECT_VERSION}, API v${LEMMM_API_VERSION}, commit ${LEMMM_BUILD_COMMIT}")
configure_file(${CMAKE_SOURCE_DIR}/service/src/build_config.hpp.in ${CMAKE_BINARY_DIR}/generated/lemmm_build_config.hpp @ONLY)
