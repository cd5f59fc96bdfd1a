# helix_common: units and quantities, numbers from text, range-checked command-line values, input files read
# whole and checked output files shared by the config reader and every command line, the CSV column
# descriptions of the logger and helix-analyze simulate, the pilot controls and the input-script grammar of
# the pilot node and helix-analyze simulate, and the environment of child processes (no dependencies).
add_library(helix_common STATIC src/units.cpp src/text.cpp src/options.cpp src/output_file.cpp src/input_file.cpp
                                src/csv_columns.cpp src/controls.cpp src/input_script.cpp src/environment.cpp)
target_include_directories(helix_common PUBLIC include)

# helix_xml: libxml2 documents read the one safe way (no DTD, no entities, no network; every message with
# its line, on one line), shared by the configuration reader and the launch-file reader.
find_package(LibXml2 REQUIRED)
add_library(helix_xml STATIC src/xml_input.cpp)
target_include_directories(helix_xml PUBLIC include)
target_link_libraries(helix_xml PUBLIC helix_common LibXml2::LibXml2)
