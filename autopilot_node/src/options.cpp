#include "options.hpp"

#include <boost/program_options.hpp>

#include <iostream>
#include <sstream>

#include "helix/common/units.hpp"
#include "helix/config/search_path.hpp"

namespace helix::autopilot {
namespace po = boost::program_options;
using units::Kind;
using units::quantity_or_throw;

namespace {

// "0kt,20kt,40kt" -> m/s values, each with its unit.
std::vector<double> parse_speed_list(const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(quantity_or_throw("sweep", item, {Kind::Velocity}));
  if (out.empty()) throw std::invalid_argument("--sweep: needs at least one airspeed");
  return out;
}

Mode parse_mode(const std::string& s) {
  if (s == "hover-hold") return Mode::HoverHold;
  if (s == "attitude") return Mode::Attitude;
  if (s == "airspeed-hold") return Mode::AirspeedHold;
  throw std::invalid_argument("--mode: '" + s + "' is not one of hover-hold, attitude, airspeed-hold");
}

po::options_description describe() {
  po::options_description d(
      "autopilot_node: hands-free controller publishing PilotControls with a higher exclusive-ownership strength\n"
      "than the pilot; the FDM follows it while it is alive and falls back to the pilot when it stops.\n\n"
      "usage: autopilot_node --config config/puma.xml [options]\n\noptions");
  d.add_options()("help,h", "this text")
      ("config", po::value<std::string>(), "aircraft configuration (the FDM's)")
      ("inflow", po::value<std::string>()->default_value(""), helix::config::kInflowOptionHelp)
      ("gains", po::value<std::string>()->default_value(""),
       "gain file (default: autopilot.xml beside the config, else in HELIX_CONFIG_PATH, else the shipped config/)")
      ("mode", po::value<std::string>()->default_value("hover-hold"), "hover-hold | attitude | airspeed-hold")
      ("airspeed", po::value<std::string>()->default_value("0kt"), "airspeed-hold: commanded airspeed")
      ("sweep", po::value<std::string>()->default_value("0kt,10kt,20kt,30kt,40kt,60kt,80kt"),
       "airspeeds of the start-up trim sweep for the schedule")
      ("sweep-altitude", po::value<std::string>()->default_value("500m"), "altitude of the start-up trims")
      ("trim-csv", po::value<std::string>()->default_value(""), "trim points CSV instead of the start-up sweep")
      ("fit-degree", po::value<int>()->default_value(3), "polynomial degree of the schedule")
      ("ownership-strength", po::value<int>()->default_value(10), "exclusive-ownership strength (pilot: 1)")
      ("vehicle-id", po::value<int>()->default_value(1), "vehicle id (DDS key)")
      ("source-id", po::value<int>()->default_value(100), "source id written into PilotControls")
      ("domain", po::value<int>()->default_value(-1), "DDS domain id (-1: Cyclone's default)")
      ("rate", po::value<std::string>()->default_value("50Hz"), "control rate")
      ("duration", po::value<std::string>()->default_value("0s"), "stop after this wall time (0s: until SIGINT)")
      ("simulate", po::value<std::string>()->default_value("0s"),
       "offline: fly the hover trim (kicked 1 m/s forward, 0.5 m/s right) closed loop for this sim time (no DDS) and print the bounds")
      ("altitude-profile", po::value<std::string>()->default_value(""),
       "height above the engagement point over time since engagement, T:H,T:H,... (0s:0m,5s:3m,20s:25m; linear, the "
       "last held; below the ground lands): the altitude reference of hover-hold and attitude")
      ("engage", po::value<std::string>()->default_value("start"),
       "start: engage on the first VehicleState; lift-off: on the first VehicleState off the ground (after a "
       "take-off by the pilot), publishing nothing before")
      ("start", po::value<std::string>()->default_value("air"),
       "with --simulate: air (the hover trim) or ground (at rest on the gear, the --pilot-input script until lift-off, "
       "then the controller)")
      ("pilot-input", po::value<std::vector<std::string>>()->composing(),
       "with --simulate --start ground: the pilot's scripted inputs before lift-off (pilot_input_node's --input grammar)");
  return d;
}

}  // namespace

std::optional<NodeOptions> parse_options(int argc, char** argv) {
  const auto d = describe();
  po::variables_map vm;
  po::store(po::parse_command_line(argc, argv, d), vm);
  if (vm.count("help")) {
    std::cout << d << "\n";
    return std::nullopt;
  }
  po::notify(vm);
  NodeOptions o;
  if (!vm.count("config")) throw std::invalid_argument("--config: required (e.g. --config config/puma.xml)");
  o.config = vm["config"].as<std::string>();
  o.inflow = vm["inflow"].as<std::string>();
  o.gains = vm["gains"].as<std::string>();
  if (o.gains.empty()) {
    const auto found = helix::config::find_referenced_file("autopilot.xml", o.config,
                                                           helix::config::SearchPath::from_environment());
    std::string places;
    for (const std::string& p : found.looked_in) places += (places.empty() ? "" : ", ") + p;
    if (found.path.empty()) throw std::invalid_argument("--gains: no autopilot.xml found; looked in " + places);
    o.gains = found.path;
  }
  o.targets.mode = parse_mode(vm["mode"].as<std::string>());
  o.targets.airspeed_mps = quantity_or_throw("airspeed", vm["airspeed"].as<std::string>(), {Kind::Velocity});
  o.sweep_airspeeds_mps = parse_speed_list(vm["sweep"].as<std::string>());
  o.sweep_altitude_m = quantity_or_throw("sweep-altitude", vm["sweep-altitude"].as<std::string>(), {Kind::Length});
  o.trim_csv = vm["trim-csv"].as<std::string>();
  o.fit_degree = vm["fit-degree"].as<int>();
  if (o.fit_degree < 0 || o.fit_degree > 6) throw std::invalid_argument("--fit-degree: must be in 0..6");
  o.ownership_strength = vm["ownership-strength"].as<int>();
  o.vehicle_id = vm["vehicle-id"].as<int>();
  o.source_id = vm["source-id"].as<int>();
  o.domain = vm["domain"].as<int>();
  o.rate_hz = quantity_or_throw("rate", vm["rate"].as<std::string>(), {Kind::Frequency});
  if (!(o.rate_hz > 0.0 && o.rate_hz <= 1000.0)) throw std::invalid_argument("--rate: must be in (0, 1000] Hz");
  o.duration_s = quantity_or_throw("duration", vm["duration"].as<std::string>(), {Kind::Time});
  o.simulate_s = quantity_or_throw("simulate", vm["simulate"].as<std::string>(), {Kind::Time});
  if (o.duration_s < 0 || o.simulate_s < 0) throw std::invalid_argument("--duration/--simulate: must not be negative");
  if (const std::string p = vm["altitude-profile"].as<std::string>(); !p.empty()) o.targets.altitude_profile = parse_altitude_profile(p);
  const std::string engage = vm["engage"].as<std::string>();
  if (engage != "start" && engage != "lift-off") throw std::invalid_argument("--engage: '" + engage + "' is not start or lift-off");
  o.engage_at_lift_off = engage == "lift-off";
  const std::string start = vm["start"].as<std::string>();
  if (start != "air" && start != "ground") throw std::invalid_argument("--start: '" + start + "' is not air or ground");
  o.simulate_from_ground = start == "ground";
  if (o.simulate_from_ground && o.simulate_s <= 0.0) throw std::invalid_argument("--start ground: only with --simulate");
  if (vm.count("pilot-input")) {
    if (!o.simulate_from_ground) throw std::invalid_argument("--pilot-input: only with --simulate --start ground");
    for (const std::string& spec : vm["pilot-input"].as<std::vector<std::string>>()) o.pilot_script.push_back(script::parse_input(spec));
  }
  return o;
}

}  // namespace helix::autopilot
