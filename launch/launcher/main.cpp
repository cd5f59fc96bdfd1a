// helix-launch FILE.launch.xml [name:=value ...] [--duration 60s] [--dry-run]: starts the nodes of a launch
// file and supervises them (launch/README.md).
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "helix/common/options.hpp"
#include "helix/common/units.hpp"
#include "launch_file.hpp"
#include "output.hpp"
#include "supervisor.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;
using namespace helix::launch;

namespace {

struct Options {
  std::string file;
  std::map<std::string, std::string> overrides;
  SupervisorOptions supervisor;
  bool dry_run = false;
};

// The repository root: two levels above bin/ (build/bin -> repo) when it looks like the repo, else the
// source directory this binary was configured from.
std::string find_repo(const std::string& bin_dir) {
  fs::path guess = fs::path(bin_dir).parent_path().parent_path();
  if (fs::exists(guess / "launch" / "launch.xsd")) return guess.string();
  return HELIX_SOURCE_DIR;
}

// Parses the command line; returns an exit code >= 0 when the program should stop (help, error).
int parse_command_line(int argc, char** argv, Options& options) {
  po::options_description visible("helix-launch FILE.launch.xml [name:=value ...] [options]\n"
                                  "Starts the nodes of a launch file, in file order, and supervises them.\nOptions");
  std::string duration = "0s", stop_timeout = "5s";
  visible.add_options()("help,h", "this help")
      ("dry-run", "print the resolved nodes (command lines, environment) and exit")
      ("duration", po::value(&duration)->default_value(duration),
       "end the session after this time, 1 ms to 1e6 s (0s: no limit)")
      ("stop-timeout", po::value(&stop_timeout)->default_value(stop_timeout),
       "per shutdown stage (SIGINT, wait, SIGTERM, wait, SIGKILL), 10 ms to 60 s");
  po::options_description hidden;
  hidden.add_options()("positional", po::value<std::vector<std::string>>()->default_value({}, ""), "");
  po::options_description all;
  all.add(visible).add(hidden);
  po::positional_options_description positional;
  positional.add("positional", -1);
  po::variables_map vm;
  po::store(po::command_line_parser(argc, argv).options(all).positional(positional).run(), vm);
  po::notify(vm);
  if (vm.count("help")) {
    std::cout << visible
              << "\nArguments of the launch file are given as name:=value. Ctrl-C (SIGINT) or SIGTERM stops the\n"
                 "nodes in reverse order. Exit code: 0 all nodes ended well, 1 a node failed, 2 bad command line or\n"
                 "launch file. Format and behaviour: launch/README.md.\n";
    return 0;
  }
  // The launch file and the name:=value overrides, in any order.
  for (const auto& word : vm["positional"].as<std::vector<std::string>>()) {
    size_t assign = word.find(":=");
    if (assign != std::string::npos) options.overrides[word.substr(0, assign)] = word.substr(assign + 2);
    else if (options.file.empty()) options.file = word;
    else throw std::invalid_argument("more than one launch file: " + options.file + " and " + word);
  }
  if (options.file.empty()) throw std::invalid_argument("no launch file given (helix-launch --help)");
  // Shutdown stages of 10 ms to 60 s each.
  constexpr helix::options::Range kStopTimeout{helix::units::Kind::Time, 0.01, 60.0};
  options.supervisor.duration_s = helix::options::quantity("duration", duration, helix::options::kRunDuration);
  options.supervisor.stop_timeout_s = helix::options::quantity("stop-timeout", stop_timeout, kStopTimeout);
  options.dry_run = vm.count("dry-run") > 0;
  return -1;
}

// CYCLONEDDS_URI: the loopback config of the repository unless the user chose one.
void set_dds_config(const std::string& repo) {
  const char* current = std::getenv("CYCLONEDDS_URI");
  if (current != nullptr && *current != '\0') {
    say("CYCLONEDDS_URI=" + std::string(current) + " (set by the user)");
    return;
  }
  fs::path config = fs::path(repo) / "config" / "cyclonedds-local.xml";
  if (!fs::exists(config)) {
    say("warning: " + config.string() + " does not exist; CYCLONEDDS_URI left unset (Cyclone defaults)");
    return;
  }
  std::string uri = "file://" + config.string();
  ::setenv("CYCLONEDDS_URI", uri.c_str(), 1);
  say("CYCLONEDDS_URI=" + uri);
}

// A word quoted for a shell when it needs it.
std::string shell_quote(const std::string& word) {
  if (!word.empty() && word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789"
                                              "_-+=/.,:@%") == std::string::npos)
    return word;
  std::string out = "'";
  for (char c : word) out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// --dry-run: one block per node.
void print_plan(const LaunchPlan& plan) {
  for (const auto& node : plan.nodes) {
    std::cout << "node " << node.name << " (" << node.origin << ")" << (node.required ? " required" : "")
              << (node.respawn ? " respawn max " + std::to_string(node.respawn_max) : "")
              << (node.console ? " console" : "") << "\n  command:";
    std::cout << " " << shell_quote(node.executable);
    for (size_t i = 1; i < node.argv.size(); ++i) std::cout << " " << shell_quote(node.argv[i]);
    std::cout << "\n";
    for (const auto& [name, value] : node.env) std::cout << "  env: " << name << "=" << value << "\n";
    if (node.start_delay_s > 0) std::cout << "  start_delay: " << node.start_delay_s << " s\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  try {
    int stop = parse_command_line(argc, argv, options);
    if (stop >= 0) return stop;
  } catch (const std::exception& e) {
    std::cerr << "helix-launch: " << e.what() << "\n";
    return 2;
  }
  LoadContext context;
  context.bin_dir = fs::canonical("/proc/self/exe").parent_path().string();
  context.repo_dir = find_repo(context.bin_dir);
  context.overrides = options.overrides;
  set_dds_config(context.repo_dir);
  // Every error of the file (and its includes) is reported before anything starts.
  LaunchPlan plan;
  Errors errors;
  if (!load_launch_file(options.file, context, plan, errors)) {
    for (const auto& error : errors) std::cerr << error << "\n";
    std::cerr << "helix-launch: " << errors.size() << " error(s) in " << options.file << ", nothing started\n";
    return 2;
  }
  if (options.dry_run) {
    print_plan(plan);
    return 0;
  }
  return run_plan(plan, options.supervisor);
}
