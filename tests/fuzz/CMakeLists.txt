# libFuzzer harnesses (clang only). Two ways to build:
#   from the root:  CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DVRPC_FUZZ=ON
#   standalone:     CC=clang CXX=clang++ cmake -S tests/fuzz -B build-fuzz -G Ninja
# The harness compiles the sources of the modules it exercises itself, so
# that they carry the fuzzer's coverage and the sanitizers whatever the
# flags of the rest of the build.
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.25)
  project(vrpc_fuzz LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE RelWithDebInfo)
  endif()
  get_filename_component(VRPC_FUZZ_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
else()
  set(VRPC_FUZZ_ROOT ${PROJECT_SOURCE_DIR})
endif()

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzz harnesses need clang: configure with CC=clang CXX=clang++")
endif()

set(VRPC_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
# From compiler/common only what ltl and spec use (the rest needs OpenSSL etc.).
file(GLOB vrpc_fuzz_module_srcs CONFIGURE_DEPENDS
     ${VRPC_FUZZ_ROOT}/compiler/ltl/*.cc
     ${VRPC_FUZZ_ROOT}/compiler/spec/*.cc)
list(APPEND vrpc_fuzz_module_srcs ${VRPC_FUZZ_ROOT}/compiler/common/source.cc
     ${VRPC_FUZZ_ROOT}/compiler/common/diagnostic.cc)

add_executable(parse_fuzzer parse_fuzzer.cc ${vrpc_fuzz_module_srcs})
target_include_directories(parse_fuzzer PRIVATE ${VRPC_FUZZ_ROOT})
target_compile_options(parse_fuzzer PRIVATE ${VRPC_FUZZ_FLAGS} -g)
target_link_options(parse_fuzzer PRIVATE ${VRPC_FUZZ_FLAGS})

# hoa_fuzzer: the HOA reader (compiler/automata) with BuDDy.
find_library(VRPC_FUZZ_BUDDY bdd REQUIRED)
file(GLOB vrpc_fuzz_automata_srcs CONFIGURE_DEPENDS ${VRPC_FUZZ_ROOT}/compiler/automata/*.cc)
add_executable(hoa_fuzzer hoa_fuzzer.cc ${vrpc_fuzz_module_srcs} ${vrpc_fuzz_automata_srcs})
target_include_directories(hoa_fuzzer PRIVATE ${VRPC_FUZZ_ROOT})
target_compile_options(hoa_fuzzer PRIVATE ${VRPC_FUZZ_FLAGS} -g)
target_link_options(hoa_fuzzer PRIVATE ${VRPC_FUZZ_FLAGS})
target_link_libraries(hoa_fuzzer PRIVATE ${VRPC_FUZZ_BUDDY})
