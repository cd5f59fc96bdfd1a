#include "node_options.hpp"

#include "helix/common/units.hpp"
#include "helix/config/search_path.hpp"

#include <boost/program_options.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>

namespace helix::node {

namespace po = boost::program_options;
using units::Kind;
using units::quantity_or_throw;

namespace {

po::options_description describe() {
  po::options_description d(
      "fdm_node: steps the Helix flight model in real time and talks DDS (PilotControls in; VehicleState,\n"
      "TrimResult, SimStatus out; TrimCommand and SimControl commands).\n\n"
      "usage: fdm_node --config config/puma.xml [options]\n\noptions");
  d.add_options()
      ("help,h", "this text")
      ("config", po::value<std::string>()->required(), "aircraft configuration (hfdm_config XML)")
      ("inflow", po::value<std::string>()->default_value(""), config::kInflowOptionHelp)
      ("rate", po::value<std::string>()->default_value("100Hz"), "frame rate (VehicleState publication rate)")
      ("integration-step", po::value<std::string>()->default_value("auto"),
       "RK4 step; the frame period must be a whole multiple. auto: the largest frame period / n <= 10 ms (one step "
       "per frame at 100 Hz). Checked against RK4's stability limit at every trim")
      ("sched", po::value<std::string>()->default_value("other"), "scheduler: fifo (SCHED_FIFO) or other")
      ("priority", po::value<int>()->default_value(80), "SCHED_FIFO priority (1..99)")
      ("cpu", po::value<int>()->default_value(-1), "pin the loop to this CPU (-1: no affinity)")
      ("lock-memory", po::bool_switch(), "mlockall after initialization")
      ("vehicle-id", po::value<int>()->default_value(1), "vehicle id (DDS key) of this aircraft")
      ("domain", po::value<int>()->default_value(-1), "DDS domain id (-1: Cyclone's default)")
      ("trim-airspeed", po::value<std::string>()->default_value("0kt"), "start trim: airspeed")
      ("trim-flight-path-angle", po::value<std::string>()->default_value("0deg"), "start trim: flight-path angle, positive up")
      ("trim-altitude", po::value<std::string>()->default_value("500m"), "start trim: altitude")
      ("trim-turn-radius", po::value<std::string>()->default_value("inf"), "start trim: turn radius (inf: straight)")
      ("trim-turn", po::value<std::string>()->default_value("cw"), "start trim: turn direction cw|ccw (seen from above)")
      ("trim-track-angle", po::value<std::string>()->default_value("0deg"), "start trim: track angle chi")
      ("start", po::value<std::string>()->default_value("air"),
       "air (or advance): from the start trim, advancing; hold: from the start trim, holding; ground: at rest on "
       "the landing gear at the pad, collective down, rotor governed, wheel brakes set, advancing")
      ("ground-elevation", po::value<std::string>()->default_value("0m"), "altitude of the flat terrain")
      ("pad-north", po::value<std::string>()->default_value("0m"), "--start ground: the pad's NED north position")
      ("pad-east", po::value<std::string>()->default_value("0m"), "--start ground: the pad's NED east position")
      ("pad-heading", po::value<std::string>()->default_value("0deg"), "--start ground: the heading on the pad")
      ("realtime-factor", po::value<double>()->default_value(1.0), "sim seconds per wall second (0: as fast as possible)")
      ("duration", po::value<std::string>()->default_value("0s"), "end after this much loop time (0s: until SIGINT/SIGTERM)")
      ("stats-csv", po::value<std::string>()->default_value(""), "write per-frame timing to this CSV at exit")
      ("status-interval", po::value<std::string>()->default_value("1s"), "SimStatus period (wall time)")
      ("snapshot-dir", po::value<std::string>()->default_value(""),
       "directory of the snapshots a SimControl saves (NNN.json) and restores (desktop-session: runs/<stamp>/snapshots)")
      ("initial-snapshot", po::value<std::string>()->default_value(""),
       "start from this snapshot (state, controls, sim time; it is also the reset point) instead of the start trim's "
       "state; the start trim still runs (re-trims start from it)");
  return d;
}

// Converts the parsed strings into SI values; throws std::invalid_argument naming the option.
NodeOptions convert(const po::variables_map& vm) {
  NodeOptions o;
  o.config = vm["config"].as<std::string>();
  o.inflow = vm["inflow"].as<std::string>();
  o.rate_hz = quantity_or_throw("rate", vm["rate"].as<std::string>(), {Kind::Frequency});
  const std::string step = vm["integration-step"].as<std::string>();
  if (step == "auto") {
    // Largest frame period / n not above the default step (a frame period that is not positive is reported
    // by check_timing).
    const double frame = 1.0 / o.rate_hz;
    o.integration_step_s = frame > 0.0 ? frame / std::ceil(frame / model::kDefaultStep_s - 1e-9) : model::kDefaultStep_s;
  } else {
    o.integration_step_s = quantity_or_throw("integration-step", step, {Kind::Time});
  }
  const std::string sched = vm["sched"].as<std::string>();
  if (sched != "fifo" && sched != "other") throw std::invalid_argument("--sched: '" + sched + "' is not fifo or other");
  o.sched_fifo = sched == "fifo";
  o.priority = vm["priority"].as<int>();
  if (o.priority < 1 || o.priority > 99) throw std::invalid_argument("--priority: must be 1..99");
  o.cpu = vm["cpu"].as<int>();
  o.lock_memory = vm["lock-memory"].as<bool>();
  o.vehicle_id = vm["vehicle-id"].as<int>();
  o.domain = vm["domain"].as<int>();
  o.trim.airspeed_mps = quantity_or_throw("trim-airspeed", vm["trim-airspeed"].as<std::string>(), {Kind::Velocity});
  o.trim.flight_path_angle_rad = quantity_or_throw("trim-flight-path-angle", vm["trim-flight-path-angle"].as<std::string>(), {Kind::Angle});
  o.trim.altitude_m = quantity_or_throw("trim-altitude", vm["trim-altitude"].as<std::string>(), {Kind::Length});
  const std::string radius_text = vm["trim-turn-radius"].as<std::string>();
  o.trim.turn_radius_m = radius_text == "inf" ? INFINITY : quantity_or_throw("trim-turn-radius", radius_text, {Kind::Length});
  const std::string turn = vm["trim-turn"].as<std::string>();
  if (turn != "cw" && turn != "ccw") throw std::invalid_argument("--trim-turn: '" + turn + "' is not cw or ccw");
  o.trim.turn = turn == "cw" ? analysis::TurnDirection::Clockwise : analysis::TurnDirection::CounterClockwise;
  o.trim.track_angle_rad = quantity_or_throw("trim-track-angle", vm["trim-track-angle"].as<std::string>(), {Kind::Angle});
  const std::string start = vm["start"].as<std::string>();
  if (start != "air" && start != "advance" && start != "hold" && start != "ground")
    throw std::invalid_argument("--start: '" + start + "' is not air, advance, hold or ground");
  o.start_advancing = start != "hold";
  o.start_on_ground = start == "ground";
  o.ground_elevation_m = quantity_or_throw("ground-elevation", vm["ground-elevation"].as<std::string>(), {Kind::Length});
  o.pad_north_m = quantity_or_throw("pad-north", vm["pad-north"].as<std::string>(), {Kind::Length});
  o.pad_east_m = quantity_or_throw("pad-east", vm["pad-east"].as<std::string>(), {Kind::Length});
  o.pad_heading_rad = quantity_or_throw("pad-heading", vm["pad-heading"].as<std::string>(), {Kind::Angle});
  o.realtime_factor = vm["realtime-factor"].as<double>();
  if (!(o.realtime_factor >= 0.0)) throw std::invalid_argument("--realtime-factor: must be >= 0");
  o.duration_s = quantity_or_throw("duration", vm["duration"].as<std::string>(), {Kind::Time});
  o.stats_csv = vm["stats-csv"].as<std::string>();
  o.status_interval_s = quantity_or_throw("status-interval", vm["status-interval"].as<std::string>(), {Kind::Time});
  o.snapshot_dir = vm["snapshot-dir"].as<std::string>();
  o.initial_snapshot = vm["initial-snapshot"].as<std::string>();
  return o;
}

// The frame period must hold a whole number of integration steps.
void check_timing(NodeOptions& o) {
  if (!(o.rate_hz > 0.0)) throw std::invalid_argument("--rate: must be positive");
  if (!(o.integration_step_s > 0.0)) throw std::invalid_argument("--integration-step: must be positive");
  const double ratio = (1.0 / o.rate_hz) / o.integration_step_s;
  const double whole = std::round(ratio);
  if (whole < 1.0 || std::abs(ratio - whole) > 1e-9 * ratio) {
    char text[200];
    std::snprintf(text, sizeof text, "--integration-step: frame period 1/%g Hz = %g s is not a whole multiple of %g s",
                  o.rate_hz, 1.0 / o.rate_hz, o.integration_step_s);
    throw std::invalid_argument(text);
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
