# pilot_core: the pilot's input logic without DDS (joystick decoding and mapping, keyboard, scripted inputs,
# CSV playback, clipping, trim recentring), tested on its own. pilot_input_node: the DDS node around it.
find_package(LibXml2 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)

add_library(pilot_core STATIC
  src/controls.cpp
  src/csv_history.cpp
  src/joystick.cpp
  src/joystick_device.cpp
  src/joystick_map.cpp
  src/keyboard.cpp
  src/metrics_ranges.cpp
  src/source.cpp
  src/terminal.cpp
  src/trim.cpp
  src/xml_util.cpp)
target_include_directories(pilot_core PUBLIC include)
target_link_libraries(pilot_core PUBLIC helix_common PRIVATE helix_aircraft_config helix_xml LibXml2::LibXml2)

# The node needs the DDS binding (idl/, target helix_dds).
if(TARGET helix_dds)
  add_executable(pilot_input_node src/main.cpp src/options.cpp src/node.cpp)
  target_link_libraries(pilot_input_node PRIVATE pilot_core helix_dds Boost::program_options)
endif()
