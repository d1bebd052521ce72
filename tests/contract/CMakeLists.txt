# Live contract tests of lemmm-server against api/openapi.yaml (Node 20+, node:test; see run.mjs).
# Assumes `npm ci` has already been run in this directory (the project's test script does it); without it
# run.mjs exits non-zero with a message saying so. run.mjs starts the shared server on a free loopback port
# with --threads 2 and --max-body-bytes 4 MiB, runs the tests (spec reporter; servers.test.mjs starts
# servers of its own), and always stops every server. A sanitizer build (LEMMM_SANITIZE) runs with
# --sanitized: wider time and memory bounds.
find_program(LEMMM_NODE_EXECUTABLE NAMES node nodejs)
if(NOT TARGET lemmm-server)
  message(STATUS "contract tests: no lemmm-server target (LEMMM_BUILD_SERVER=OFF), not registered")
elseif(NOT LEMMM_NODE_EXECUTABLE)
  message(STATUS "contract tests: node not found, not registered")
else()
  set(LEMMM_CONTRACT_ARGS)
  if(LEMMM_SANITIZE)
    list(APPEND LEMMM_CONTRACT_ARGS --sanitized --timeout 280)
  endif()
  add_test(NAME contract
           COMMAND ${LEMMM_NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run.mjs --server $<TARGET_FILE:lemmm-server> ${LEMMM_CONTRACT_ARGS}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(contract PROPERTIES LABELS contract TIMEOUT 300)
endif()
