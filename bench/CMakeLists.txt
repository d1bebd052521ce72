find_package(benchmark REQUIRED)
add_executable(lemmm_bench bench_core.cpp)
target_link_libraries(lemmm_bench PRIVATE lemmm_core benchmark::benchmark nlohmann_json::nlohmann_json lemmm_warnings)
target_compile_definitions(lemmm_bench PRIVATE LEMMM_DATA_DIR="${LEMMM_DATA_DIR}")
