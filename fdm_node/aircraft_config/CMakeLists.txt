# helix_aircraft_config: reads config/*.xml (the paper's hfdm_config format) into helix::model::Params.
# libxml2 DOM + XSD validation. The shipped configuration folder (schemas, inflow_models.xml) is
# HELIX_CONFIG_DIR, else found from the executable (search_path.hpp); the environment variable
# HELIX_SCHEMA_DIR overrides the schemas' folder at run time.
find_package(LibXml2 REQUIRED)
set(HELIX_CONFIG_DIR "${HELIX_SOURCE_DIR}/config" CACHE PATH
    "The shipped configuration folder: hfdm_config.xsd, inflow_models.xsd, inflow_models.xml")
file(GLOB helix_aircraft_config_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(helix_aircraft_config STATIC ${helix_aircraft_config_sources})
target_include_directories(helix_aircraft_config PUBLIC include PRIVATE src)
target_compile_definitions(helix_aircraft_config PRIVATE HELIX_CONFIG_DIR="${HELIX_CONFIG_DIR}")
target_link_libraries(helix_aircraft_config PUBLIC helix_model helix_common PRIVATE helix_xml LibXml2::LibXml2)

# The JSON summary of `helix-analyze check` and the Python module (summary.hpp returns nlohmann::json).
find_package(nlohmann_json 3.11 REQUIRED)
target_link_libraries(helix_aircraft_config PUBLIC nlohmann_json::nlohmann_json)
