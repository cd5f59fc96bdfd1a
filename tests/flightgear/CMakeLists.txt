# FlightGear bridge tests (ctest names flightgear.*): packet layout and byte order, geodetic conversion against
# closed forms, and the bridge process end to end (VehicleState over DDS in, UDP on loopback out; domain 171).
if(TARGET helix_flightgear)
  add_executable(flightgear_unit_tests packet_test.cpp geodetic_test.cpp)
  target_link_libraries(flightgear_unit_tests PRIVATE helix_flightgear GTest::gtest_main)
  gtest_discover_tests(flightgear_unit_tests TEST_PREFIX "flightgear." DISCOVERY_TIMEOUT 30)

  # helix_test_child_process: tests/support (defined later, referred to at generate time).
  add_executable(flightgear_bridge_tests bridge_test.cpp)
  target_link_libraries(flightgear_bridge_tests PRIVATE helix_flightgear helix_test_child_process GTest::gtest_main)
  target_compile_definitions(flightgear_bridge_tests PRIVATE BRIDGE_PATH="$<TARGET_FILE:flightgear_bridge>")
  add_dependencies(flightgear_bridge_tests flightgear_bridge)
  gtest_discover_tests(flightgear_bridge_tests TEST_PREFIX "flightgear." DISCOVERY_TIMEOUT 30
    PROPERTIES ENVIRONMENT "CYCLONEDDS_URI=file://${HELIX_SOURCE_DIR}/config/cyclonedds-local.xml" TIMEOUT 60)
endif()

# The real FlightGear (when fgfs is installed; skipped with a message otherwise): fgfs under Xvfb follows
# fdm_node through the bridge, read back over FlightGear's telnet property server.
if(TARGET flightgear_bridge AND TARGET fdm_node)
  add_test(NAME flightgear.fgfs_follows_the_fdm
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fgfs_session.sh $<TARGET_FILE_DIR:fdm_node> ${HELIX_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/fgfs_session)
  set_tests_properties(flightgear.fgfs_follows_the_fdm PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 700
    ENVIRONMENT "CYCLONEDDS_URI=file://${HELIX_SOURCE_DIR}/config/cyclonedds-local.xml")
endif()
