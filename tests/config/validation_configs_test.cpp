// The validation configurations (config/validation/) load with the values of their data, and every error
// path of the elements beyond the paper's file (rotor wake, power terms, fuselage data, tail-rotor sense of
// rotation, delta_3, blockage area) is rejected with its line, path and message. The malformed files are
// made here by one textual change each to config/validation/puma_helisim.xml.
#include "../support/load_errors.hpp"
#include "test_support.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

namespace helix::config::testing {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ValidationConfigs, HelisimPumaLoadsItsData) {
  const AircraftConfig c = load_ok(config_path("validation/puma_helisim.xml"));
  const model::Params& p = c.params;
  EXPECT_DOUBLE_EQ(p.mass.mass_kg, 5805.0);
  const model::RotorParams& r = p.rotors.at(0);
  EXPECT_EQ(r.direction, model::RotationDirection::Clockwise);
  EXPECT_DOUBLE_EQ(r.blade.hinge_offset_m, 0.0);  // centre spring
  EXPECT_DOUBLE_EQ(r.blade.root_cutout_m, 0.0);
  EXPECT_DOUBLE_EQ(r.blade.flap_spring_Nm_per_rad, 48149.0);
  EXPECT_DOUBLE_EQ(r.transmission_loss, 0.12);
  EXPECT_EQ(r.inflow.kind, model::InflowKind::Uniform);
  const model::TailRotorParams& t = p.tail_rotors.at(0);
  EXPECT_NEAR(t.blockage_factor, 1.0 - 0.75 * 1.395 / (std::numbers::pi * 1.56 * 1.56), 1e-12);
  EXPECT_DOUBLE_EQ(t.transmission_loss, 0.07);
  ASSERT_EQ(p.stabilizers.size(), 1u);  // Helisim's Puma fin has no lift law: no fin surface
  EXPECT_TRUE(p.stabilizers[0].surface_coefficients);
  EXPECT_DOUBLE_EQ(p.stabilizers[0].airfoil.cl_alpha_per_rad, 3.7);
  EXPECT_TRUE(p.stabilizers[0].wake.enabled);
  const model::FuselageParams& f = p.fuselages.at(0);
  EXPECT_EQ(f.model, model::FuselageModel::Data);
  EXPECT_NEAR(f.reference_dynamic_pressure_Pa, 0.5 * 1.225 * 30.48 * 30.48, 1e-9);
  EXPECT_EQ(f.polynomial[model::kFuselageN][model::kBeta], (std::vector<double>{0.0, -24269.2, 0.0, 97619.0}));
  EXPECT_NEAR(f.table[model::kFuselageM][model::kAlpha].angle_rad.front(), -205.0 * kDeg, 1e-12);
  EXPECT_FALSE(f.wake.enabled);
}

TEST(ValidationConfigs, HelisimBo105LoadsItsData) {
  const AircraftConfig c = load_ok(config_path("validation/bo105_helisim.xml"));
  const model::Params& p = c.params;
  EXPECT_DOUBLE_EQ(p.mass.mass_kg, 2200.0);
  EXPECT_EQ(p.rotors.at(0).direction, model::RotationDirection::CounterClockwise);
  EXPECT_DOUBLE_EQ(p.rotors.at(0).blade.flap_spring_Nm_per_rad, 113330.0);
  EXPECT_EQ(p.rotors.at(0).azimuth_stations, 16);
  ASSERT_EQ(p.stabilizers.size(), 2u);
  EXPECT_DOUBLE_EQ(p.stabilizers[0].airfoil.cl_alpha_per_rad, 2.704);
  // The fin lifts to starboard at zero sideslip (it unloads the tail rotor, which pushes to starboard).
  EXPECT_GT((p.stabilizers[0].frame.R_BF * -model::Vec3::UnitZ()).y(), -1.0);
  EXPECT_NEAR(p.tail_rotors.at(0).speed_rad_s, 232.5, 1e-3);
  EXPECT_EQ(p.fuselages.at(0).polynomial[model::kFuselageY][model::kBeta], (std::vector<double>{-6.9, -2399.0, -1.7, 12.7}));
}

struct Edit {
  const char* name;
  const char* find;     // unique text of puma_helisim.xml
  const char* replace;
  const char* path;     // element path of the first error
  const char* message;  // part of its message
  const char* line_of = nullptr;  // text on the expected line (nullptr: the edited line)
};

void PrintTo(const Edit& e, std::ostream* os) { *os << e.name; }

class BadEdit : public ::testing::TestWithParam<Edit> {};

// Applies the edit, loads, and expects the error at the line of the edited text.
TEST_P(BadEdit, RejectedAtTheEditedLine) {
  const Edit& e = GetParam();
  std::string text = read_file(config_path("validation/puma_helisim.xml"));
  const std::size_t at = text.find(e.find);
  ASSERT_NE(at, std::string::npos) << e.find;
  ASSERT_EQ(text.find(e.find, at + 1), std::string::npos) << "not unique: " << e.find;
  text.replace(at, std::string(e.find).size(), e.replace);
  const std::size_t where = e.line_of ? text.find(e.line_of) : at;
  ASSERT_NE(where, std::string::npos) << e.line_of;
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(where), '\n'));
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("helix_bad_edit_" + std::string(e.name));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "puma_helisim.xml") << text;
  test::expect_first_error(load_aircraft((dir / "puma_helisim.xml").string(), config_path("validation/inflow_models.xml")),
                           line, e.path, e.message);
}

const Edit kEdits[] = {
    {"table_not_monotonic", "-160 0.15  -120 1.3", "-160 0.15  -170 1.3", "aero_surfaces/fuselage[fuselage]/tables/Z/alpha",
     "angles must increase strictly: -170 deg follows -160 deg"},
    {"table_not_covering", "160 -0.15  180 0.0 </alpha>", "160 -0.15 </alpha>",
     "aero_surfaces/fuselage[fuselage]/tables/Z/alpha", "must cover alpha from -180 deg to 180 deg"},
    {"table_odd_count", "<N> <beta unit=\"deg\"> -180 0.0  -120", "<N> <beta unit=\"deg\"> -180 0.0  -150  -120",
     "aero_surfaces/fuselage[fuselage]/tables/N/beta", "expected (angle, coefficient) pairs"},
    {"table_bad_unit", "<Y> <beta unit=\"deg\">", "<Y> <beta unit=\"m\">", "aero_surfaces/fuselage[fuselage]/tables/Y/beta",
     "expected kind angle"},
    {"polynomial_zero_speed", "<reference_speed unit=\"m/s\"> 30.48 </reference_speed>",
     "<reference_speed unit=\"m/s\"> 0.0 </reference_speed>", "aero_surfaces/fuselage[fuselage]/polynomials/reference_speed",
     "reference_speed = 0 m/s is outside the range of a reference speed: above 0 m/s up to 150 m/s"},
    {"polynomial_no_speed", "<reference_speed unit=\"m/s\"> 30.48 </reference_speed>", "",
     "aero_surfaces/fuselage[fuselage]/polynomials/reference_density", "Expected is ( reference_speed )", "<reference_density"},
    {"polynomial_force_unit", "<X unit=\"N\">", "<X unit=\"N-m\">", "aero_surfaces/fuselage[fuselage]/polynomials/X",
     "expected kind force"},
    {"blend_width_missing", "<blend_width unit=\"deg\"> 5.0 </blend_width>", "", "aero_surfaces/fuselage[fuselage]",
     "blend_width", "<fuselage name=\"fuselage\" model=\"data\">"},
    {"polynomial_limit", "<limit unit=\"deg\"> 20.0 </limit>", "<limit unit=\"deg\"> 95.0 </limit>",
     "aero_surfaces/fuselage[fuselage]/polynomials/limit", "limit = 95 deg is outside the range of a polynomial angle limit: above 0 deg up to 90 deg"},
    {"unknown_fuselage_model", "<fuselage name=\"fuselage\" model=\"data\">", "<fuselage name=\"fuselage\" model=\"cfd\">",
     "aero_surfaces/fuselage[fuselage]", "unknown fuselage model 'cfd' (expected flat-plate_equivalent, data)"},
    {"wake_unknown_rotor", "<rotor_wake rotor=\"main\">", "<rotor_wake rotor=\"mian\">",
     "aero_surfaces/stabilizer[horizontal_fin]/rotor_wake", "rotor_wake of unknown rotor 'mian'"},
    {"wake_edge_width", "<edge_width unit=\"m\"> 0.5 </edge_width>", "<edge_width unit=\"m\"> 0.0 </edge_width>",
     "aero_surfaces/stabilizer[horizontal_fin]/rotor_wake/edge_width", "edge_width = 0 m is outside the range of a wake edge width: above 0 m up to 50 m"},
    {"transmission_loss", "<transmission_loss unit=\"-\"> 0.12 </transmission_loss>",
     "<transmission_loss unit=\"-\"> 1.2 </transmission_loss>", "propulsion/rotor[main]/transmission_loss",
     "transmission_loss = 1.2 is outside the range of a transmission loss fraction: 0 to 0.5"},
    {"induced_power_factor", "<transmission_loss unit=\"-\"> 0.12 </transmission_loss>",
     "<induced_power_factor unit=\"-\"> 0.8 </induced_power_factor>", "propulsion/rotor[main]/induced_power_factor",
     "induced_power_factor = 0.8 is outside the range of an induced-power factor: 1 to 2"},
    {"delta3_without_inertia", "<cd0 unit=\"-\"> 0.008 </cd0>\n<transmission_loss",
     "<cd0 unit=\"-\"> 0.008 </cd0>\n<pitch_flap_coupling unit=\"deg\"> 30 </pitch_flap_coupling>\n<transmission_loss",
     "propulsion/tail_rotor[tail]/pitch_flap_coupling", "pitch_flap_coupling needs blade_flap_inertia",
     "<pitch_flap_coupling unit=\"deg\"> 30"},
    {"blockage_area_too_large", "<blockage_area unit=\"m^2\"> 1.395 </blockage_area>",
     "<blockage_area unit=\"m^2\"> 11.0 </blockage_area>", "propulsion/tail_rotor[tail]/blockage_area",
     "must be in (0, 1] (fin area negative or too large for the disc)"},
    {"tail_rotation_undefined", "<tail_rotor name=\"tail\" type=\"pusher\" blades=\"5\">",
     "<tail_rotor name=\"tail\" type=\"pusher\" blades=\"5\" rot_dir=\"sideways\">", "propulsion/tail_rotor[tail]",
     "'sideways' is not an element of the set"},
};

INSTANTIATE_TEST_SUITE_P(InteractionElements, BadEdit, ::testing::ValuesIn(kEdits),
                         [](const ::testing::TestParamInfo<Edit>& i) { return std::string(i.param.name); });

}  // namespace
}  // namespace helix::config::testing
