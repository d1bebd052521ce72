# One test file per source file (MuJoCo's convention), all in one binary per concern.
function(lemmm_test name)
  cmake_parse_arguments(T "" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main lemmm_warnings)
  target_compile_definitions(${name} PRIVATE LEMMM_DATA_DIR="${LEMMM_DATA_DIR}")
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${T_LABEL}")
endfunction()

lemmm_test(core_tests LABEL unit
  SOURCES spline_test.cpp model_test.cpp model_transforms_test.cpp kinematics_test.cpp geometry_test.cpp
          muscle_state_test.cpp trial_test.cpp trial_alignment_test.cpp optimization_test.cpp pipeline_test.cpp
          gait_cycle_test.cpp emg_timing_test.cpp signal_test.cpp emg_processing_test.cpp
          emg_channels_test.cpp
  LIBS lemmm_core)
target_compile_definitions(core_tests PRIVATE LEMMM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# One file per solver (core/src/optimization/), on tiny problems with known optima; they reach the solvers'
# internal header.
lemmm_test(solver_tests LABEL unit
  SOURCES optimization/dual_newton_test.cpp optimization/bounded_least_squares_test.cpp optimization/active_set_test.cpp
          optimization/interior_point_test.cpp optimization/bounded_simplex_test.cpp optimization/min_max_test.cpp
          optimization/frame_policy_test.cpp
  LIBS lemmm_core)
target_include_directories(solver_tests PRIVATE ${CMAKE_SOURCE_DIR}/core/src)
# service/: one test file per source file (tests/unit/service/).
lemmm_test(service_tests LABEL unit
  SOURCES service/request_decoder_test.cpp service/json_document_test.cpp service/request_options_test.cpp
          service/request_multipart_test.cpp service/request_limits_test.cpp
          service/response_writer_test.cpp service/engine_test.cpp service/problems_test.cpp service/provenance_test.cpp
          service/model_cache_test.cpp service/warnings_test.cpp service/trial_checks_test.cpp
          service/json_writer_test.cpp service/subject_test.cpp service/tables_test.cpp service/api_test.cpp
  LIBS lemmm_service)
target_compile_definitions(service_tests PRIVATE LEMMM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
lemmm_test(concurrency_tests LABEL concurrency SOURCES service/concurrency_test.cpp service/worker_pool_test.cpp LIBS lemmm_service)
lemmm_test(validation_tests LABEL unit SOURCES validation_test.cpp LIBS lemmm_core)
# server/: HTTP, flags, metrics, the CPU quota (tests/unit/server/).
if(LEMMM_BUILD_SERVER)
  lemmm_test(http_tests LABEL unit
    SOURCES server/http_server_test.cpp server/metrics_test.cpp server/cpu_quota_test.cpp server/server_flags_test.cpp
            server/negotiate_test.cpp server/routes_test.cpp
    LIBS lemmm_http)
  target_compile_definitions(http_tests PRIVATE LEMMM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()
# Allocation counting replaces global operator new: its own binary, and not under sanitizers (they own
# the allocator). It links its own build of the core with Eigen's run-time allocation guard
# (EIGEN_RUNTIME_NO_MALLOC, tests/support/eigen_malloc_guard.hpp), which the test itself is compiled with too.
if(NOT LEMMM_SANITIZE)
  set(_guard ${CMAKE_SOURCE_DIR}/tests/support/eigen_malloc_guard.hpp)
  add_library(lemmm_core_alloc_guard STATIC ${LEMMM_CORE_SOURCES})
  lemmm_core_setup(lemmm_core_alloc_guard)
  target_compile_definitions(lemmm_core_alloc_guard PUBLIC EIGEN_RUNTIME_NO_MALLOC)
  target_compile_options(lemmm_core_alloc_guard PUBLIC "SHELL:-include ${_guard}")
  lemmm_test(allocation_tests LABEL unit SOURCES allocation_test.cpp LIBS lemmm_core_alloc_guard)
endif()
# lemmm_formats (formats/): one test file per source file, on the fixtures of tests/data/ (opensim/, thesis/).
lemmm_test(formats_tests LABEL unit
  SOURCES formats/storage_reader_test.cpp formats/storage_writer_test.cpp formats/trial_assembly_test.cpp
          formats/thesis_input_test.cpp formats/thesis_output_test.cpp formats/scale_set_test.cpp
          formats/external_loads_test.cpp formats/osim_bodies_test.cpp formats/gait2392_segments_test.cpp formats/c3d_test.cpp
  LIBS lemmm_formats)
# LEMMM_SHARED_DIR: the recordings of ../shared/data/trials/ too large to copy (task.c3d, 2.5 MB); the tests
# that read them skip when it is absent.
target_compile_definitions(formats_tests PRIVATE LEMMM_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data"
                                                 LEMMM_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
