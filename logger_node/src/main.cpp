// logger_node: writes the states and controls of one vehicle as CSV strip-chart files that kst2 plots live
// (paper §IV.C.1). Command line -> NodeOptions -> run_node (node.cpp).
#include <boost/program_options.hpp>

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "helix/common/options.hpp"
#include "helix/common/units.hpp"
#include "helix/dds/dds.hpp"
#include "helix/logger/spec.hpp"
#include "node.hpp"

namespace po = boost::program_options;
using helix::units::Kind;

namespace {

// Longest time a row stays in memory: 1 ms to 10 s.
constexpr helix::options::Range kFlushInterval{Kind::Time, 1e-3, 10.0};

// The command line as one string, for session.txt.
std::string join_args(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) {
    if (i > 0) s.push_back(' ');
    s.append(argv[i]);
  }
  return s;
}

// --list-columns: "VehicleState: u_mps [m/s], ..." per topic.
void list_columns() {
  using helix::logger::Topic;
  for (Topic t : {Topic::VehicleState, Topic::PilotControls, Topic::SimStatus}) {
    std::cout << helix::logger::topic_name(t) << ":\n";
    for (const helix::logger::Field& f : helix::logger::fields_of(t)) std::cout << "  " << f.name << " [" << f.unit << "]\n";
  }
}

po::options_description describe_options() {
  po::options_description d(
      "logger_node: CSV files of VehicleState / PilotControls / SimStatus for kst2\n"
      "Usage: logger_node [--output-dir runs] [--log F.xml | --file NAME:topic:col,col,...]...\n"
      "Each file: time (sim_time_s) in column 1, then the chosen columns; names and units in\n"
      "<run>/<file>.columns and <run>/session.txt, and a kst2 session <run>/<file>.kst (labelled panels, last 20 s).\n"
      "Default files: pilot_ctrls.csv, states.csv, sim_status.csv, and the complete record that helix-replay\n"
      "republishes: vehicle_state_full.csv, pilot_controls_full.csv.\n"
      "Topics: VehicleState, PilotControls, SimStatus; an unknown column lists the valid ones.\nOptions");
  d.add_options()
      ("help,h", "this text")
      ("list-columns", "print every topic's column names and units, then exit")
      ("output-dir", po::value<std::string>()->default_value("runs"), "a new <YYYYmmdd-HHMMSS> directory per run, and a 'latest' link")
      ("log", po::value<std::vector<std::string>>(), "log XML file: <log><file name= topic=><column name=/>...</file></log>")
      ("file", po::value<std::vector<std::string>>(), "NAME:topic:col,col,... (repeatable)")
      ("vehicle-id", po::value<int>()->default_value(1), "vehicle whose samples are logged, 0..2^31-1")
      ("flush-interval", po::value<std::string>()->default_value("0.01s"), "longest time a row stays in memory, 1 ms to 10 s")
      ("rate", po::value<std::string>()->default_value("100Hz"),
       "expected FDM rate (reader depth, ring size, kst window), 1 Hz to 10 kHz")
      ("domain", po::value<unsigned>()->default_value(0), "DDS domain id, 0..232")
      ("config-file-name", po::value<std::string>()->default_value(""), "aircraft config of the session, recorded in session.txt")
      ("header", "write a '# name [unit], ...' first line in each CSV (for other tools; kst2 2.0.8's default ASCII settings plot it as a row of zeros)");
  return d;
}

// Command line -> options; throws std::invalid_argument("--option: message") on bad values.
helix::logger::NodeOptions to_options(const po::variables_map& vm, const std::string& command_line) {
  helix::logger::NodeOptions o;
  o.output_dir = vm["output-dir"].as<std::string>();
  o.vehicle_id = static_cast<int>(helix::options::integer("vehicle-id", vm["vehicle-id"].as<int>(), helix::options::kWireId));
  o.domain = static_cast<unsigned>(helix::options::integer("domain", vm["domain"].as<unsigned>(), helix::options::kDomainId));
  o.config_file_name = vm["config-file-name"].as<std::string>();
  o.command_line = command_line;
  o.header = vm.count("header") > 0;
  o.flush_interval_s =
      helix::options::quantity("flush-interval", vm["flush-interval"].as<std::string>(), kFlushInterval);
  o.rate_hz = helix::options::quantity("rate", vm["rate"].as<std::string>(), helix::options::kRate);
  if (vm.count("log"))
    for (const std::string& path : vm["log"].as<std::vector<std::string>>()) {
      auto specs = helix::logger::load_log_xml(path);
      o.specs.insert(o.specs.end(), specs.begin(), specs.end());
    }
  if (vm.count("file"))
    for (const std::string& text : vm["file"].as<std::vector<std::string>>()) {
      try {
        o.specs.push_back(helix::logger::parse_file_spec(text));
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(std::string("--file: ") + e.what());
      }
    }
  if (o.specs.empty()) o.specs = helix::logger::default_specs();
  helix::logger::check_specs(o.specs);
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  // A line at a time: the launcher and a log file see each event when it happens, not at exit.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  // Before any thread or participant exists (ShutdownSignal contract).
  helix::dds::ShutdownSignal::block_signals();
  const po::options_description desc = describe_options();
  helix::logger::NodeOptions options;
  try {
    po::variables_map vm;
    po::store(po::parse_command_line(argc, argv, desc), vm);
    if (vm.count("help")) {
      std::cout << desc << "\n";
      return 0;
    }
    if (vm.count("list-columns")) {
      list_columns();
      return 0;
    }
    po::notify(vm);
    options = to_options(vm, join_args(argc, argv));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "logger_node: %s (see --help)\n", e.what());
    return 2;
  }
  try {
    return helix::logger::run_node(options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "logger_node: %s\n", e.what());
    return 1;
  }
}
