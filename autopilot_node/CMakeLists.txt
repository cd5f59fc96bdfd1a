# autopilot_node: hands-free controller (trim schedule + hold loops) over DDS. helix_autopilot is the DDS-free
# control law, trim schedule and offline closed loop (tests/autopilot fly it with model::rk4_step).
find_package(LibXml2 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)

add_library(helix_autopilot STATIC src/gains.cpp src/schedule.cpp src/controller.cpp src/closed_loop.cpp)
target_include_directories(helix_autopilot PUBLIC include)
target_link_libraries(helix_autopilot PUBLIC helix_analysis helix_model helix_common PRIVATE helix_xml LibXml2::LibXml2)

if(TARGET helix_dds)
  add_executable(autopilot_node src/main.cpp src/options.cpp)
  target_link_libraries(autopilot_node PRIVATE helix_autopilot helix_aircraft_config helix_dds Boost::program_options)
endif()
