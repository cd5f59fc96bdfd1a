// pilot_input_node command line: Boost.Program_options, quantities with units via helix::units.
#include "options.hpp"

#include <boost/program_options.hpp>

#include <iostream>
#include <stdexcept>

#include "helix/common/options.hpp"
#include "helix/common/text.hpp"
#include "helix/common/units.hpp"

namespace helix::pilot {

namespace po = boost::program_options;

namespace {

// Initial controls and key steps, in pilot units (the <metrics> ranges are within +-10, limits.cpp).
constexpr options::Range kPilotUnits{units::Kind::Dimensionless, -10.0, 10.0};
constexpr options::Range kKeyStep{units::Kind::Dimensionless, 1e-4, 1.0};

po::options_description describe() {
  po::options_description d("pilot_input_node: publishes PilotControls (offsets around the trim) at a fixed rate");
  d.add_options()
      ("help", "this text")
      ("source", po::value<std::string>()->default_value("trim"), "joystick | keyboard | script | trim")
      ("device", po::value<std::string>(), "joystick device (default /dev/input/js0)")
      ("joystick-map", po::value<std::string>(), "joystick mapping file (e.g. config/joystick.xml); default: built-in 4-axis map")
      ("script", po::value<std::string>(), "CSV time history: time, then columns named after controls (offsets around the trim)")
      ("input", po::value<std::vector<std::string>>()->multitoken()->composing(),
       ("scripted inputs, summed: " + script::input_help()).c_str())
      ("rate", po::value<std::string>()->default_value("100Hz"), "publication rate, 1 Hz to 10 kHz")
      ("vehicle-id", po::value<std::int32_t>()->default_value(1), "vehicle id (DDS key), 0..2^31-1")
      ("source-id", po::value<std::int32_t>()->default_value(1), "source id written in PilotControls, 0..2^31-1")
      ("ownership-strength", po::value<std::int32_t>()->default_value(1), "exclusive-ownership strength, 0..2^31-1")
      ("config", po::value<std::string>()->default_value("config/puma.xml"), "aircraft config (its <metrics> ranges)")
      ("domain", po::value<std::uint32_t>(), "DDS domain id, 0..232 (default: the CYCLONEDDS_URI default)")
      ("initial-controls", po::value<std::string>(),
       "c,l,lo,p: trim to start from without waiting for a TrimResult (pilot units, each -10 to 10)")
      ("key-step", po::value<double>()->default_value(0.01), "keyboard: pilot units per key press, 1e-4 to 1")
      ("time", po::value<std::string>()->default_value("sim"), "script clock: sim (the FDM's sim time) | wall")
      ("duration", po::value<std::string>(), "stop after this wall time, 1 ms to 1e6 s (e.g. 10s); 0s or none: until SIGINT/SIGTERM");
  return d;
}

SourceKind parse_source(const std::string& s) {
  if (s == "joystick") return SourceKind::Joystick;
  if (s == "keyboard") return SourceKind::Keyboard;
  if (s == "script") return SourceKind::Script;
  if (s == "trim") return SourceKind::Trim;
  options::fail("source", "'" + text::abbreviate(s) + "' is not one of joystick, keyboard, script, trim");
}

// "c,l,lo,p" -> Controls.
Controls parse_controls(const std::string& text) {
  Controls c;
  std::size_t pos = 0;
  for (std::size_t i = 0; i < kControlCount; ++i) {
    const std::size_t next = text.find(',', pos);
    if ((i + 1 < kControlCount) == (next == std::string::npos))
      options::fail("initial-controls", "'" + text::abbreviate(text) + "' needs four numbers: collective,lateral,longitudinal,pedal");
    const auto parsed = units::parse_quantity(text.substr(pos, next - pos), {units::Kind::Dimensionless}, true);
    if (!parsed.ok()) options::fail("initial-controls", parsed.error);
    c.value[i] = options::number("initial-controls", parsed.si, kPilotUnits);
    pos = next + 1;
  }
  return c;
}

// Options that only make sense with one source are errors elsewhere (no silent ignoring).
void check_source_options(const po::variables_map& vm, SourceKind source) {
  auto only = [&](const char* option, SourceKind kind, const char* name) {
    if (vm.count(option) && source != kind)
      throw std::invalid_argument(std::string("--") + option + ": only with --source " + name);
  };
  only("device", SourceKind::Joystick, "joystick");
  only("joystick-map", SourceKind::Joystick, "joystick");
  only("script", SourceKind::Script, "script");
  only("input", SourceKind::Script, "script");
  if (source == SourceKind::Script && vm.count("script") == vm.count("input"))
    throw std::invalid_argument("--source script: give either --script F.csv or --input SPEC... (one of them)");
}

}  // namespace

std::optional<NodeOptions> parse_options(int argc, char** argv) {
  const auto desc = describe();
  po::variables_map vm;
  po::store(po::parse_command_line(argc, argv, desc), vm);
  po::notify(vm);
  if (vm.count("help")) {
    std::cout << desc << "\n";
    return std::nullopt;
  }
  NodeOptions o;
  o.source = parse_source(vm["source"].as<std::string>());
  check_source_options(vm, o.source);
  if (vm.count("device")) o.device = vm["device"].as<std::string>();
  if (vm.count("joystick-map")) o.joystick_map = vm["joystick-map"].as<std::string>();
  if (vm.count("script")) o.script_csv = vm["script"].as<std::string>();
  if (vm.count("input"))
    for (const auto& spec : vm["input"].as<std::vector<std::string>>()) o.inputs.push_back(script::parse_input(spec));
  o.rate_hz = options::quantity("rate", vm["rate"].as<std::string>(), options::kRate);
  o.vehicle_id = static_cast<std::int32_t>(options::integer("vehicle-id", vm["vehicle-id"].as<std::int32_t>(), options::kWireId));
  o.source_id = static_cast<std::int32_t>(options::integer("source-id", vm["source-id"].as<std::int32_t>(), options::kWireId));
  o.ownership_strength = static_cast<std::int32_t>(
      options::integer("ownership-strength", vm["ownership-strength"].as<std::int32_t>(), options::kWireId));
  o.config = vm["config"].as<std::string>();
  if (vm.count("domain")) o.domain = static_cast<std::uint32_t>(options::integer("domain", vm["domain"].as<std::uint32_t>(), options::kDomainId));
  if (vm.count("initial-controls")) o.initial_controls = parse_controls(vm["initial-controls"].as<std::string>());
  o.key_step = options::number("key-step", vm["key-step"].as<double>(), kKeyStep);
  const std::string time = vm["time"].as<std::string>();
  if (time != "sim" && time != "wall") options::fail("time", "'" + text::abbreviate(time) + "' is not sim or wall");
  o.time_source = time == "sim" ? TimeSource::Sim : TimeSource::Wall;
  if (vm.count("duration")) {
    o.duration_s = options::quantity("duration", vm["duration"].as<std::string>(), options::kRunDuration);
  }
  return o;
}

}  // namespace helix::pilot
