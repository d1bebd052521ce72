# Live contract tests of lemmm-server against api/openapi.yaml (Node 20+, node:test; see run.mjs).
# Assumes `npm ci` has already been run in this directory (the project's test script does it); without it
# run.mjs exits non-zero with a message saying so. run.mjs starts the server on a free loopback port with
# --threads 2 and a small --max-body-bytes, runs the tests (spec reporter), and always stops the server.
find_program(LEMMM_NODE_EXECUTABLE NAMES node nodejs)
if(NOT TARGET lemmm-server)
  message(STATUS "contract tests: no lemmm-server target (LEMMM_BUILD_SERVER=OFF), not registered")
elseif(NOT LEMMM_NODE_EXECUTABLE)
  message(STATUS "contract tests: node not found, not registered")
else()
  add_test(NAME contract
           COMMAND ${LEMMM_NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run.mjs --server $<TARGET_FILE:lemmm-server>
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(contract PROPERTIES LABELS contract TIMEOUT 300)
endif()
