# inputs.*: every program's command line and output files as a careless or hostile user drives them: the
# reproducers of the bad-input defects, each a regression test (exit codes, one-line messages, no hang).
set(_helix_input_programs helix-analyze fdm_node pilot_input_node logger_node autopilot_node flightgear_bridge helix-launch
  helix-replay)
foreach(program ${_helix_input_programs})
  if(NOT TARGET ${program})
    return()
  endif()
endforeach()
add_executable(inputs_tests command_line_test.cpp outputs_test.cpp)
target_link_libraries(inputs_tests PRIVATE GTest::gtest_main)
add_dependencies(inputs_tests ${_helix_input_programs})
target_compile_definitions(inputs_tests PRIVATE HELIX_SOURCE_DIR="${HELIX_SOURCE_DIR}"
  HELIX_BIN_DIR="$<TARGET_FILE_DIR:helix-analyze>" HELIX_SCRATCH="${CMAKE_CURRENT_BINARY_DIR}/scratch")
gtest_discover_tests(inputs_tests TEST_PREFIX "inputs." DISCOVERY_TIMEOUT 30
  PROPERTIES ENVIRONMENT "CYCLONEDDS_URI=file://${HELIX_SOURCE_DIR}/config/cyclonedds-local.xml" TIMEOUT 120)
