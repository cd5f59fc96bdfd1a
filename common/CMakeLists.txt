# helix_common: units and quantities shared by the config reader and every command line, and the CSV column
# descriptions of the logger and helix-analyze simulate (no dependencies).
add_library(helix_common STATIC src/units.cpp src/csv_columns.cpp)
target_include_directories(helix_common PUBLIC include)
