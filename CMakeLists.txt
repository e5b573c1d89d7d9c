# vrpc: formal-methods mission compiler, verifier and runtime for legged robots.
# Module layout and the allowed dependency direction: docs/ARCHITECTURE.md.
cmake_minimum_required(VERSION 3.25)
project(vrpc VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(VRPC_BUILD_TESTS "Build the test suite" ON)
option(VRPC_BUILD_BENCH "Build the benchmarks" ON)
option(VRPC_FUZZ "Build libFuzzer harnesses (needs clang)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# Dependencies (Debian 12 packages; scripts/install-deps.sh installs them).
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_path(BUDDY_INCLUDE_DIR bdd.h REQUIRED)
# The static archive when present (Debian's libbdd-dev ships it, built as
# position-independent code): BuDDy's reference counting and operations are
# called for every guard copy, and direct calls are cheaper than calls
# through the PLT into a shared object (2.5% fewer instructions translating
# the robotics formulas around the median).
find_library(BUDDY_LIBRARY NAMES libbdd.a bdd REQUIRED)
add_library(buddy::bdd UNKNOWN IMPORTED)
set_target_properties(buddy::bdd PROPERTIES IMPORTED_LOCATION ${BUDDY_LIBRARY}
                                            INTERFACE_INCLUDE_DIRECTORIES ${BUDDY_INCLUDE_DIR})

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(VrpcModule)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Every target sees the tree root, so includes read "compiler/ltl/formula.h".
include_directories(${PROJECT_SOURCE_DIR})

add_subdirectory(compiler)
add_subdirectory(verify)
add_subdirectory(runtime)

if(VRPC_FUZZ)
  add_subdirectory(tests/fuzz)  # libFuzzer harnesses (clang); see tests/fuzz/README.md
endif()

# Support code of the tests and the benchmarks (generated maps and worlds,
# the random mission generator): tests/support.
if(VRPC_BUILD_TESTS OR VRPC_BUILD_BENCH)
  add_subdirectory(tests/support)
endif()

if(VRPC_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(VRPC_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
