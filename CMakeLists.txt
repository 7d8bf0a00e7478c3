# Gerotor Studio: a gerotor pump design tool with fast analytical simulation.
# core/ is plain C++20 (no Qt, no OpenCASCADE); cli/ is a thin face over it.
cmake_minimum_required(VERSION 3.25)
project(GerotorStudio VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(GEROTOR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GEROTOR_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

set(GEROTOR_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

add_subdirectory(core)
add_subdirectory(cli)

if(GEROTOR_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(GEROTOR_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
