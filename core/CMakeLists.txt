set(LEMMM_CORE_SOURCES
  src/errors.cpp
  src/spline.cpp
  src/model.cpp
  src/model_io.cpp
  src/model_transforms.cpp
  src/kinematics.cpp
  src/geometry.cpp
  src/muscle_state.cpp
  src/trial.cpp
  src/gait_cycle.cpp
  src/signal.cpp
  src/emg_processing.cpp
  src/emg_channels.cpp
  src/emg_timing.cpp
  src/optimization/separable.cpp
  src/optimization/dual_newton.cpp
  src/optimization/bounded_least_squares.cpp
  src/optimization/active_set.cpp
  src/optimization/interior_point.cpp
  src/optimization/bounded_simplex.cpp
  src/optimization/min_max.cpp
  src/optimization/ipopt_solver.cpp
  src/optimization/frame_policy.cpp
  src/pipeline.cpp)
list(TRANSFORM LEMMM_CORE_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
set(LEMMM_CORE_SOURCES ${LEMMM_CORE_SOURCES} CACHE INTERNAL "the core's sources (tests build them again with an allocation guard)")

# lemmm_core_setup(target): what every build of the core's sources needs.
function(lemmm_core_setup target)
  target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/include
                                       PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/src)
  target_link_libraries(${target}
    PUBLIC Eigen3::Eigen
    PRIVATE lemmm_warnings nlohmann_json::nlohmann_json PkgConfig::IPOPT Threads::Threads)
  target_compile_definitions(${target} PRIVATE LEMMM_DATA_DIR="${LEMMM_DATA_DIR}")
  # Ipopt's headers are third-party: no warnings from them.
  get_target_property(_ipopt_inc PkgConfig::IPOPT INTERFACE_INCLUDE_DIRECTORIES)
  target_include_directories(${target} SYSTEM PRIVATE ${_ipopt_inc})
endfunction()

add_library(lemmm_core ${LEMMM_CORE_SOURCES})
lemmm_core_setup(lemmm_core)
