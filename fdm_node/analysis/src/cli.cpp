// Shared command-line options of the analysis commands (cli.hpp).
#include "helix/analysis/cli.hpp"

#include "helix/common/options.hpp"
#include "helix/common/output_file.hpp"
#include "helix/common/text.hpp"
#include "helix/common/units.hpp"
#ifdef HELIX_HAVE_AIRCRAFT_CONFIG
#include "helix/config/aircraft_config.hpp"
#endif

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>

namespace helix::analysis::cli {

using units::Kind;

void add_config_options(po::options_description& d) {
#ifdef HELIX_HAVE_AIRCRAFT_CONFIG
  const char* inflow_help = config::kInflowOptionHelp;
#else
  const char* inflow_help = "inflow models XML (this build has no configuration reader)";
#endif
  d.add_options()("help,h", "show this help")("config", po::value<std::string>()->required(),
                                                "aircraft configuration XML (config/puma.xml, ...)")(
      "inflow", po::value<std::string>()->default_value(""), inflow_help)(
      "blade-model", po::value<std::string>(),
      "multiblade | individual: every main rotor's blade model instead of the configuration's (individual: each "
      "blade its own flap state at its own azimuth; trims are then periodic, docs/individual_blades.md)")(
      "azimuth-step", po::value<std::string>()->default_value("5deg"),
      "rotor azimuth step of the periodic trim of individual blades, 0.5deg to 30deg");
}

TrimOptions trim_options(const po::variables_map& vm) {
  TrimOptions o;
  o.azimuth_step_rad = options::quantity("azimuth-step", vm["azimuth-step"].as<std::string>(), kAzimuthStep);
  if (vm.count("blade-model")) {
    const std::string b = vm["blade-model"].as<std::string>();
    if (b != "multiblade" && b != "individual")
      options::fail("blade-model", "'" + text::abbreviate(b) + "' is not multiblade or individual");
  }
  return o;
}

void add_flight_condition_options(po::options_description& d, bool with_airspeed) {
  if (with_airspeed)
    d.add_options()("airspeed", po::value<std::string>()->required(), "airspeed V, e.g. 100kt, 30m/s (0 to 150 m/s)");
  d.add_options()("flight-path-angle", po::value<std::string>()->default_value("0deg"),
                  "flight-path angle gamma, positive up (3deg), between -90deg and 90deg")(
      "altitude", po::value<std::string>()->default_value("0m"), "altitude h (500m, 1000ft), -5 km to 20 km (the ISA model's range)")(
      "turn-radius", po::value<std::string>()->default_value("inf m"), "turn radius R, 1 m up (inf = straight)")(
      "turn", po::value<std::string>()->default_value("cw"), "turn direction seen from above: cw | ccw")(
      "track-angle", po::value<std::string>()->default_value("0deg"), "flight track angle chi (X - Psi), -180deg to 180deg");
}

FlightCondition flight_condition(const po::variables_map& vm, bool with_airspeed) {
  FlightCondition fc;
  auto q = [&](const char* name, const options::Range& range) {
    return options::quantity(name, vm[name].as<std::string>(), range);
  };
  if (with_airspeed) fc.airspeed_mps = q("airspeed", options::kAirspeed);
  fc.flight_path_angle_rad = q("flight-path-angle", options::kFlightPathAngle);
  fc.altitude_m = q("altitude", kAltitude);
  fc.turn_radius_m = q("turn-radius", options::kTurnRadius);
  fc.track_angle_rad = q("track-angle", options::kHalfTurnAngle);
  const std::string turn = vm["turn"].as<std::string>();
  if (turn != "cw" && turn != "ccw") options::fail("turn", "'" + text::abbreviate(turn) + "' must be cw or ccw");
  fc.turn = turn == "cw" ? TurnDirection::Clockwise : TurnDirection::CounterClockwise;
  return fc;
}

void add_airspeed_range_options(po::options_description& d, const char* example) {
  d.add_options()("airspeed", po::value<std::string>()->required(),
                  ("airspeed range start:stop:step, e.g. " + std::string(example) + " (0 to 150 m/s, at most 1000 points)").c_str());
  add_flight_condition_options(d, false);
}

std::optional<AirspeedRange> airspeed_range(const po::variables_map& vm, const char* name,
                                            std::initializer_list<const char*> outputs) {
  try {
    AirspeedRange range{flight_condition(vm, false), parse_airspeed_range("airspeed", vm["airspeed"].as<std::string>()),
                        trim_options(vm)};
    check_outputs(vm, outputs);
    return range;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "helix-analyze %s: %s\n", name, e.what());
    return std::nullopt;
  }
}

int parse(int argc, char** argv, const po::options_description& d, po::variables_map& vm, const char* name,
          const char* usage) {
  try {
    po::store(po::command_line_parser(argc, argv).options(d).run(), vm);
    if (vm.count("help")) {
      std::cout << "usage: helix-analyze " << name << " " << usage << "\n\n" << d << "\n";
      return 0;
    }
    po::notify(vm);
  } catch (const po::error& e) {
    std::fprintf(stderr, "helix-analyze %s: %s (see helix-analyze %s --help)\n", name, e.what(), name);
    return 2;
  }
  return -1;
}

void check_outputs(const po::variables_map& vm, std::initializer_list<const char*> names) {
  for (const char* name : names) {
    if (!vm.count(name)) continue;
    const std::string& path = vm[name].as<std::string>();
    const std::string problem = io::OutputFile(options::option_name(name), path).check();
    if (!problem.empty()) throw std::invalid_argument(problem);
    // Figures are PNG only: a file named for another format would hold PNG data under the wrong name.
    if (std::string_view(name) == "plot") {
      std::string ext = std::filesystem::path(path).extension().string();
      for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if (!ext.empty() && ext != ".png") {
        std::string what;
        throw std::invalid_argument(what.append(options::option_name(name)).append(": ").append(path).append(
            ": the figure is a PNG image; name the file *.png"));
      }
    }
  }
}

std::optional<model::Model> load_model(const po::variables_map& vm) {
#ifdef HELIX_HAVE_AIRCRAFT_CONFIG
  const config::LoadResult r = config::load_aircraft(vm["config"].as<std::string>(), vm["inflow"].as<std::string>());
  if (!r.config) {
    for (const config::LoadError& e : r.errors) std::fprintf(stderr, "%s\n", e.to_string().c_str());
    return std::nullopt;
  }
  model::Params p = r.config->params;
  if (vm.count("blade-model")) {
    const std::string b = vm["blade-model"].as<std::string>();
    if (b != "multiblade" && b != "individual") {
      std::fprintf(stderr, "helix-analyze: --blade-model: '%s' is not multiblade or individual\n", text::abbreviate(b).c_str());
      return std::nullopt;
    }
    for (model::RotorParams& rotor : p.rotors)
      rotor.blade_model = b == "individual" ? model::BladeModel::Individual : model::BladeModel::Multiblade;
  }
  try {
    return model::make_model(p);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "helix-analyze: %s\n", e.what());
    return std::nullopt;
  }
#else
  (void)vm;
  std::fprintf(stderr, "helix-analyze: built without the configuration reader (fdm_node/aircraft_config)\n");
  return std::nullopt;
#endif
}

std::vector<double> parse_airspeed_range(const std::string& option, const std::string& text) {
  // Split "a:b:c<unit>"; the unit is taken from the last field and applied to all three.
  std::vector<std::string> parts;
  size_t begin = 0;
  for (size_t i = 0; i <= text.size(); ++i)
    if (i == text.size() || text[i] == ':') parts.push_back(text.substr(begin, i - begin)), begin = i + 1;
  if (parts.size() == 1) return {options::quantity(option, text, options::kAirspeed)};
  std::string shown;  // (built by append: GCC 12 warns -Wrestrict on literal + std::string)
  shown.append("'").append(text::abbreviate(text)).append("'");
  if (parts.size() != 3) options::fail(option, shown + " must be start:stop:step<unit>");
  const std::string& last = parts[2];
  size_t unit_at = last.find_first_not_of("0123456789.eE+- ");
  if (unit_at == std::string::npos) options::fail(option, shown + " needs a unit (0:160:5kt)");
  const std::string unit = last.substr(unit_at);
  // Each field's number on its own, so that the message names the field the user typed.
  const char* const names[3] = {"start", "stop", "step"};
  for (int i = 0; i < 3; ++i) {
    const std::string number = i < 2 ? parts[static_cast<size_t>(i)] : last.substr(0, unit_at);
    const text::Number n = text::parse_real(text::trim(number));
    if (!n.ok()) {
      std::string what;
      options::fail(option, what.append(shown).append(": its ").append(names[i]).append(": ").append(n.error));
    }
  }
  const double a = options::quantity(option, parts[0] + unit, options::kAirspeed);
  const double b = options::quantity(option, parts[1] + unit, options::kAirspeed);
  const double step = units::quantity_or_throw(option, last, {Kind::Velocity});
  if (!(step > 0) || b < a) options::fail(option, shown + " needs start <= stop and step > 0");
  const double n = std::floor((b - a) / step + 1e-9);
  if (n + 1 > kMaxRangePoints) {
    options::fail(option, shown + " has " + std::to_string(static_cast<long long>(n + 1)) + " points, more than " +
                              std::to_string(kMaxRangePoints));
  }
  std::vector<double> v;
  for (int i = 0; i <= static_cast<int>(n); ++i) v.push_back(a + i * step);
  return v;
}

}  // namespace helix::analysis::cli
