cmake_minimum_required(VERSION 3.25)
project(facet VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "A software raster graphics system")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FACET_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(FACET_BUILD_TESTS "Build the test suite" ON)
option(FACET_BUILD_BENCH "Build the benchmarks" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(FacetModule)

find_package(glm REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

# Modules, in layer order: each links only the ones before it (DESIGN.md "Layers").
add_subdirectory(src/core)
add_subdirectory(src/raster)
add_subdirectory(src/clip)
add_subdirectory(src/xform)
add_subdirectory(src/pipeline)
add_subdirectory(src/geom)
add_subdirectory(src/shading)
add_subdirectory(src/hsr)
add_subdirectory(src/proc)
add_subdirectory(src/scene)

add_subdirectory(apps/facet)

if(FACET_BUILD_TESTS OR FACET_BUILD_BENCH)
  add_subdirectory(tests/reference)
endif()

if(FACET_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(FACET_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
