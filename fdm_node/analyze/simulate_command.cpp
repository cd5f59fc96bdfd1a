// helix-analyze simulate: trims (--start air, the default) or stands the aircraft on its landing gear at the
// pad (--start ground: ground_start.hpp), then runs the nonlinear model with fixed-step RK4 and scripted
// inputs (step, ramp, doublet, 3211, sweep around the trim; engine failures and restarts), as fast as the
// machine allows. A crash on the ground ends the run with its reason (exit 1). CSV in the logger's states.csv
// layout (sim time first, ", " separated): to a file, data rows only with the names and units in
// FILE.columns as the logger writes them (so kst2 plots from the first row); to standard output, after a
// "# name [unit], ..." line. Optionally the controls in the logger's pilot_ctrls.csv layout, the same way.
// Exit 0 on success, 1 on trim failure, non-finite state, crash or a file that cannot be written, 2 on usage.
#include "commands.hpp"

#include "helix/analysis/cli.hpp"
#include "helix/analysis/ground_start.hpp"
#include "helix/analysis/simulate.hpp"
#include "helix/analysis/step_stability.hpp"
#include "helix/common/csv_columns.hpp"
#include "helix/common/input_script.hpp"
#include "helix/common/units.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

namespace helix::analyze {

int run_simulate(int argc, char** argv) {
  namespace po = boost::program_options;
  po::options_description d("simulate options");
  analysis::cli::add_config_options(d);
  d.add_options()("start", po::value<std::string>()->default_value("air"),
                  "air: from the trim at the flight condition; ground: at rest on the landing gear at the pad, "
                  "collective down, rotor governed, wheel brakes set")(
      "airspeed", po::value<std::string>(), "airspeed V of the trim (--start air; required there), e.g. 100kt")(
      "ground-elevation", po::value<std::string>(),
      "altitude of the flat terrain, or none (no ground: no gear contact, no ground effect); default none with "
      "--start air (a trim altitude is a density altitude, often below the gear's height), 0m with --start ground")(
      "pad-north", po::value<std::string>()->default_value("0m"), "--start ground: the pad's NED north position")(
      "pad-east", po::value<std::string>()->default_value("0m"), "--start ground: the pad's NED east position")(
      "pad-heading", po::value<std::string>()->default_value("0deg"), "--start ground: the heading on the pad");
  analysis::cli::add_flight_condition_options(d, false);
  d.add_options()("duration", po::value<std::string>()->default_value("20s"), "simulated time")(
      "step", po::value<std::string>()->default_value("10ms"), "RK4 step (checked against RK4's stability limit at the trim)")(
      "output-every", po::value<int>()->default_value(1), "write every N-th step")(
      "input", po::value<std::vector<std::string>>()->composing(),
      ("input around the trim (repeatable, summed): " + script::input_help()).c_str())(
      "csv", po::value<std::string>(),
      "states CSV file, names and units in FILE.columns (default: standard output, after a # header line)")(
      "controls-csv", po::value<std::string>(),
      "controls CSV file (sim_time_s, collective, lateral, longitudinal, pedal), names and units in FILE.columns");
  po::variables_map vm;
  if (int rc = analysis::cli::parse(argc, argv, d, vm, "simulate", "--config FILE (--airspeed 100kt | --start ground) --duration 20s --input SPEC ..."); rc >= 0)
    return rc;
  analysis::FlightCondition fc;
  analysis::SimulationOptions so;
  std::vector<script::Input> inputs;
  analysis::GroundPad pad;
  const std::string start = vm["start"].as<std::string>();
  try {
    if (start != "air" && start != "ground") throw std::invalid_argument("--start: '" + start + "' is not air or ground");
    fc = analysis::cli::flight_condition(vm, false);
    if (start == "air") {
      if (!vm.count("airspeed")) throw std::invalid_argument("--airspeed: required with --start air");
      fc.airspeed_mps = units::quantity_or_throw("airspeed", vm["airspeed"].as<std::string>(), {units::Kind::Velocity});
      if (fc.airspeed_mps < 0) throw std::invalid_argument("--airspeed: must not be negative");
    } else if (vm.count("airspeed")) {
      throw std::invalid_argument("--airspeed: only with --start air (a ground start is at rest)");
    }
    // No ground: the model's own representation of a point without contact (terrain elevation -infinity).
    const std::string ground = vm.count("ground-elevation") ? vm["ground-elevation"].as<std::string>()
                                                            : start == "air" ? "none" : "0m";
    so.env.ground_elevation_m =
        ground == "none" ? -INFINITY : units::quantity_or_throw("ground-elevation", ground, {units::Kind::Length});
    if (start == "ground" && !std::isfinite(so.env.ground_elevation_m))
      throw std::invalid_argument("--ground-elevation: none: a ground start needs a terrain");
    pad.north_m = units::quantity_or_throw("pad-north", vm["pad-north"].as<std::string>(), {units::Kind::Length});
    pad.east_m = units::quantity_or_throw("pad-east", vm["pad-east"].as<std::string>(), {units::Kind::Length});
    pad.heading_rad = units::quantity_or_throw("pad-heading", vm["pad-heading"].as<std::string>(), {units::Kind::Angle});
    so.duration_s = units::quantity_or_throw("duration", vm["duration"].as<std::string>(), {units::Kind::Time});
    so.step_s = units::quantity_or_throw("step", vm["step"].as<std::string>(), {units::Kind::Time});
    so.output_every = vm["output-every"].as<int>();
    if (!(so.step_s > 0) || !(so.duration_s >= 0) || so.output_every < 1)
      throw std::invalid_argument("--step, --duration, --output-every must be positive");
    if (vm.count("input"))
      for (const std::string& s : vm["input"].as<std::vector<std::string>>()) inputs.push_back(script::parse_input(s));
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
  analysis::TrimOptions trim_options;
  trim_options.env = so.env;
  const analysis::TrimResult t =
      start == "ground" ? analysis::ground_trim(*m, pad, trim_options) : analysis::trim(*m, fc, trim_options);
  if (!t.converged) {
    return std::fprintf(stderr, "helix-analyze simulate: %s%s\n", start == "ground" ? "--start ground: " : "", t.message.c_str()), 1;
  }
  // A too-large RK4 step drifts to a wrong state without a non-finite value: refuse it (step_stability.hpp).
  const analysis::StepCheck step = analysis::check_integration_step(*m, t, so.step_s, so.env);
  if (!step.ok) return std::fprintf(stderr, "helix-analyze simulate: --step: %s\n", step.message.c_str()), 2;
  // A CSV file and its FILE.columns (the logger's layout); false with the message printed if either cannot
  // be written.
  auto open_csv = [](const char* option, const std::string& path, const std::vector<std::string>& columns,
                     std::ofstream& out) {
    std::ofstream side(path + ".columns");
    if (!(side << csv::csv_columns_text(columns)) || !(out.open(path), out)) {
      std::fprintf(stderr, "helix-analyze simulate: %s: cannot write %s or %s.columns\n", option, path.c_str(), path.c_str());
      return false;
    }
    return true;
  };
  std::ofstream file, controls;
  if (vm.count("csv") && !open_csv("--csv", vm["csv"].as<std::string>(), analysis::state_csv_columns(), file)) return 1;
  if (vm.count("controls-csv") &&
      !open_csv("--controls-csv", vm["controls-csv"].as<std::string>(), analysis::controls_csv_columns(), controls))
    return 1;
  std::ostream& os = vm.count("csv") ? static_cast<std::ostream&>(file) : std::cout;
  if (!vm.count("csv")) os << csv::csv_header_line(analysis::state_csv_columns());
  const analysis::SimulationResult r =
      analysis::simulate(*m, t, inputs, so, [&](double time, const model::StateVector& x, const model::Inputs& u) {
        analysis::write_state_csv_row(os, *m, time, x, u, so.env);
        if (controls.is_open()) {
          const std::vector<double> row = analysis::controls_csv_row(time, u);
          for (size_t i = 0; i < row.size(); ++i) controls << (i ? ", " : "") << row[i];
          controls << "\n";
        }
      });
  if (!r.ok) return std::fprintf(stderr, "helix-analyze simulate: %s\n", r.message.c_str()), 1;
  if ((vm.count("csv") && !file.flush()) || (controls.is_open() && !controls.flush()))
    return std::fprintf(stderr, "helix-analyze simulate: writing the CSV failed\n"), 1;
  return 0;
}

}  // namespace helix::analyze
