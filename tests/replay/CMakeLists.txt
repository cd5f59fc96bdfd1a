# helix-replay (ctest names replay.*): a recorded headless session republished bit for bit (domain 43).
if(TARGET helix-replay AND TARGET helix-launch)
  add_executable(replay_tests replay_test.cpp)
  target_link_libraries(replay_tests PRIVATE helix_replay helix_dds helix_test_child_process GTest::gtest_main)
  target_compile_definitions(replay_tests PRIVATE HELIX_SOURCE_DIR="${HELIX_SOURCE_DIR}"
    LAUNCH_PATH="$<TARGET_FILE:helix-launch>" REPLAY_PATH="$<TARGET_FILE:helix-replay>")
  add_dependencies(replay_tests helix-replay helix-launch fdm_node pilot_input_node logger_node)
  gtest_discover_tests(replay_tests TEST_PREFIX "replay." DISCOVERY_TIMEOUT 30
    PROPERTIES ENVIRONMENT "CYCLONEDDS_URI=file://${HELIX_SOURCE_DIR}/config/cyclonedds-local.xml" TIMEOUT 200)
endif()
