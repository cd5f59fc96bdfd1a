// One test per error path: each malformed file of tests/config/bad/ (made by make_bad_files.py from
// config/puma.xml) must be rejected with nothing loaded, and the error must carry the right line, the
// element path and the message.
#include "test_support.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace helix::config::testing {
namespace {

struct BadCase {
  const char* config;   // file in tests/config/bad/ ("" = config/puma.xml)
  const char* inflow;   // file in tests/config/bad/ ("" = inflow_models.xml next to the config)
  int line;
  const char* path;
  const char* message;  // must appear in the message
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << (*c.config ? c.config : c.inflow); }

class BadFile : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadFile, RejectedWithLineAndMessage) {
  const BadCase& c = GetParam();
  const std::string config = *c.config ? bad_path(c.config) : config_path("puma.xml");
  const std::string inflow = *c.inflow ? bad_path(c.inflow) : "";
  const LoadResult r = load_aircraft(config, inflow);
  EXPECT_FALSE(r.config.has_value());
  ASSERT_FALSE(r.errors.empty());
  std::string all;
  for (const LoadError& e : r.errors) all += e.to_string() + "\n";
  const LoadError& e = r.errors.front();
  EXPECT_EQ(e.line, c.line) << all;
  EXPECT_EQ(e.path, c.path) << all;
  EXPECT_NE(e.message.find(c.message), std::string::npos) << all;
  EXPECT_EQ(e.file, *c.inflow ? inflow : config) << all;
}

const BadCase kCases[] = {
    {"bad_unit.xml", "", 93, "propulsion/rotor[main]/radius", "unknown unit 'meter' (expected one of: m, ft, in"},
    {"missing_unit.xml", "", 93, "propulsion/rotor[main]/radius", "missing unit for a length"},
    {"wrong_kind_unit.xml", "", 92, "propulsion/rotor[main]/nom_rot_speed",
     "unit 'm' is of kind length, expected kind angular rate"},
    {"unit_on_location.xml", "", 101, "propulsion/rotor[main]/location[shaft_origin]",
     "unit 'm' is of kind length, expected kind angle"},
    {"unknown_ref_frame.xml", "", 107, "propulsion/rotor[main]/location[hub_body]",
     "unknown ref_frame 'shaft' (known here: body_fixed, rotor_origin, nacelle_origin, shaft_origin)"},
    {"duplicate_location.xml", "", 107, "propulsion/rotor[main]/location[nacelle_origin]",
     "duplicate location name 'nacelle_origin' in this rotor"},
    {"unknown_parent_rotor.xml", "", 158, "propulsion/tail_rotor[tail]/rot_speed", "unknown parent rotor 'mian'"},
    {"unknown_parent_stabilizer.xml", "", 161, "propulsion/tail_rotor[tail]/blockage_factor",
     "unknown parent stabilizer 'fin'"},
    {"rot_speed_attribute.xml", "", 158, "propulsion/tail_rotor[tail]/rot_speed",
     "rot_speed attribute = 'radius' must be 'nom_rot_speed'"},
    {"negative_mass.xml", "", 27, "mass_balance/mass", "mass = -5805 kg is outside the range of a mass: above 0 kg up to 100000 kg"},
    {"inertia_triangle.xml", "", 21, "mass_balance/ixx", "violate the triangle inequality I1 + I2 >= I3"},
    {"cutout_beyond_radius.xml", "", 126, "propulsion/rotor[main]/blade/structural/root_cutout",
     "root_cutout = 8 m must be smaller than radius = 7.5 m"},
    {"hinge_beyond_cutout.xml", "", 120, "propulsion/rotor[main]/blade/structural/hinge_offset",
     "hinge_offset = 1.5 m must not exceed root_cutout = 1.45 m"},
    {"blade_inertia.xml", "", 119, "propulsion/rotor[main]/blade/structural/inertia",
     "inertia = 900 kg-m^2 must be at least first_moment^2/mass = 963.765 kg-m^2"},
    {"not_well_formed.xml", "", 125, "xml", "Opening and ending tag mismatch: tip_chord line 125 and tip_chord_"},
    {"schema_violation.xml", "", 93, "propulsion/rotor[main]/diameter",
     "Element 'diameter': This element is not expected. Expected is ( radius )."},
    {"not_a_number.xml", "", 93, "propulsion/rotor[main]/radius", "' 7.5x ' is not a valid value of the atomic type 'xs:double'"},
    {"one_blade.xml", "", 77, "propulsion/rotor[main]", "blades = 1 is outside the range of a main-rotor blade count: 2 to 12"},
    {"zero_segments.xml", "", 112, "propulsion/rotor[main]/blade", "segments = 0 is outside the range of a blade segment count: 1 to 64"},
    {"too_many_segments.xml", "", 112, "propulsion/rotor[main]/blade",
     "segments = 65 is outside the range of a blade segment count: 1 to 64"},
    {"range_min_max.xml", "", 50, "metrics/control[pilot_collective]/range", "range min = 1 must be smaller than max = 0"},
    {"aoa_range.xml", "", 133, "propulsion/rotor[main]/blade/aerodynamic/small_aoa/range",
     "range min = 12 deg must be smaller than max = -12 deg"},
    {"gain_row_length.xml", "", 83, "propulsion/rotor[main]/control_mixing/gain_matrix/theta_1c",
     "theta_1c has 3 numbers, expected 4 (collective, lateral cyclic, longitudinal cyclic, pedal)"},
    {"tail_rotor_on_plane.xml", "", 155, "propulsion/tail_rotor[tail]", "hub at y = 0 m lies on the body x-z plane"},
    {"duplicate_rotor.xml", "", 155, "propulsion/rotor[main]", "duplicate rotor name 'main'"},
    {"schema_before_semantics.xml", "", 93, "propulsion/rotor[main]/diameter", "Element 'diameter': This element is not expected."},
    {"too_many_rotors.xml", "", 389, "propulsion/rotor[extra4]", "5 rotors exceed kMaxRotors = 4"},
    // Numbers that are not finite normal doubles.
    {"denormal_range.xml", "", 52, "metrics/control[pilot_collective]/range/max", "'1e-320' is a denormal number"},
    {"nan_radius.xml", "", 93, "propulsion/rotor[main]/radius", "'NaN' is not a number (NaN)"},
    {"beyond_double.xml", "", 93, "propulsion/rotor[main]/radius", "'1e400' is beyond the range of a double"},
    // The range of each kind of quantity, named in the message.
    {"narrow_control_range.xml", "", 50, "metrics/control[pilot_collective]/range",
     "range min = 0 to max = 1e-06 spans less than 0.02 (1/1000 of the range of a pilot control range: -10 to 10)"},
    {"tail_rotor_blades.xml", "", 155, "propulsion/tail_rotor[tail]",
     "blades = 100000 is outside the range of a tail-rotor blade count: 2 to 18"},
    {"main_rotor_blades.xml", "", 77, "propulsion/rotor[main]",
     "blades = 2147483647 is outside the range of a main-rotor blade count: 2 to 12"},
    {"blade_count_overflow.xml", "", 77, "propulsion/rotor[main]",
     "blades = 99999999999999999999 is outside the range of a main-rotor blade count: 2 to 12"},
    {"stabilizer_far.xml", "", 197, "aero_surfaces/stabilizer[vertical_fin]/location[stab_loc]/z",
     "z = 1e+308 m is outside the range of a position: -100 m to 100 m"},
    {"tail_rotor_radius.xml", "", 156, "propulsion/tail_rotor[tail]/radius",
     "radius = 1e+30 m is outside the range of a rotor radius: 0.1 m to 50 m"},
    {"location_chain_far.xml", "", 107, "propulsion/rotor[main]/location[hub_body]",
     "location 'hub_body' lies 179.853 m from the reference point; positions must lie within 100 m"},
    // No DTD: a DOCTYPE is refused at its line before any of its declarations takes effect.
    {"doctype_default_unit.xml", "", 2, "xml", "a <!DOCTYPE> is not accepted: a DTD can add default attribute values"},
    {"doctype_entity.xml", "", 2, "xml", "a <!DOCTYPE> is not accepted"},
    {"external_entity.xml", "", 2, "xml", "a <!DOCTYPE> is not accepted"},
    {"undefined_entity.xml", "", 93, "xml", "Entity 'r' not defined"},
    // libxml2's two-line message, on one line.
    {"not_utf8.xml", "", 7, "xml", "Input is not proper UTF-8, indicate encoding !; Bytes: 0xFF 0x53 0x41 0x2D"},
    // <blade_model> of a main rotor.
    {"blade_model_type.xml", "", 153, "propulsion/rotor[main]/blade_model",
     "unknown blade_model type 'elastic' (expected multiblade, individual)"},
    {"blade_index_beyond.xml", "", 154, "propulsion/rotor[main]/blade_model/blade",
     "blade index 5 does not exist: rotor 'main' has 4 blades (index 1 to 4)"},
    {"blade_index_zero.xml", "", 154, "propulsion/rotor[main]/blade_model/blade",
     "blade index 0 does not exist: rotor 'main' has 4 blades (index 1 to 4)"},
    {"blade_index_huge.xml", "", 154, "propulsion/rotor[main]/blade_model/blade",
     "blade index 99999999999999999999 does not exist: rotor 'main' has 4 blades (index 1 to 4)"},
    {"blade_index_twice.xml", "", 157, "propulsion/rotor[main]/blade_model/blade",
     "blade 2 has its differences already (line 154): give each blade index once"},
    {"blade_differences_multiblade.xml", "", 154, "propulsion/rotor[main]/blade_model/blade",
     "per-blade differences need type=\"individual\": a multiblade rotor models identical blades"},
    {"individual_blade_count.xml", "", 153, "propulsion/rotor[main]/blade_model",
     "rotor 'main' has 10 blades; an individual-blade rotor has at most kMaxIndividualBlades = 8"},
    {"pitch_offset_range.xml", "", 155, "propulsion/rotor[main]/blade_model/blade/pitch_offset",
     "pitch_offset = 12 deg is outside the range of a blade pitch offset: -10 deg to 10 deg"},
    {"pitch_offset_unit.xml", "", 155, "propulsion/rotor[main]/blade_model/blade/pitch_offset",
     "missing unit for an angle (expected one of: "},
    {"mass_factor_range.xml", "", 155, "propulsion/rotor[main]/blade_model/blade/mass_factor",
     "mass_factor = 0.3 is outside the range of a blade mass factor: 0.5 to 2"},
    {"mass_factor_infinite.xml", "", 155, "propulsion/rotor[main]/blade_model/blade/mass_factor", "'INF' is not finite"},
    {"flap_spring_factor_range.xml", "", 155, "propulsion/rotor[main]/blade_model/blade/flap_spring_factor",
     "flap_spring_factor = -1 is outside the range of a flap spring factor: 0 to 10"},
    {"", "inflow_unknown_model.xml", 5, "aircraft/rotor[main]/vortex_ring",
     "Element 'vortex_ring': This element is not expected. Expected is one of ( uniform, pitt_peters, peters_he )."},
    {"", "inflow_unknown_rotor.xml", 7, "aircraft/rotor[front]", "inflow for unknown rotor 'front' (rotors of puma.xml: main)"},
    {"", "inflow_too_many_states.xml", 5, "aircraft/rotor[main]/peters_he",
     "give 28 inflow states, more than kMaxInflowStates = 21"},
    {"", "inflow_radial_order.xml", 5, "aircraft/rotor[main]/peters_he",
     "max_radial_order = 3 must be at least max_harmonic + 1 = 4"},
    {"", "inflow_no_model.xml", 3, "inflow_models", "no inflow model for rotor 'main' of puma.xml"},
};

INSTANTIATE_TEST_SUITE_P(Config, BadFile, ::testing::ValuesIn(kCases), [](const auto& info) {
  std::string name = *info.param.config ? info.param.config : info.param.inflow;
  name = name.substr(0, name.find('.'));
  return name;
});

// Every error is collected (not only the first) and printed "file:line: path: message".
TEST(BadFile, CollectsAllErrorsInFileOrder) {
  const LoadResult r = load_aircraft(bad_path("two_errors.xml"));
  EXPECT_FALSE(r.config.has_value());
  ASSERT_EQ(r.errors.size(), 2u);
  EXPECT_EQ(r.errors[0].to_string(), bad_path("two_errors.xml") + ":35: mass_balance/pointmass[Pilot]/mass: mass = -85 kg is outside the range of a mass: above 0 kg up to 100000 kg");
  EXPECT_EQ(r.errors[1].line, 126);
}

// The schema is checked before anything is interpreted: the negative mass of this file is not reported.
TEST(BadFile, SchemaErrorsStopBeforeSemanticChecks) {
  const LoadResult r = load_aircraft(bad_path("schema_before_semantics.xml"));
  EXPECT_FALSE(r.config.has_value());
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_EQ(r.errors[0].line, 93);
}

// HELIX_SCHEMA_DIR overrides the compiled-in schema directory; a wrong one is an error, not a skip.
TEST(BadFile, SchemaDirectoryFromEnvironment) {
  ASSERT_EQ(setenv("HELIX_SCHEMA_DIR", "/nonexistent-helix-schemas", 1), 0);
  const LoadResult r = load_aircraft(config_path("puma.xml"));
  unsetenv("HELIX_SCHEMA_DIR");
  EXPECT_FALSE(r.config.has_value());
  ASSERT_FALSE(r.errors.empty());
  EXPECT_EQ(r.errors.back().file, "/nonexistent-helix-schemas/hfdm_config.xsd");
  EXPECT_EQ(schema_dir(), std::string(HELIX_SOURCE_DIR) + "/config");
}

// A DOCTYPE's default attribute never reaches the reader: the one error is the DOCTYPE, not a mass read
// in pounds (nor a missing unit).
TEST(BadFile, DoctypeDefaultAttributeIsNotApplied) {
  const LoadResult r = load_aircraft(bad_path("doctype_default_unit.xml"));
  EXPECT_FALSE(r.config.has_value());
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_NE(r.errors[0].message.find("DOCTYPE"), std::string::npos) << r.errors[0].to_string();
}

// config/puma.xml with its one `old` text replaced by `replacement`, loaded from a folder of its own (beside a
// copy of the shipped inflow models).
LoadResult load_puma_with(const std::string& folder, const std::string& old, const std::string& replacement) {
  std::ifstream in(config_path("puma.xml"));
  std::string puma((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t at = puma.find(old);
  EXPECT_NE(at, std::string::npos) << old;
  if (at != std::string::npos) puma.replace(at, old.size(), replacement);
  const std::string dir = ::testing::TempDir() + "/" + folder;
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/puma.xml") << puma;
  std::filesystem::copy_file(config_path("inflow_models.xml"), dir + "/inflow_models.xml",
                             std::filesystem::copy_options::overwrite_existing);
  return load_aircraft(dir + "/puma.xml");
}

// Every error is one line, and a huge value is quoted abbreviated (its start, its length, its end).
TEST(BadFile, HugeValueIsAbbreviated) {
  const LoadResult r = load_puma_with("huge_value", "parent=\"main\"", "parent=\"" + std::string(1000000, 'x') + "\"");
  ASSERT_EQ(r.errors.size(), 1u);
  const std::string line = r.errors[0].to_string();
  EXPECT_LT(line.size(), 600u) << line.substr(0, 1000);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  EXPECT_NE(line.find("unknown parent rotor 'xxxx"), std::string::npos) << line;
  EXPECT_NE(line.find("characters omitted] ... xxx"), std::string::npos) << line;
}

// A schema error quoting a huge value: libxml2 returns only the first 150 characters of a message that would
// exceed its 64000-character limit, and the error says that it was cut instead of ending mid-value.
TEST(BadFile, HugeValueInASchemaErrorSaysLibxml2CutIt) {
  const LoadResult r = load_puma_with("huge_schema_value", "<radius unit=\"m\"> 7.5 </radius>",
                                      "<radius unit=\"m\">" + std::string(1000000, 'x') + "</radius>");
  ASSERT_FALSE(r.config);
  ASSERT_GE(r.errors.size(), 1u);
  const std::string line = r.errors[0].to_string();
  EXPECT_LT(line.size(), 600u) << line.substr(0, 1000);
  EXPECT_NE(line.find("radius"), std::string::npos) << line;
  EXPECT_NE(line.find("... [libxml2 cut its message short]"), std::string::npos) << line;
}

// Files that are not regular files, or too large, are refused before parsing.
TEST(BadFile, NotARegularFile) {
  const LoadResult r = load_aircraft("/dev/zero");
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_NE(r.errors[0].message.find("not a regular file"), std::string::npos) << r.errors[0].to_string();
}

TEST(BadFile, MissingFileIsAnError) {
  const LoadResult r = load_aircraft(bad_path("no_such_file.xml"));
  EXPECT_FALSE(r.config.has_value());
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_NE(r.errors[0].message.find("cannot open the file"), std::string::npos);
}

}  // namespace
}  // namespace helix::config::testing
