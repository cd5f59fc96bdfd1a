# fuzz.*: libFuzzer targets for the configuration reader and the launch-file reader. libFuzzer needs clang's
# coverage instrumentation, so the targets build in a second tree (<build>/fuzz) configured with clang,
# AddressSanitizer and UndefinedBehaviorSanitizer (HELIX_FUZZERS=ON); this directory builds them there
# (ExternalProject, part of the normal build) and runs each for a short deterministic time in ctest.
# scripts/bootstrap installs clang and libFuzzer (Debian clang, libclang-rt-14-dev).

# Inside the clang tree: the instrumented targets.
if(HELIX_FUZZERS)
  add_executable(fuzz_config_reader config_reader_fuzzer.cpp)
  target_link_libraries(fuzz_config_reader PRIVATE helix_aircraft_config helix_analysis helix_model)
  add_executable(fuzz_launch_file launch_file_fuzzer.cpp)
  target_link_libraries(fuzz_launch_file PRIVATE helix_launch_core)
  foreach(target fuzz_config_reader fuzz_launch_file)
    target_compile_definitions(${target} PRIVATE HELIX_SOURCE_DIR="${HELIX_SOURCE_DIR}")
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
  return()
endif()

# The sanitizer tree (tests/run --sanitize) runs the other tests; the fuzz runs belong to the normal tree.
if(HELIX_SANITIZE)
  return()
endif()

# Seconds each target runs in ctest (about a minute: tests/run stays well under 15 minutes).
set(HELIX_FUZZ_SECONDS 60 CACHE STRING "Seconds of each deterministic fuzz run in ctest")
option(HELIX_FUZZ_TESTS "Build the libFuzzer targets with clang and run them in ctest" ON)

# clang++ that links libFuzzer with both sanitizers (a compile-and-link probe).
find_program(HELIX_FUZZ_CLANGXX NAMES clang++ clang++-14)
find_program(HELIX_FUZZ_CLANG NAMES clang clang-14)
set(_fuzz_missing "")
if(NOT HELIX_FUZZ_TESTS)
  set(_fuzz_missing "HELIX_FUZZ_TESTS is OFF")
elseif(NOT HELIX_FUZZ_CLANGXX OR NOT HELIX_FUZZ_CLANG)
  set(_fuzz_missing "clang++ not found (Debian: clang libclang-rt-14-dev; scripts/bootstrap installs them)")
else()
  set(_probe ${CMAKE_CURRENT_BINARY_DIR}/libfuzzer_probe.cpp)
  file(WRITE ${_probe} "#include <cstddef>\n#include <cstdint>\nextern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }\n")
  execute_process(COMMAND ${HELIX_FUZZ_CLANGXX} -fsanitize=fuzzer,address,undefined ${_probe} -o ${CMAKE_CURRENT_BINARY_DIR}/libfuzzer_probe
                  RESULT_VARIABLE _probe_result OUTPUT_QUIET ERROR_QUIET)
  if(NOT _probe_result EQUAL 0)
    set(_fuzz_missing "${HELIX_FUZZ_CLANGXX} cannot link libFuzzer with ASan+UBSan (Debian: libclang-rt-14-dev)")
  endif()
endif()

set(_fuzz_targets config_reader launch_file)
if(_fuzz_missing)
  # Said plainly in the test output, and counted as skipped (exit 77), never as passed.
  foreach(name ${_fuzz_targets})
    add_test(NAME fuzz.${name} COMMAND sh -c "echo 'fuzz.${name}: SKIPPED: ${_fuzz_missing}'; exit 77")
    set_tests_properties(fuzz.${name} PROPERTIES SKIP_RETURN_CODE 77)
  endforeach()
  return()
endif()

include(ExternalProject)
set(_fuzz_dir ${CMAKE_BINARY_DIR}/fuzz)
set(_fuzz_args
  -DCMAKE_C_COMPILER=${HELIX_FUZZ_CLANG} -DCMAKE_CXX_COMPILER=${HELIX_FUZZ_CLANGXX} -DCMAKE_BUILD_TYPE=RelWithDebInfo
  -DHELIX_FUZZERS=ON -DHELIX_BUILD_TESTS=OFF -DHELIX_BUILD_BENCHMARKS=OFF)
if(CMAKE_CXX_COMPILER_LAUNCHER)
  list(APPEND _fuzz_args -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER} -DCMAKE_C_COMPILER_LAUNCHER=${CMAKE_C_COMPILER_LAUNCHER})
endif()
ExternalProject_Add(helix_fuzzers
  SOURCE_DIR ${HELIX_SOURCE_DIR}
  BINARY_DIR ${_fuzz_dir}
  CMAKE_ARGS ${_fuzz_args}
  BUILD_COMMAND ${CMAKE_COMMAND} --build ${_fuzz_dir} --target fuzz_config_reader fuzz_launch_file
  BUILD_ALWAYS ON
  INSTALL_COMMAND "")

# Dictionaries of the schemas' names, and the seed directories of each target.
set(_config_dict ${CMAKE_CURRENT_BINARY_DIR}/config_reader.dict)
set(_launch_dict ${CMAKE_CURRENT_BINARY_DIR}/launch_file.dict)
execute_process(COMMAND ${CMAKE_COMMAND} -DOUT=${_config_dict}
  "-DXSDS=${HELIX_SOURCE_DIR}/config/hfdm_config.xsd;${HELIX_SOURCE_DIR}/config/inflow_models.xsd"
  -P ${CMAKE_CURRENT_SOURCE_DIR}/make_dictionary.cmake)
execute_process(COMMAND ${CMAKE_COMMAND} -DOUT=${_launch_dict} -DXSDS=${HELIX_SOURCE_DIR}/launch/launch.xsd
  -P ${CMAKE_CURRENT_SOURCE_DIR}/make_dictionary.cmake)
set(_config_seeds ${HELIX_SOURCE_DIR}/config ${HELIX_SOURCE_DIR}/config/validation ${HELIX_SOURCE_DIR}/tests/config/bad
  ${HELIX_SOURCE_DIR}/tests/config/good)
set(_launch_seeds ${HELIX_SOURCE_DIR}/launch ${CMAKE_CURRENT_SOURCE_DIR}/launch_seeds)

add_test(NAME fuzz.config_reader
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh ${_fuzz_dir}/bin/fuzz_config_reader ${CMAKE_CURRENT_BINARY_DIR}/config_reader
          ${HELIX_FUZZ_SECONDS} ${_config_dict} ${_config_seeds})
add_test(NAME fuzz.launch_file
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh ${_fuzz_dir}/bin/fuzz_launch_file ${CMAKE_CURRENT_BINARY_DIR}/launch_file
          ${HELIX_FUZZ_SECONDS} ${_launch_dict} ${_launch_seeds})
math(EXPR _fuzz_timeout "${HELIX_FUZZ_SECONDS} * 3 + 120")
set_tests_properties(fuzz.config_reader fuzz.launch_file PROPERTIES TIMEOUT ${_fuzz_timeout}
  ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=0;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
