# helix-launch: reads launch files (libxml2, schema launch.xsd) and supervises the node processes.
find_package(LibXml2 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)

# The schema is compiled into the binary so that helix-launch validates without finding the source tree.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/launch.xsd helix_launch_xsd)
configure_file(launcher/schema.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/schema.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/launch.xsd)

# The launch-file reader and supervisor as a library (helix-launch and the launch-file fuzzer use it).
file(GLOB helix_launch_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/launcher/*.cpp)
list(REMOVE_ITEM helix_launch_sources ${CMAKE_CURRENT_SOURCE_DIR}/launcher/main.cpp)
add_library(helix_launch_core STATIC ${helix_launch_sources} ${CMAKE_CURRENT_BINARY_DIR}/schema.cpp)
target_include_directories(helix_launch_core PUBLIC launcher)
target_link_libraries(helix_launch_core PUBLIC helix_common helix_xml LibXml2::LibXml2)
add_executable(helix-launch launcher/main.cpp)
target_link_libraries(helix-launch PRIVATE helix_launch_core Boost::program_options)
target_compile_definitions(helix-launch PRIVATE HELIX_SOURCE_DIR="${HELIX_SOURCE_DIR}")

# The README's attach example (a VehicleState reader); built when the DDS binding exists.
if(TARGET helix_dds)
  add_executable(helix-attach-example examples/attach_example.cpp)
  target_link_libraries(helix-attach-example PRIVATE helix_dds Boost::program_options)
endif()
