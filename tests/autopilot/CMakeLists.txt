# Autopilot tests (ctest names autopilot.*): gains file errors, schedule fit, the offline closed loop on the Puma
# (controller + model::rk4_step, no DDS) and, with fdm_node and pilot_stub, the DDS handover (domains 172..175).
if(TARGET helix_autopilot)
  add_executable(autopilot_unit_tests gains_test.cpp schedule_test.cpp hover_hold_test.cpp takeoff_test.cpp)
  target_link_libraries(autopilot_unit_tests PRIVATE helix_autopilot helix_aircraft_config helix_dds GTest::gtest_main)
  target_compile_definitions(autopilot_unit_tests PRIVATE HELIX_SOURCE_DIR="${HELIX_SOURCE_DIR}")
  gtest_discover_tests(autopilot_unit_tests TEST_PREFIX "autopilot." DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 600)

  # pilot_stub (tests/node) and helix_test_child_process (tests/support) are defined later, in alphabetical
  # order: test for the stub's source, refer to both at generate time.
  if(TARGET autopilot_node AND TARGET fdm_node AND EXISTS ${HELIX_SOURCE_DIR}/tests/node/pilot_stub.cpp)
    add_executable(autopilot_session_tests session_test.cpp)
    target_link_libraries(autopilot_session_tests PRIVATE helix_dds helix_test_child_process GTest::gtest_main)
    target_compile_definitions(autopilot_session_tests PRIVATE HELIX_SOURCE_DIR="${HELIX_SOURCE_DIR}"
      FDM_NODE_PATH="$<TARGET_FILE:fdm_node>" PILOT_STUB_PATH="$<TARGET_FILE:pilot_stub>"
      AUTOPILOT_PATH="$<TARGET_FILE:autopilot_node>")
    add_dependencies(autopilot_session_tests fdm_node pilot_stub autopilot_node)
    gtest_discover_tests(autopilot_session_tests TEST_PREFIX "autopilot." DISCOVERY_TIMEOUT 30
      PROPERTIES ENVIRONMENT "CYCLONEDDS_URI=file://${HELIX_SOURCE_DIR}/config/cyclonedds-local.xml" TIMEOUT 300)
  endif()
endif()
