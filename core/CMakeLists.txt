add_library(lemmm_core
  src/spline.cpp
  src/model_io.cpp
  src/kinematics.cpp
  src/geometry.cpp
  src/muscle_state.cpp
  src/trial.cpp
  src/optimization.cpp
  src/optimization_linear.cpp
  src/ipopt_solver.cpp
  src/pipeline.cpp)
target_include_directories(lemmm_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(lemmm_core
  PUBLIC Eigen3::Eigen
  PRIVATE lemmm_warnings nlohmann_json::nlohmann_json PkgConfig::IPOPT Threads::Threads)
target_compile_definitions(lemmm_core PRIVATE LEMMM_DATA_DIR="${LEMMM_DATA_DIR}")
# Ipopt's headers are third-party: no warnings from them.
get_target_property(_ipopt_inc PkgConfig::IPOPT INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(lemmm_core SYSTEM PRIVATE ${_ipopt_inc})
