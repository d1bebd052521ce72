# The lemmm command line (cli/): the end-to-end test against lemmm-server (Node 20+, node:test, no npm
# packages: cli.test.mjs starts the server with tests/contract/lib/server.mjs), and the unit tests of the
# CLI's own files.
# The CLI's own files, one test file per source file (lemmm_test: tests/unit/CMakeLists.txt): they need no
# server (a -DLEMMM_BUILD_SERVER=OFF build runs them).
lemmm_test(cli_tests LABEL unit SOURCES command_line_test.cpp trial_sources_test.cpp messages_test.cpp LIBS lemmm_cli)
target_compile_definitions(cli_tests PRIVATE LEMMM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

find_program(LEMMM_NODE_EXECUTABLE NAMES node nodejs)
if(NOT TARGET lemmm-server)
  message(STATUS "cli tests: no lemmm-server target, the end-to-end test against it is not registered")
elseif(LEMMM_NODE_EXECUTABLE)
  add_test(NAME cli
           COMMAND ${LEMMM_NODE_EXECUTABLE} --test --test-reporter=spec ${CMAKE_CURRENT_SOURCE_DIR}/cli.test.mjs
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(cli PROPERTIES LABELS cli TIMEOUT 300
                       ENVIRONMENT "LEMMM_CLI=$<TARGET_FILE:lemmm>;LEMMM_SERVER=$<TARGET_FILE:lemmm-server>")
else()
  message(STATUS "cli tests: node not found, the end-to-end test is not registered")
endif()
