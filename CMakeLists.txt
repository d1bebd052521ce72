cmake_minimum_required(VERSION 3.25)
project(lemmm VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(Warnings)
include(Sanitizers)
include(Dependencies)

option(LEMMM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(LEMMM_BUILD_BENCH "Build the Google Benchmarks" ON)
option(LEMMM_BUILD_SERVER "Build lemmm-server" ON)

# Where the bundled model and trial live; compiled in as defaults, overridable at run time.
set(LEMMM_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data" CACHE PATH "Directory holding models/ and trials/")

add_subdirectory(core)
if(LEMMM_BUILD_SERVER)
  add_subdirectory(server)
endif()
if(LEMMM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LEMMM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
