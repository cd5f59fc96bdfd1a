# Flight model tests (engineer C2): rotor, flapping, mixing, tail rotor, surfaces, assembly.
# Each executable is registered with ctest as model.<suite>.<test>.
function(helix_model_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE helix_model GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${name} TEST_PREFIX "model." DISCOVERY_TIMEOUT 60)
endfunction()

helix_model_test(model_mixing_test mixing_test.cpp)
helix_model_test(model_rotor_test rotor_hover_test.cpp rotor_flap_test.cpp rotor_mirror_test.cpp rotor_kernel_test.cpp)
helix_model_test(model_components_test components_test.cpp)
helix_model_test(model_assembly_test assembly_test.cpp)
helix_model_test(model_interaction_test interaction_test.cpp)
helix_model_test(model_flight_test ground_contact_test.cpp drive_train_test.cpp)
helix_model_test(model_individual_blade_test individual_blade_test.cpp)
# The model's internal vector kernels (fdm_node/model/src headers).
helix_model_test(model_kernel_internals_test simd_helpers_test.cpp)
target_include_directories(model_kernel_internals_test PRIVATE ${HELIX_SOURCE_DIR}/fdm_node/model/src)
# Separate executable: replaces the global operator new to count allocations.
helix_model_test(model_alloc_test alloc_test.cpp)

# config/puma.xml through the config reader vs the hand-built fixture (when the reader is in the tree).
if(TARGET helix_aircraft_config)
  helix_model_test(model_puma_config_test puma_config_test.cpp)
  target_link_libraries(model_puma_config_test PRIVATE helix_aircraft_config)
  target_compile_definitions(model_puma_config_test PRIVATE HELIX_SOURCE_DIR="${HELIX_SOURCE_DIR}")
endif()

# The rotor in forward flight against an independent calculation (tests/model/independent/), whose
# reference file the second test recomputes.
find_package(nlohmann_json 3.11 REQUIRED)
helix_model_test(model_rotor_forward_flight_test rotor_forward_flight_test.cpp)
target_link_libraries(model_rotor_forward_flight_test PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(model_rotor_forward_flight_test PRIVATE HELIX_SOURCE_DIR="${HELIX_SOURCE_DIR}")
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy, scipy" RESULT_VARIABLE helix_scipy_missing
                  OUTPUT_QUIET ERROR_QUIET)
endif()
if(Python3_Interpreter_FOUND AND NOT helix_scipy_missing)
  add_test(NAME model.independent.forward_flight_reference
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/independent/forward_flight_rotor.py
                   --check ${CMAKE_CURRENT_SOURCE_DIR}/data/forward_flight_rotor.json)
else()
  message(WARNING "python3 with numpy and scipy not found: model.independent.forward_flight_reference not registered (scripts/bootstrap installs them)")
endif()

# The rotor kernel's hot loops vectorized by the build's compiler, in every target clone
# (tests/model/check_vectorized.py); it compiles with the Release flags, without the sanitizers (whose
# instrumentation keeps loops scalar).
if(Python3_Interpreter_FOUND AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_BUILD_TYPE STREQUAL "Release"
   AND NOT HELIX_SANITIZE)
  add_test(NAME model.build.hot_loops_vectorized
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_vectorized.py ${CMAKE_BINARY_DIR}
                   ${HELIX_SOURCE_DIR}/fdm_node/model/src/rotor.cpp
                   ${HELIX_SOURCE_DIR}/fdm_node/model/src/flapping.cpp)
endif()
