# lemmm_service: a request decoded and checked (JSON or files), computed by the Engine on the worker pool,
# and written as JSON or tables. The server, the command line and the Python bindings link it; it knows
# nothing of HTTP. nlohmann-json and libcrypto stay private.
add_library(lemmm_service
  src/api.cpp src/problems.cpp src/request_limits.cpp
  src/json_document.cpp src/request_decoder.cpp src/request_options.cpp src/request_multipart.cpp src/trial_checks.cpp
  src/subject.cpp src/model_cache.cpp src/worker_pool.cpp src/engine.cpp
  src/json_writer.cpp src/warnings.cpp src/response_writer.cpp src/tables.cpp src/provenance.cpp)
target_include_directories(lemmm_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(lemmm_service PUBLIC lemmm_core lemmm_formats Threads::Threads
                      PRIVATE lemmm_warnings nlohmann_json::nlohmann_json PkgConfig::LIBCRYPTO)
