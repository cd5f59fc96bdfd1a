# Helix — real-time helicopter flight simulator (Van Hoydonck & Pavel, AIAA 2007-6616, rebuilt).
cmake_minimum_required(VERSION 3.25)
# Cyclone's idlc generates C, so C is a project language (DESIGN.md §1).
project(helix VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

add_compile_options(
  $<$<COMPILE_LANGUAGE:CXX>:-Wall> $<$<COMPILE_LANGUAGE:CXX>:-Wextra> $<$<COMPILE_LANGUAGE:CXX>:-Wpedantic>)

# Source tree root, used by tests to find config/ and the test data.
set(HELIX_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

option(HELIX_BUILD_TESTS "Build the tests" ON)
option(HELIX_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# ASan + UBSan for everything (tests/run --sanitize uses a build-sanitize tree with it); the fuzz tree
# (tests/fuzz, clang) adds libFuzzer's coverage instrumentation.
option(HELIX_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HELIX_FUZZERS "Build the libFuzzer targets of tests/fuzz only (a clang tree)" OFF)
if(HELIX_SANITIZE OR HELIX_FUZZERS)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# What an interpreter built without ASan must preload to load a module of the sanitizer tree (the tests of
# python/ and the README's python3 commands): the ASan runtime first, with libstdc++ beside it (ASan
# intercepts __cxa_throw only when libstdc++ is loaded at its start).
if(HELIX_SANITIZE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE helix_libasan
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so OUTPUT_VARIABLE helix_libstdcxx
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(HELIX_SANITIZER_PRELOAD "${helix_libasan} ${helix_libstdcxx}")
endif()
# The fuzz tree (clang): libFuzzer's coverage instrumentation; GCC's pragmas and OpenMP-simd hints that
# clang does not take are not warned about.
if(HELIX_FUZZERS)
  add_compile_options(-fsanitize=fuzzer-no-link -Wno-unknown-pragmas -Wno-pass-failed)
endif()

if(HELIX_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
endif()

# Wire types and binding first (the nodes test for the helix_dds target); the physics (Eigen only) and the
# config reader (libxml2) build without DDS.
add_subdirectory(common)
add_subdirectory(idl)
add_subdirectory(fdm_node)
add_subdirectory(pilot_input_node)
add_subdirectory(logger_node)
# Attached nodes: FlightGear visual bridge and autopilot.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/flightgear_bridge/CMakeLists.txt)
  add_subdirectory(flightgear_bridge)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/autopilot_node/CMakeLists.txt)
  add_subdirectory(autopilot_node)
endif()
add_subdirectory(replay)
add_subdirectory(launch)
# The Python package over the model and the analyses (docs/python.md).
add_subdirectory(python)
if(HELIX_BUILD_TESTS)
  add_subdirectory(tests)
elseif(HELIX_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
