#include "options.hpp"

#include <boost/program_options.hpp>

#include <iostream>
#include <sstream>

#include "helix/analysis/cli.hpp"
#include "helix/common/options.hpp"
#include "helix/common/text.hpp"
#include "helix/common/units.hpp"
#include "helix/config/search_path.hpp"

namespace helix::autopilot {
namespace po = boost::program_options;
using units::Kind;

namespace {

// Ranges of this node's own options (the shared ones are in helix/common/options.hpp).
constexpr options::Range kControlRate{Kind::Frequency, 1.0, 1000.0};  // the controller's loop
constexpr options::Range kOfflineDuration{Kind::Time, 1e-3, 3600.0, true};  // --simulate: 0 = off, up to 1 h
constexpr options::IntRange kFitDegree{0, 6};
constexpr options::IntRange kDomainOrDefault{-1, 232};  // -1: Cyclone's default domain
constexpr std::size_t kMaxSweepPoints = 100;

// "0kt,20kt,40kt" -> m/s values, each with its unit and within the airspeed range.
std::vector<double> parse_speed_list(const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(options::quantity("sweep", item, options::kAirspeed));
  if (out.empty()) options::fail("sweep", "needs at least one airspeed");
  if (out.size() > kMaxSweepPoints) options::fail("sweep", std::to_string(out.size()) + " airspeeds, more than 100");
  return out;
}

Mode parse_mode(const std::string& s) {
  if (s == "hover-hold") return Mode::HoverHold;
  if (s == "attitude") return Mode::Attitude;
  if (s == "airspeed-hold") return Mode::AirspeedHold;
  options::fail("mode", "'" + text::abbreviate(s) + "' is not one of hover-hold, attitude, airspeed-hold");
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
      ("airspeed", po::value<std::string>()->default_value("0kt"), "airspeed-hold: commanded airspeed, 0 to 150 m/s")
      ("sweep", po::value<std::string>()->default_value("0kt,10kt,20kt,30kt,40kt,60kt,80kt"),
       "airspeeds of the start-up trim sweep for the schedule")
      ("sweep-altitude", po::value<std::string>()->default_value("500m"), "altitude of the start-up trims, -5 km to 20 km (ISA)")
      ("trim-csv", po::value<std::string>()->default_value(""), "trim points CSV instead of the start-up sweep")
      ("fit-degree", po::value<int>()->default_value(3), "polynomial degree of the schedule, 0..6")
      ("ownership-strength", po::value<int>()->default_value(10), "exclusive-ownership strength, 0..2^31-1 (pilot: 1)")
      ("vehicle-id", po::value<int>()->default_value(1), "vehicle id (DDS key), 0..2^31-1")
      ("source-id", po::value<int>()->default_value(100), "source id written into PilotControls, 0..2^31-1")
      ("domain", po::value<int>()->default_value(-1), "DDS domain id, 0..232 (-1: Cyclone's default)")
      ("rate", po::value<std::string>()->default_value("50Hz"), "control rate, 1 Hz to 1 kHz")
      ("duration", po::value<std::string>()->default_value("0s"), "stop after this wall time, 1 ms to 1e6 s (0s: until SIGINT)")
      ("simulate", po::value<std::string>()->default_value("0s"),
       "offline: fly the hover trim (kicked 1 m/s forward, 0.5 m/s right) closed loop for this sim time, up to 1 h (no DDS), and print the bounds")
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
  if (!vm.count("config")) options::fail("config", "required (e.g. --config config/puma.xml)");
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
  auto q = [&](const char* name, const options::Range& range) {
    return options::quantity(name, vm[name].as<std::string>(), range);
  };
  auto i = [&](const char* name, const options::IntRange& range) {
    return static_cast<int>(options::integer(name, vm[name].as<int>(), range));
  };
  o.targets.airspeed_mps = q("airspeed", options::kAirspeed);
  o.sweep_airspeeds_mps = parse_speed_list(vm["sweep"].as<std::string>());
  o.sweep_altitude_m = q("sweep-altitude", analysis::cli::kAltitude);
  o.trim_csv = vm["trim-csv"].as<std::string>();
  o.fit_degree = i("fit-degree", kFitDegree);
  o.ownership_strength = i("ownership-strength", options::kWireId);
  o.vehicle_id = i("vehicle-id", options::kWireId);
  o.source_id = i("source-id", options::kWireId);
  o.domain = i("domain", kDomainOrDefault);
  o.rate_hz = q("rate", kControlRate);
  o.duration_s = q("duration", options::kRunDuration);
  o.simulate_s = q("simulate", kOfflineDuration);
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
