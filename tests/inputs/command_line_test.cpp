// Every program refuses a command-line value outside its range with exit 2 and one line naming the option
// and the range, before doing anything (no trim, no DDS participant, no hang). The table holds the
// reproducers of the defects (absurd rates that hung the nodes, silent clamps, durations that ran until
// SIGINT, option names printed as "----rate") and one row per range kind of each program.
#include "run_program.hpp"

#include <gtest/gtest.h>

namespace helix::inputs_testing {
namespace {

struct BadValue {
  const char* program;
  const char* args;
  const char* message;  // must appear in the one line
};

void PrintTo(const BadValue& b, std::ostream* os) { *os << b.program << " " << b.args; }

class CommandLine : public ::testing::TestWithParam<BadValue> {};

TEST_P(CommandLine, RefusedWithOneLineAndExit2) {
  const BadValue& b = GetParam();
  const std::string args = std::string(b.args) + (std::string(b.program) == "helix-launch" ? " " + source("launch/headless.launch.xml") : "");
  const ProgramRun r = run(b.program, args);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_NE(r.out.find(b.message), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("---"), std::string::npos) << r.out;
}

#define PUMA " --config " HELIX_SOURCE_DIR "/config/puma.xml"
const BadValue kBadValues[] = {
    // helix-analyze: flight conditions (the altitude was clamped to -5 km while the JSON said -1e6 m).
    {"helix-analyze", "trim" PUMA " --airspeed 0kt --altitude -1e6m", "--altitude: '-1e6m' = -1e+06 m is outside -5000 m to 20000 m"},
    {"helix-analyze", "trim" PUMA " --airspeed 1e9kt", "--airspeed: '1e9kt' = 5.14444e+08 m/s is outside 0 m/s to 150 m/s"},
    {"helix-analyze", "trim" PUMA " --airspeed 0kt --flight-path-angle 90deg", "--flight-path-angle: '90deg' = 90 deg is outside above -90 deg"},
    {"helix-analyze", "trim" PUMA " --airspeed 0kt --turn-radius 0.1m", "--turn-radius: '0.1m' = 0.1 m is outside 1 m to 1e+07 m, or inf"},
    {"helix-analyze", "trim" PUMA " --airspeed 0kt --track-angle 1e300deg", "--track-angle:"},
    {"helix-analyze", "trim" PUMA " --airspeed nankt", "--airspeed: 'nan' is not a number (NaN)"},
    {"helix-analyze", "trim" PUMA " --airspeed 1e-320kt", "--airspeed: '1e-320' is a denormal number"},
    // simulate exited 0 with a header and no rows for these.
    {"helix-analyze", "simulate" PUMA " --airspeed 0kt --duration 1e30s", "--duration: '1e30s' = 1e+30 s is outside 0 s to 86400 s"},
    {"helix-analyze", "simulate" PUMA " --airspeed 0kt --step 1e-300s", "--step: '1e-300s' = 1e-300 s is outside 1e-06 s to 1 s"},
    {"helix-analyze", "simulate" PUMA " --airspeed 0kt --duration 86400s --step 1ms", "8.64e+07 steps, more than the 1e+07"},
    {"helix-analyze", "simulate" PUMA " --airspeed 0kt --output-every 0", "--output-every: 0 is outside 1 to 1000000"},
    {"helix-analyze", "sweep" PUMA " --airspeed 0:160:1e-9kt", "has 160000000001 points, more than 1000"},
    {"helix-analyze", "sweep" PUMA " --airspeed 0:1e9:1kt", "--airspeed: '1e9kt' = 5.14444e+08 m/s is outside"},
    {"helix-analyze", "sweep" PUMA " --airspeed a:b:ckt", "--airspeed: 'a:b:ckt': its start: 'a' is not a number"},
    {"helix-analyze", "sweep" PUMA " --airspeed 0:10:kt", "--airspeed: '0:10:kt': its step: empty text is not a number"},
    // A figure under another format's name (it held PNG data); validate checks it before trimming.
    {"helix-analyze", "sweep" PUMA " --airspeed 0:10:5kt --plot /tmp/helix-figure.jpg",
     "--plot: /tmp/helix-figure.jpg: the figure is a PNG image; name the file *.png"},
    {"helix-analyze",
     "validate --config " HELIX_SOURCE_DIR "/config/validation/puma_helisim.xml --reference " HELIX_SOURCE_DIR
     "/config/validation/helisim_puma_linear.json --plot /nonexistent/eigenvalues.png",
     "--plot: /nonexistent/eigenvalues.png: directory /nonexistent does not exist"},
    {"helix-analyze", "trim --config", "the required argument for option '--config' is missing"},
    {"helix-analyze", "linearize" PUMA " --airspeed 60kt --mfile /dev/full", "--mfile: '/dev/full' must end in .m"},
    // fdm_node: 1e9 Hz never ended and grew by 150 MB/s, 1e-9 Hz never ended, -1s ran until SIGINT.
    {"fdm_node", PUMA " --rate 1e9Hz --duration 3s", "--rate: '1e9Hz' = 1e+09 Hz is outside 1 Hz to 10000 Hz"},
    {"fdm_node", PUMA " --rate 1e-9Hz", "--rate: '1e-9Hz' = 1e-09 Hz is outside 1 Hz to 10000 Hz"},
    {"fdm_node", PUMA " --duration -1s", "--duration: '-1s' = -1 s is outside 0 s (off) or 0.001 s to 1e+06 s"},
    {"fdm_node", PUMA " --cpu 1023", "--cpu: 1023 is not a CPU this process may run on (it may use: "},
    // A snapshot that is not one: refused before the start trim, as a missing one is.
    {"fdm_node", PUMA " --initial-snapshot " HELIX_SOURCE_DIR "/config/puma.xml", "--initial-snapshot: " HELIX_SOURCE_DIR "/config/puma.xml: not JSON"},
    {"fdm_node", PUMA " --status-interval 0s", "--status-interval: '0s' = 0 s is outside 0.01 s to 3600 s"},
    {"fdm_node", PUMA " --trim-altitude -1e6m", "--trim-altitude: '-1e6m' = -1e+06 m is outside -5000 m to 20000 m"},
    {"fdm_node", PUMA " --integration-step 1us --rate 1Hz", "holds 1000000 steps of 1e-06 s, more than 1000"},
    {"fdm_node", PUMA " --integration-step 1e-300s", "--integration-step: '1e-300s' = 1e-300 s is outside 1e-06 s to 1 s"},
    {"fdm_node", PUMA " --realtime-factor 1e308", "--realtime-factor: 1e+308 is outside 0 (off) or 0.01 to 1000"},
    {"fdm_node", PUMA " --priority 100", "--priority: 100 is outside 1 to 99"},
    {"fdm_node", PUMA " --domain 1000", "--domain: 1000 is outside -1 to 232"},
    {"fdm_node", PUMA " --vehicle-id -5", "--vehicle-id: -5 is outside 0 to 2147483647"},
    {"fdm_node", PUMA " --stats-csv /nonexistent-dir/stats.csv", "--stats-csv: /nonexistent-dir/stats.csv: directory /nonexistent-dir does not exist"},
    // fdm_node snapshots: the paths are checked before the trim (a device or a directory is no snapshot).
    {"fdm_node", PUMA " --snapshot-dir " HELIX_SOURCE_DIR "/config/puma.xml/snapshots",
     "--snapshot-dir: " HELIX_SOURCE_DIR "/config/puma.xml/snapshots: " HELIX_SOURCE_DIR "/config/puma.xml is not a directory"},
    {"fdm_node", PUMA " --initial-snapshot /nonexistent-dir/001.json",
     "--initial-snapshot: /nonexistent-dir/001.json: cannot open the file: No such file or directory"},
    {"fdm_node", PUMA " --initial-snapshot /dev/zero", "--initial-snapshot: /dev/zero: not a regular file"},
    // pilot_input_node: 1e-9 Hz and 1e9 Hz hung; "--rate" was printed as "----rate".
    {"pilot_input_node", "--rate 1e-9Hz", "--rate: '1e-9Hz' = 1e-09 Hz is outside 1 Hz to 10000 Hz"},
    {"pilot_input_node", "--rate 1e9Hz", "--rate: '1e9Hz' = 1e+09 Hz is outside 1 Hz to 10000 Hz"},
    {"pilot_input_node", "--rate 100", "--rate: '100' has no unit"},
    {"pilot_input_node", "--duration 1e30s", "--duration: '1e30s' = 1e+30 s is outside"},
    {"pilot_input_node", "--initial-controls nan,nan,nan,nan", "--initial-controls: 'nan' is not a number (NaN)"},
    {"pilot_input_node", "--initial-controls 1e308,0,0,0", "--initial-controls: 1e+308 is outside -10 to 10"},
    {"pilot_input_node", "--key-step 1e9", "--key-step: 1e+09 is outside 0.0001 to 1"},
    {"pilot_input_node", "--domain 4000", "--domain: 4000 is outside 0 to 232"},
    {"pilot_input_node", "--ownership-strength -1", "--ownership-strength: -1 is outside 0 to 2147483647"},
    // logger_node.
    {"logger_node", "--rate 1e9Hz", "--rate: '1e9Hz' = 1e+09 Hz is outside 1 Hz to 10000 Hz"},
    {"logger_node", "--flush-interval 0s", "--flush-interval: '0s' = 0 s is outside 0.001 s to 10 s"},
    {"logger_node", "--domain 300", "--domain: 300 is outside 0 to 232"},
    // autopilot_node.
    {"autopilot_node", PUMA " --rate 1e9Hz", "--rate: '1e9Hz' = 1e+09 Hz is outside 1 Hz to 1000 Hz"},
    {"autopilot_node", PUMA " --duration -1s", "--duration: '-1s' = -1 s is outside"},
    {"autopilot_node", PUMA " --sweep-altitude 1e6m", "--sweep-altitude: '1e6m' = 1e+06 m is outside -5000 m to 20000 m"},
    {"autopilot_node", PUMA " --sweep 0kt,1e9kt", "--sweep: '1e9kt' = 5.14444e+08 m/s is outside 0 m/s to 150 m/s"},
    {"autopilot_node", PUMA " --simulate 1e30s", "--simulate: '1e30s' = 1e+30 s is outside 0 s (off) or 0.001 s to 3600 s"},
    // flightgear_bridge.
    {"flightgear_bridge", "--rate 0Hz", "--rate: '0Hz' = 0 Hz is outside 1 Hz to 1000 Hz"},
    {"flightgear_bridge", "--origin-lon 400deg", "--origin-lon: '400deg' = 400 deg is outside -180 deg to 180 deg"},
    {"flightgear_bridge", "--origin-alt -1e6m", "--origin-alt: '-1e6m' = -1e+06 m is outside -1000 m to 10000 m"},
    {"flightgear_bridge", "--port 70000", "--port: 70000 is outside 1 to 65535"},
    {"flightgear_bridge", "--origin-lat 90deg", "--origin-lat: '90deg' = 90 deg is outside -89.9 deg to 89.9 deg"},
    // helix-replay (a run directory first: the options are checked before it is read).
    {"helix-replay", "/nonexistent-run --speed 0", "--speed: 0 is outside 0.01 to 1000"},
    {"helix-replay", "/nonexistent-run --speed nan", "--speed: nan is outside 0.01 to 1000"},
    {"helix-replay", "/nonexistent-run --duration -1s", "--duration: '-1s' = -1 s is outside 0 s (off) or 0.001 s to 1e+06 s"},
    {"helix-replay", "/nonexistent-run --vehicle-id -5", "--vehicle-id: -5 is outside -1 to 2147483647"},
    {"helix-replay", "/nonexistent-run --domain 1000", "--domain: 1000 is outside -1 to 232"},
    // helix-launch (the launch file is appended).
    {"helix-launch", "--duration -1s", "--duration: '-1s' = -1 s is outside 0 s (off) or 0.001 s to 1e+06 s"},
    {"helix-launch", "--stop-timeout 1e9s", "--stop-timeout: '1e9s' = 1e+09 s is outside 0.01 s to 60 s"},
};
#undef PUMA

INSTANTIATE_TEST_SUITE_P(Programs, CommandLine, ::testing::ValuesIn(kBadValues));

// A huge value is quoted abbreviated, still on one line.
TEST(CommandLineValues, HugeValueIsAbbreviated) {
  const ProgramRun r = run("pilot_input_node", "--rate " + std::string(100000, '9') + "Hz");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines(r.out), 1);
  EXPECT_LT(r.out.size(), 400u) << r.out.substr(0, 500);
  EXPECT_NE(r.out.find("characters omitted"), std::string::npos) << r.out.substr(0, 500);
}

// The configuration reader's refusals reach every command as exit 1 with file:line, never a signal: the
// denormal collective range passed `check` and crashed trim, linearize, simulate and sweep.
TEST(ConfigurationInput, DenormalRangeIsRefusedByEveryCommand) {
  const std::string config = source("tests/config/bad/denormal_range.xml") + " --inflow " + source("config/inflow_models.xml");
  for (const char* command : {"check", "trim --airspeed 60kt", "linearize --airspeed 60kt",
                              "simulate --airspeed 60kt --duration 1s", "sweep --airspeed 0:20:10kt"}) {
    const ProgramRun r = run("helix-analyze", std::string(command) + " --config " + config);
    EXPECT_EQ(r.exit_code, 1) << command << "\n" << r.out;
    EXPECT_NE(r.out.find("denormal_range.xml:52: metrics/control[pilot_collective]/range/max: '1e-320' is a denormal number"),
              std::string::npos)
        << command << "\n" << r.out;
  }
}

// Values that mean nothing: `check` refuses each.
TEST(ConfigurationInput, NonsenseIsRefusedByCheck) {
  for (const char* file : {"tail_rotor_blades.xml", "main_rotor_blades.xml", "stabilizer_far.xml", "tail_rotor_radius.xml",
                           "doctype_default_unit.xml"}) {
    const ProgramRun r = run("helix-analyze", "check --config " + source(std::string("tests/config/bad/") + file) + " --inflow " +
                                           source("config/inflow_models.xml"));
    EXPECT_EQ(r.exit_code, 1) << file << "\n" << r.out;
    EXPECT_NE(r.out.find(std::string(file) + ":"), std::string::npos) << r.out;
  }
}

}  // namespace
}  // namespace helix::inputs_testing
