#include "node_options.hpp"

#include "helix/analysis/cli.hpp"
#include "helix/common/input_file.hpp"
#include "helix/common/options.hpp"
#include "helix/common/output_file.hpp"
#include "helix/common/units.hpp"
#include "helix/config/search_path.hpp"

#include <sched.h>

#include <boost/program_options.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>

namespace helix::node {

namespace po = boost::program_options;
using units::Kind;

namespace {

// Ranges of this node's own options (the shared ones are in helix/common/options.hpp).
constexpr options::IntRange kPriority{1, 99};          // SCHED_FIFO priorities
constexpr options::IntRange kCpu{-1, 1023};            // -1: no affinity; CPU_SETSIZE is 1024
constexpr options::IntRange kDomainOrDefault{-1, 232};  // -1: Cyclone's default domain
constexpr options::Range kRealtimeFactor{Kind::Dimensionless, 0.01, 1000.0, true};  // 0: as fast as possible
// Integration steps per frame: a frame of more than 1000 RK4 steps cannot be computed within its period.
constexpr int kMaxStepsPerFrame = 1000;

po::options_description describe() {
  po::options_description d(
      "fdm_node: steps the Helix flight model in real time and talks DDS (PilotControls in; VehicleState,\n"
      "TrimResult, SimStatus out; TrimCommand and SimControl commands).\n\n"
      "usage: fdm_node --config config/puma.xml [options]\n\noptions");
  d.add_options()
      ("help,h", "this text")
      ("config", po::value<std::string>()->required(), "aircraft configuration (hfdm_config XML)")
      ("inflow", po::value<std::string>()->default_value(""), config::kInflowOptionHelp)
      ("rate", po::value<std::string>()->default_value("100Hz"), "frame rate (VehicleState publication rate), 1 Hz to 10 kHz")
      ("integration-step", po::value<std::string>()->default_value("auto"),
       "RK4 step, 1 us to 1 s; the frame period must be a whole multiple of it, at most 1000 steps. auto: the largest "
       "frame period / n <= 10 ms (one step per frame at 100 Hz), and <= 5 deg of rotor azimuth with individual "
       "blades (4 x 2.5 ms at 100 Hz for the Puma). Checked against RK4's stability limit at every trim")
      ("sched", po::value<std::string>()->default_value("other"), "scheduler: fifo (SCHED_FIFO) or other")
      ("priority", po::value<int>()->default_value(80), "SCHED_FIFO priority (1..99)")
      ("cpu", po::value<int>()->default_value(-1), "pin the loop to this CPU, 0..1023 (-1: no affinity)")
      ("lock-memory", po::bool_switch(), "mlockall after initialization")
      ("vehicle-id", po::value<int>()->default_value(1), "vehicle id (DDS key) of this aircraft, 0..2^31-1")
      ("domain", po::value<int>()->default_value(-1), "DDS domain id, 0..232 (-1: Cyclone's default)")
      ("trim-airspeed", po::value<std::string>()->default_value("0kt"), "start trim: airspeed, 0 to 150 m/s")
      ("trim-flight-path-angle", po::value<std::string>()->default_value("0deg"),
       "start trim: flight-path angle, positive up, between -90deg and 90deg")
      ("trim-altitude", po::value<std::string>()->default_value("500m"), "start trim: altitude, -5 km to 20 km (ISA)")
      ("trim-turn-radius", po::value<std::string>()->default_value("inf"), "start trim: turn radius, 1 m up (inf: straight)")
      ("trim-turn", po::value<std::string>()->default_value("cw"), "start trim: turn direction cw|ccw (seen from above)")
      ("trim-track-angle", po::value<std::string>()->default_value("0deg"), "start trim: track angle chi, -180deg to 180deg")
      ("start", po::value<std::string>()->default_value("air"),
       "air (or advance): from the start trim, advancing; hold: from the start trim, holding; ground: at rest on "
       "the landing gear at the pad, collective down, rotor governed, wheel brakes set, advancing")
      ("ground-elevation", po::value<std::string>()->default_value("0m"), "altitude of the flat terrain, -5 km to 20 km")
      ("pad-north", po::value<std::string>()->default_value("0m"), "--start ground: the pad's NED north position, within 1000 km")
      ("pad-east", po::value<std::string>()->default_value("0m"), "--start ground: the pad's NED east position, within 1000 km")
      ("pad-heading", po::value<std::string>()->default_value("0deg"), "--start ground: the heading on the pad, -360deg to 360deg")
      ("realtime-factor", po::value<double>()->default_value(1.0),
       "sim seconds per wall second, 0.01 to 1000 (0: as fast as possible)")
      ("duration", po::value<std::string>()->default_value("0s"),
       "end after this much loop time, 1 ms to 1e6 s (0s: until SIGINT/SIGTERM)")
      ("stats-csv", po::value<std::string>()->default_value(""), "write per-frame timing to this CSV at exit")
      ("status-interval", po::value<std::string>()->default_value(units::format(sdk::kSimStatusInterval_s, units::Kind::Time)), "SimStatus period (wall time), 10 ms to 1 h")
      ("snapshot-dir", po::value<std::string>()->default_value(""),
       "directory of the snapshots a SimControl saves (NNN.json) and restores (desktop-session: runs/<stamp>/snapshots); "
       "created at the first save")
      ("initial-snapshot", po::value<std::string>()->default_value(""),
       "start from this snapshot (state, controls, sim time; it is also the reset point) instead of the start trim's "
       "state; the start trim still runs (re-trims start from it)");
  return d;
}

// Converts the parsed strings into SI values, each within its range; throws std::invalid_argument naming
// the option.
NodeOptions convert(const po::variables_map& vm) {
  NodeOptions o;
  auto q = [&](const char* name, const options::Range& range) {
    return options::quantity(name, vm[name].as<std::string>(), range);
  };
  auto i = [&](const char* name, const options::IntRange& range) {
    return static_cast<int>(options::integer(name, vm[name].as<int>(), range));
  };
  o.config = vm["config"].as<std::string>();
  o.inflow = vm["inflow"].as<std::string>();
  o.rate_hz = q("rate", options::kRate);
  const std::string step = vm["integration-step"].as<std::string>();
  o.auto_step = step == "auto";
  if (o.auto_step) {
    // Largest frame period / n not above the default step (the model's own limit is applied once it is
    // loaded: auto_integration_step_s).
    const double frame = 1.0 / o.rate_hz;
    o.integration_step_s = frame / std::ceil(frame / model::kDefaultStep_s - 1e-9);
  } else {
    o.integration_step_s = options::quantity("integration-step", step, options::kIntegrationStep);
  }
  const std::string sched = vm["sched"].as<std::string>();
  if (sched != "fifo" && sched != "other") options::fail("sched", "'" + sched + "' is not fifo or other");
  o.sched_fifo = sched == "fifo";
  o.priority = i("priority", kPriority);
  o.cpu = i("cpu", kCpu);
  if (o.cpu >= 0) {
    // One this process may run on (a CPU that does not exist or is outside the cgroup's set would only fail
    // later, at the affinity call, with "Invalid argument").
    cpu_set_t allowed;
    CPU_ZERO(&allowed);
    if (sched_getaffinity(0, sizeof allowed, &allowed) == 0 && !CPU_ISSET(o.cpu, &allowed)) {
      std::string list;
      for (int c = 0; c < CPU_SETSIZE; ++c)
        if (CPU_ISSET(c, &allowed)) list.append(list.empty() ? "" : " ").append(std::to_string(c));
      options::fail("cpu", std::to_string(o.cpu) + " is not a CPU this process may run on (it may use: " + list + ")");
    }
  }
  o.lock_memory = vm["lock-memory"].as<bool>();
  o.vehicle_id = i("vehicle-id", options::kWireId);
  o.domain = i("domain", kDomainOrDefault);
  o.trim.airspeed_mps = q("trim-airspeed", options::kAirspeed);
  o.trim.flight_path_angle_rad = q("trim-flight-path-angle", options::kFlightPathAngle);
  o.trim.altitude_m = q("trim-altitude", analysis::cli::kAltitude);
  o.trim.turn_radius_m = q("trim-turn-radius", options::kTurnRadius);
  const std::string turn = vm["trim-turn"].as<std::string>();
  if (turn != "cw" && turn != "ccw") options::fail("trim-turn", "'" + turn + "' is not cw or ccw");
  o.trim.turn = turn == "cw" ? analysis::TurnDirection::Clockwise : analysis::TurnDirection::CounterClockwise;
  o.trim.track_angle_rad = q("trim-track-angle", options::kHalfTurnAngle);
  const std::string start = vm["start"].as<std::string>();
  if (start != "air" && start != "advance" && start != "hold" && start != "ground")
    options::fail("start", "'" + start + "' is not air, advance, hold or ground");
  o.start_advancing = start != "hold";
  o.start_on_ground = start == "ground";
  o.ground_elevation_m = q("ground-elevation", analysis::cli::kGroundElevation);
  o.pad_north_m = q("pad-north", analysis::cli::kPadPosition);
  o.pad_east_m = q("pad-east", analysis::cli::kPadPosition);
  o.pad_heading_rad = q("pad-heading", analysis::cli::kPadHeading);
  o.realtime_factor = options::number("realtime-factor", vm["realtime-factor"].as<double>(), kRealtimeFactor);
  o.duration_s = q("duration", options::kRunDuration);
  o.stats_csv = vm["stats-csv"].as<std::string>();
  if (!o.stats_csv.empty()) {
    if (const std::string problem = io::OutputFile("--stats-csv", o.stats_csv).check(); !problem.empty())
      throw std::invalid_argument(problem);
  }
  o.status_interval_s = q("status-interval", options::kReportInterval);
  o.snapshot_dir = vm["snapshot-dir"].as<std::string>();
  if (!o.snapshot_dir.empty()) {
    if (const std::string problem = io::check_output_directory("--snapshot-dir", o.snapshot_dir); !problem.empty())
      throw std::invalid_argument(problem);
  }
  o.initial_snapshot = vm["initial-snapshot"].as<std::string>();
  if (!o.initial_snapshot.empty()) {
    if (const std::string problem = io::check_input_file("--initial-snapshot", o.initial_snapshot); !problem.empty())
      throw std::invalid_argument(problem);
  }
  return o;
}

// The frame period must hold a whole number of integration steps, at most kMaxStepsPerFrame.
void check_timing(NodeOptions& o) {
  const double ratio = (1.0 / o.rate_hz) / o.integration_step_s;
  const double whole = std::round(ratio);
  char text[200];
  if (whole < 1.0 || std::abs(ratio - whole) > 1e-9 * ratio) {
    std::snprintf(text, sizeof text, "frame period 1/%g Hz = %g s is not a whole multiple of %g s", o.rate_hz,
                  1.0 / o.rate_hz, o.integration_step_s);
    options::fail("integration-step", text);
  }
  if (whole > kMaxStepsPerFrame) {
    std::snprintf(text, sizeof text, "frame period 1/%g Hz = %g s holds %.0f steps of %g s, more than %d", o.rate_hz,
                  1.0 / o.rate_hz, whole, o.integration_step_s, kMaxStepsPerFrame);
    options::fail("integration-step", text);
  }
  o.steps_per_frame = static_cast<int>(whole);
}

}  // namespace

std::optional<NodeOptions> parse_node_options(int argc, char** argv, int& exit_code) {
  const po::options_description d = describe();
  po::variables_map vm;
  try {
    po::store(po::parse_command_line(argc, argv, d), vm);
    if (vm.count("help")) {
      std::cout << d << "\n";
      exit_code = 0;
      return std::nullopt;
    }
    po::notify(vm);
    NodeOptions o = convert(vm);
    check_timing(o);
    return o;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fdm_node: %s (see --help)\n", e.what());
    exit_code = 2;
    return std::nullopt;
  }
}

}  // namespace helix::node
