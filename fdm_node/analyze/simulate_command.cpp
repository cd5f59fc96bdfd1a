// helix-analyze simulate: trims (--start air, the default) or stands the aircraft on its landing gear at the
// pad (--start ground: ground_start.hpp), then runs the nonlinear model with fixed-step RK4 and scripted
// inputs (step, ramp, doublet, 3211, sweep around the trim; engine failures and restarts), as fast as the
// machine allows. A crash on the ground ends the run with its reason (exit 1). CSV in the logger's states.csv
// layout (sim time first, ", " separated): to a file, data rows only with the names and units in
// FILE.columns as the logger writes them (so kst2 plots from the first row); to standard output, after a
// "# name [unit], ..." line. Optionally the controls in the logger's pilot_ctrls.csv layout, the same way.
// Exit 0 on success, 1 on trim failure, non-finite state, crash or a file that cannot be written, 2 on usage
// (a value outside its range, more than analysis::kMaxSimulationSteps steps, an output path that cannot
// be written).
#include "commands.hpp"

#include "helix/analysis/cli.hpp"
#include "helix/analysis/ground_start.hpp"
#include "helix/analysis/simulate.hpp"
#include "helix/analysis/step_stability.hpp"
#include "helix/common/csv_columns.hpp"
#include "helix/common/input_script.hpp"
#include "helix/common/options.hpp"
#include "helix/common/output_file.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

namespace helix::analyze {
namespace {

// Write every N-th step: 1 to 1e6.
constexpr options::IntRange kOutputEvery{1, 1000000};

}  // namespace

int run_simulate(int argc, char** argv) {
  namespace po = boost::program_options;
  po::options_description d("simulate options");
  analysis::cli::add_config_options(d);
  d.add_options()("start", po::value<std::string>()->default_value("air"),
                  "air: from the trim at the flight condition; ground: at rest on the landing gear at the pad, "
                  "collective down, rotor governed, wheel brakes set")(
      "airspeed", po::value<std::string>(), "airspeed V of the trim (--start air; required there), e.g. 100kt")(
      "ground-elevation", po::value<std::string>(),
      "altitude of the flat terrain, -5 km to 20 km, or none (no ground: no gear contact, no ground effect); default none with "
      "--start air (a trim altitude is a density altitude, often below the gear's height), 0m with --start ground")(
      "pad-north", po::value<std::string>()->default_value("0m"), "--start ground: the pad's NED north position, within 1000 km")(
      "pad-east", po::value<std::string>()->default_value("0m"), "--start ground: the pad's NED east position, within 1000 km")(
      "pad-heading", po::value<std::string>()->default_value("0deg"), "--start ground: the heading on the pad, -360deg to 360deg");
  analysis::cli::add_flight_condition_options(d, false);
  d.add_options()("duration", po::value<std::string>()->default_value("20s"), "simulated time, 0 s to 86400 s")(
      "step", po::value<std::string>(),
      "RK4 step, 1 us to 1 s and at most 1e7 steps per run (checked against RK4's stability limit at the trim); "
      "default 10ms, with individual blades 5 deg of rotor azimuth (5deg / Omega: 3.08 ms for the Puma), which "
      "resolves the blades' N/rev loads and keeps their flap modes well inside RK4's stability region")(
      "output-every", po::value<int>()->default_value(1), "write every N-th step (1 to 1000000)")(
      "input", po::value<std::vector<std::string>>()->composing(),
      ("input around the trim (repeatable, summed): " + script::input_help()).c_str())(
      "csv", po::value<std::string>(),
      "states CSV file, names and units in FILE.columns (default: standard output, after a # header line)")(
      "controls-csv", po::value<std::string>(),
      "controls CSV file (sim_time_s, collective, lateral_cyclic, longitudinal_cyclic, pedal), names and units in FILE.columns")(
      "hub-loads-csv", po::value<std::string>(),
      "hub loads CSV file: per written step sim_time_s, then per main rotor its hub force x y z (N) and moment about "
      "the hub centre x y z (N m) in body axes; names and units in FILE.columns");
  po::variables_map vm;
  if (int rc = analysis::cli::parse(argc, argv, d, vm, "simulate", "--config FILE (--airspeed 100kt | --start ground) --duration 20s --input SPEC ..."); rc >= 0)
    return rc;
  analysis::FlightCondition fc;
  analysis::SimulationOptions so;
  std::vector<script::Input> inputs;
  analysis::GroundPad pad;
  std::optional<io::OutputFile> file, controls, hub;
  analysis::TrimOptions trim_options;
  bool step_given = false;
  const std::string start = vm["start"].as<std::string>();
  try {
    if (start != "air" && start != "ground") options::fail("start", "'" + start + "' is not air or ground");
    fc = analysis::cli::flight_condition(vm, false);
    if (start == "air") {
      if (!vm.count("airspeed")) options::fail("airspeed", "required with --start air");
      fc.airspeed_mps = options::quantity("airspeed", vm["airspeed"].as<std::string>(), options::kAirspeed);
    } else if (vm.count("airspeed")) {
      options::fail("airspeed", "only with --start air (a ground start is at rest)");
    }
    // No ground: the model's own representation of a point without contact (terrain elevation -infinity).
    const std::string ground = vm.count("ground-elevation") ? vm["ground-elevation"].as<std::string>()
                                                            : start == "air" ? "none" : "0m";
    if (ground == "none" && start == "ground") options::fail("ground-elevation", "none: a ground start needs a terrain");
    so.env.ground_elevation_m =
        ground == "none" ? -INFINITY : options::quantity("ground-elevation", ground, analysis::cli::kGroundElevation);
    pad.north_m = options::quantity("pad-north", vm["pad-north"].as<std::string>(), analysis::cli::kPadPosition);
    pad.east_m = options::quantity("pad-east", vm["pad-east"].as<std::string>(), analysis::cli::kPadPosition);
    pad.heading_rad = options::quantity("pad-heading", vm["pad-heading"].as<std::string>(), analysis::cli::kPadHeading);
    so.duration_s = options::quantity("duration", vm["duration"].as<std::string>(), options::kSimulatedDuration);
    step_given = vm.count("step") > 0;
    if (step_given) so.step_s = options::quantity("step", vm["step"].as<std::string>(), options::kIntegrationStep);
    trim_options = analysis::cli::trim_options(vm);
    so.output_every = static_cast<int>(options::integer("output-every", vm["output-every"].as<int>(), kOutputEvery));
    if (std::string why; analysis::step_count(so, &why) < 0) options::fail("duration", why);
    if (vm.count("input"))
      for (const std::string& s : vm["input"].as<std::vector<std::string>>()) inputs.push_back(script::parse_input(s));
    // Every output path is checked before the trim starts.
    if (vm.count("csv")) file.emplace("--csv", vm["csv"].as<std::string>());
    if (vm.count("controls-csv")) controls.emplace("--controls-csv", vm["controls-csv"].as<std::string>());
    if (vm.count("hub-loads-csv")) hub.emplace("--hub-loads-csv", vm["hub-loads-csv"].as<std::string>());
    for (const std::optional<io::OutputFile>* f : {&file, &controls, &hub}) {
      if (!*f) continue;
      if (std::string problem = (*f)->check(); !problem.empty()) throw std::invalid_argument(problem);
      if (std::string problem = io::OutputFile((*f)->option(), (*f)->path() + ".columns").check(); !problem.empty())
        throw std::invalid_argument(problem);
    }
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "helix-analyze simulate: %s\n", e.what());
    return 2;
  }
  const std::optional<model::Model> m = analysis::cli::load_model(vm);
  if (!m) return 1;
  // Engine events need engines with a torque state (the rotor speed degree of freedom), and that engine.
  for (const script::Input& in : inputs) {
    if (in.kind != script::InputKind::EngineFailure && in.kind != script::InputKind::EngineRestart) continue;
    const int engines = m->layout.engine_count;
    if (engines == 0 || in.engine > engines)
      return std::fprintf(stderr, "helix-analyze simulate: --input: %s: the configuration has %d engine%s with the rotor "
                                  "speed degree of freedom\n", in.engine == 0 ? "engine events" : ("engine " + std::to_string(static_cast<int>(in.engine))).c_str(),
                          engines, engines == 1 ? "" : "s"), 2;
  }
  // Individual blades: the default step is 5 deg of rotor azimuth (--help).
  if (!step_given && analysis::has_individual_blades(*m)) {
    for (int i = 0; i < m->layout.rotor_count; ++i)
      if (m->layout.rotors[static_cast<size_t>(i)].blades > 0) {
        so.step_s = analysis::kDefaultIndividualBladeAzimuthStep_rad / m->params.rotors[static_cast<size_t>(i)].nominal_speed_rad_s;
        break;
      }
    if (std::string why; analysis::step_count(so, &why) < 0)
      return std::fprintf(stderr, "helix-analyze simulate: --duration: %s\n", why.c_str()), 2;
  }
  trim_options.env = so.env;
  const analysis::TrimResult t =
      start == "ground" ? analysis::ground_trim(*m, pad, trim_options) : analysis::trim(*m, fc, trim_options);
  if (!t.converged) {
    return std::fprintf(stderr, "helix-analyze simulate: %s%s\n", start == "ground" ? "--start ground: " : "", t.message.c_str()), 1;
  }
  // A too-large RK4 step drifts to a wrong state without a non-finite value: refuse it (step_stability.hpp).
  const analysis::StepCheck step = analysis::check_integration_step(*m, t, so.step_s, so.env);
  if (!step.ok) return std::fprintf(stderr, "helix-analyze simulate: --step: %s\n", step.message.c_str()), 2;
  // The CSV files are staged and appear with their FILE.columns only when everything was written.
  std::string error;
  if ((file && !file->open(error)) || (controls && !controls->open(error)) || (hub && !hub->open(error)))
    return std::fprintf(stderr, "helix-analyze simulate: %s\n", error.c_str()), 1;
  std::ostream& os = file ? file->stream() : std::cout;
  if (!file) os << csv::csv_header_line(analysis::state_csv_columns());
  const analysis::SimulationResult r =
      analysis::simulate(*m, t, inputs, so, [&](double time, const model::StateVector& x, const model::Inputs& u) {
        analysis::write_state_csv_row(os, *m, time, x, u, so.env);
        if (controls) {
          const std::vector<double> row = analysis::controls_csv_row(time, u);
          for (size_t i = 0; i < row.size(); ++i) controls->stream() << (i ? ", " : "") << row[i];
          controls->stream() << "\n";
        }
        if (hub) analysis::write_hub_loads_csv_row(hub->stream(), *m, time, x, u, so.env);
      });
  // A run that ended early (a crash on the ground, a non-finite state) keeps its rows up to the end: they are
  // what a user looks at to see why.
  const std::pair<std::optional<io::OutputFile>*, std::vector<std::string>> outputs[] = {
      {&file, analysis::state_csv_columns()}, {&controls, analysis::controls_csv_columns()},
      {&hub, analysis::hub_loads_csv_columns(*m)}};
  for (const auto& [f, columns] : outputs) {
    if (!*f) continue;
    if (!(*f)->commit(error) ||
        !io::write_whole_file((*f)->option(), (*f)->path() + ".columns", csv::csv_columns_text(columns), error))
      return std::fprintf(stderr, "helix-analyze simulate: %s\n", error.c_str()), 1;
  }
  if (!r.ok) {
    std::fprintf(stderr, "helix-analyze simulate: %s%s\n", r.message.c_str(),
                 file ? " (the CSV holds the run up to it)" : "");
    return 1;
  }
  return 0;
}

}  // namespace helix::analyze
