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
option(FACET_THREADED_TESTS_ONLY
       "Build and run only the test binaries whose tests start threads (the TSan preset)" OFF)
option(FACET_CCACHE "Compile through ccache where it is installed" ON)
# Unity builds: each target's sources compiled in batches of eight files, which parse the headers
# they share (the standard library, glm, GoogleTest, CLI11, JSON) once a batch instead of once a
# file; a release build takes about half the time. Files that compile the SIMD lanes for many
# shaders stay on their own, so that they compile in parallel (docs/testing.md).
option(FACET_UNITY_BUILD "Compile each target's sources in batches (a unity build)" ON)
set(CMAKE_UNITY_BUILD ${FACET_UNITY_BUILD})

# ccache, with the paths under the source folder hashed relative to it and the build folder left
# out of the hash, so that a checkout in another folder (CI's fresh clone) is served what this
# one compiled. (Nothing compiled depends on where the checkout lies but tests/support/paths.cpp.)
find_program(FACET_CCACHE_PROGRAM ccache)
if(FACET_CCACHE AND FACET_CCACHE_PROGRAM)
  set(facet_launcher ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_CURRENT_SOURCE_DIR}
                     CCACHE_NOHASHDIR=1 ${FACET_CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${facet_launcher})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${facet_launcher})
endif()
# __FILE__ (which GoogleTest's assertions expand) and the debug information name files relative
# to the checkout, so that what a file compiles to does not depend on where the checkout lies.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-ffile-prefix-map=${CMAKE_CURRENT_SOURCE_DIR}/=)
endif()

# Position-independent code everywhere, so that the modules link into the drop-in shared
# libraries (src/dropin/) as well as into programs; without semantic interposition, so that
# calls between a library's own functions stay direct and inlinable, as in a program.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-fno-semantic-interposition)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(FacetModule)

find_package(glm REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(glslang REQUIRED)
# LLVM 15 (Debian's llvm-15-dev, the shared libLLVM), the GLSL JIT's code generator; its headers
# as the system's, so that Facet's warnings stay Facet's.
find_package(LLVM 15 REQUIRED CONFIG HINTS /usr/lib/llvm-15/lib/cmake/llvm)
add_library(facet_llvm INTERFACE)
target_include_directories(facet_llvm SYSTEM INTERFACE ${LLVM_INCLUDE_DIRS})
separate_arguments(facet_llvm_definitions NATIVE_COMMAND ${LLVM_DEFINITIONS})
target_compile_options(facet_llvm INTERFACE ${facet_llvm_definitions})
target_link_libraries(facet_llvm INTERFACE LLVM)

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
add_subdirectory(src/glsl)
add_subdirectory(src/gl)
add_subdirectory(src/glu)
add_subdirectory(src/glut)
add_subdirectory(src/dropin)

add_subdirectory(apps/facet)
# The texts' GLUT programs, built against Debian's freeglut (run on Facet through the drop-in).
add_subdirectory(examples/glut)
# The texts' shader programs, built against Debian's GLEW and freeglut.
add_subdirectory(examples/glsl)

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
