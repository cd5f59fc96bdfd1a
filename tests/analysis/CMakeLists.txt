# Tests of helix_analysis (trim, linearization, simulation). ctest names: analysis.<Suite>.<Test>.
if(NOT TARGET helix_analysis)
  return()
endif()
file(GLOB helix_analysis_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(analysis_tests ${helix_analysis_test_sources})
find_package(PNG REQUIRED)  # plot_test decodes the figures it draws
target_link_libraries(analysis_tests PRIVATE helix_analysis GTest::gtest_main PNG::PNG)
if(TARGET helix_aircraft_config)
  target_link_libraries(analysis_tests PRIVATE helix_aircraft_config)
  target_compile_definitions(analysis_tests PRIVATE HELIX_HAVE_AIRCRAFT_CONFIG=1)
endif()
target_compile_definitions(analysis_tests PRIVATE HELIX_SOURCE_DIR="${HELIX_SOURCE_DIR}")
gtest_discover_tests(analysis_tests TEST_PREFIX analysis. DISCOVERY_TIMEOUT 60)

# Benchmark (Google Benchmark; not a ctest): build/bin/analysis_bench.
if(HELIX_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(analysis_bench bench/analysis_bench.cpp)
    target_link_libraries(analysis_bench PRIVATE helix_analysis benchmark::benchmark)
    target_compile_definitions(analysis_bench PRIVATE HELIX_SOURCE_DIR="${HELIX_SOURCE_DIR}")
    target_compile_options(analysis_bench PRIVATE -O3)  # after tests/' -O1: benchmarks measure optimized code
  endif()
endif()

# Command-line checks of helix-analyze (exit codes and messages).
if(TARGET helix-analyze)
  set(_puma ${HELIX_SOURCE_DIR}/config/puma.xml)
  add_test(NAME analysis.cli.trim_json COMMAND helix-analyze trim --config ${_puma} --airspeed 60kt --json)
  set_tests_properties(analysis.cli.trim_json PROPERTIES PASS_REGULAR_EXPRESSION "\"converged\": true")
  add_test(NAME analysis.cli.bare_airspeed_is_an_error COMMAND helix-analyze trim --config ${_puma} --airspeed 100)
  set_tests_properties(analysis.cli.bare_airspeed_is_an_error PROPERTIES WILL_FAIL TRUE)
  add_test(NAME analysis.cli.bare_airspeed_message COMMAND helix-analyze trim --config ${_puma} --airspeed 100)
  set_tests_properties(analysis.cli.bare_airspeed_message PROPERTIES PASS_REGULAR_EXPRESSION "--airspeed: ")
  add_test(NAME analysis.cli.missing_config_fails COMMAND helix-analyze trim --config ${CMAKE_CURRENT_BINARY_DIR}/no_such.xml --airspeed 60kt)
  set_tests_properties(analysis.cli.missing_config_fails PROPERTIES WILL_FAIL TRUE)
  add_test(NAME analysis.cli.bad_input_spec COMMAND helix-analyze simulate --config ${_puma} --airspeed 60kt
           --duration 1s --input doublet:elevator:amp=0.1:start=1s:width=1s)
  set_tests_properties(analysis.cli.bad_input_spec PROPERTIES PASS_REGULAR_EXPRESSION "part 'elevator': unknown control")
  add_test(NAME analysis.cli.simulate_csv_layout
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/simulate_csv_check.sh $<TARGET_FILE:helix-analyze> ${_puma}
                   ${CMAKE_CURRENT_BINARY_DIR}/simulate_csv_check)
  set_tests_properties(analysis.cli.simulate_csv_layout PROPERTIES PASS_REGULAR_EXPRESSION "simulate_csv_check: ok")
  add_test(NAME analysis.cli.simulate_ground
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/simulate_ground_check.sh $<TARGET_FILE:helix-analyze> ${HELIX_SOURCE_DIR}/config
                   ${CMAKE_CURRENT_BINARY_DIR}/simulate_ground_check)
  set_tests_properties(analysis.cli.simulate_ground PROPERTIES PASS_REGULAR_EXPRESSION "simulate_ground_check: ok")
  add_test(NAME analysis.cli.sweep_csv_png COMMAND helix-analyze sweep --config ${_puma} --airspeed 0:40:20kt
           --csv ${CMAKE_CURRENT_BINARY_DIR}/sweep.csv --plot ${CMAKE_CURRENT_BINARY_DIR}/sweep.png)
  # validate on the Helisim Puma: the text table, --json and a missing reference (validate_cli_check.py).
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND)
    add_test(NAME analysis.cli.validate_table_and_json
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/validate_cli_check.py $<TARGET_FILE:helix-analyze>
                     ${HELIX_SOURCE_DIR})
    set_tests_properties(analysis.cli.validate_table_and_json PROPERTIES PASS_REGULAR_EXPRESSION "validate_cli_check: ok")
  endif()
  # Individual blades (--blade-model individual on the Puma): the periodic trim in text and JSON, the mean
  # linear model, the hub-loads CSV, and the errors of an azimuth step out of range and a bad blade model.
  add_test(NAME analysis.cli.trim_individual_json COMMAND helix-analyze trim --config ${_puma} --blade-model individual
           --airspeed 100kt --json)
  set_tests_properties(analysis.cli.trim_individual_json PROPERTIES PASS_REGULAR_EXPRESSION "\"n_per_rev\": {")
  add_test(NAME analysis.cli.trim_individual_text COMMAND helix-analyze trim --config ${_puma} --blade-model individual
           --airspeed 100kt)
  set_tests_properties(analysis.cli.trim_individual_text PROPERTIES PASS_REGULAR_EXPRESSION "converged.*4/rev \\(cos, sin\\): force")
  add_test(NAME analysis.cli.trim_individual_config COMMAND helix-analyze trim --config ${HELIX_SOURCE_DIR}/config/puma_individual.xml
           --airspeed 100kt --json)
  set_tests_properties(analysis.cli.trim_individual_config PROPERTIES PASS_REGULAR_EXPRESSION "\"n_per_rev\": {")
  add_test(NAME analysis.cli.linearize_individual COMMAND helix-analyze linearize --config ${_puma} --blade-model individual
           --airspeed 80kt --full-order --json)
  set_tests_properties(analysis.cli.linearize_individual PROPERTIES PASS_REGULAR_EXPRESSION "\"beta_d\\[main\\]\"")
  add_test(NAME analysis.cli.azimuth_step_out_of_range COMMAND helix-analyze trim --config ${_puma} --blade-model individual
           --airspeed 100kt --azimuth-step 45deg)
  set_tests_properties(analysis.cli.azimuth_step_out_of_range PROPERTIES PASS_REGULAR_EXPRESSION "--azimuth-step: ")
  add_test(NAME analysis.cli.azimuth_step_out_of_range_fails COMMAND helix-analyze trim --config ${_puma} --blade-model individual
           --airspeed 100kt --azimuth-step 45deg)
  set_tests_properties(analysis.cli.azimuth_step_out_of_range_fails PROPERTIES WILL_FAIL TRUE)
  add_test(NAME analysis.cli.bad_blade_model COMMAND helix-analyze trim --config ${_puma} --blade-model single --airspeed 100kt)
  set_tests_properties(analysis.cli.bad_blade_model PROPERTIES PASS_REGULAR_EXPRESSION "--blade-model: 'single' is not multiblade or individual")
  add_test(NAME analysis.cli.hub_loads_csv
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hub_loads_csv_check.sh $<TARGET_FILE:helix-analyze> ${_puma}
                   ${CMAKE_CURRENT_BINARY_DIR}/hub_loads_csv_check)
  set_tests_properties(analysis.cli.hub_loads_csv PROPERTIES PASS_REGULAR_EXPRESSION "hub_loads_csv_check: ok")
  add_test(NAME analysis.cli.linearize_mfile COMMAND helix-analyze linearize --config ${_puma} --airspeed 80kt
           --mfile ${CMAKE_CURRENT_BINARY_DIR}/puma80.m --json)
  set_tests_properties(analysis.cli.linearize_mfile PROPERTIES PASS_REGULAR_EXPRESSION "\"eigenvalues\"")
endif()
