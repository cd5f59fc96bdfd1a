# fdm_node: the real-time node. fdm_node_core (sim core, pilot channel, timing) has no DDS and is tested
# alone; the executable adds the DDS I/O. The periodic loop is the nodes' one (helix_timing, idl/).
add_library(fdm_node_core STATIC sim_core.cpp pilot_channel.cpp frame_log.cpp realtime.cpp commands.cpp
            snapshot.cpp snapshot_worker.cpp)
target_include_directories(fdm_node_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(fdm_node_core PUBLIC helix_model helix_analysis helix_common helix_timing Threads::Threads)

if(TARGET helix_dds AND TARGET helix_analysis AND TARGET helix_aircraft_config)
  find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
  # The wire conversions and the checks at reception (tested without a running node).
  add_library(fdm_node_wire STATIC wire.cpp aircraft_commands.cpp)
  target_link_libraries(fdm_node_wire PUBLIC fdm_node_core helix_dds helix_analysis)
  add_executable(fdm_node fdm_node.cpp node_options.cpp)
  target_link_libraries(fdm_node PRIVATE fdm_node_wire fdm_node_core helix_dds helix_analysis helix_aircraft_config
                        helix_common Boost::program_options)
endif()
