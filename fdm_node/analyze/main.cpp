// helix-analyze: the offline half of Helix (paper §IV). Dispatches to one function per subcommand.
#include "commands.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <string_view>

namespace {

struct Command {
  const char* name;
  int (*run)(int, char**);
  const char* summary;
};

// The command table: one line per subcommand.
constexpr Command kCommands[] = {
    {"check", helix::analyze::run_check, "load a configuration, validate it, print the model"},
    {"trim", helix::analyze::run_trim, "trim in a steady helical turn (paper IV.A)"},
    {"sweep", helix::analyze::run_sweep, "trims over an airspeed range: CSV and PNG (Fig. 6)"},
    {"linearize", helix::analyze::run_linearize, "linear model A, B about a trim: JSON, M-file, CSV"},
    {"rootlocus", helix::analyze::run_rootlocus, "eigenvalues vs airspeed: PNG, CSV"},
    {"simulate", helix::analyze::run_simulate, "offline simulation from a trim with scripted inputs: CSV"},
    {"validate", helix::analyze::run_validate, "linear models against a reference set: tables, JSON, PNG"},
};

// Whatever went to standard output must have arrived (a full disk, /dev/full, a closed pipe): a command
// that printed its result into the void has failed.
int checked_stdout(const char* command, int rc) {
  errno = 0;
  std::cout.flush();
  if (std::fflush(stdout) == 0 && !std::ferror(stdout) && std::cout) return rc;
  // errno holds the reason only when this last flush failed (not an earlier buffered write).
  std::fprintf(stderr, "helix-analyze %s: standard output: write failed%s%s\n", command, errno != 0 ? ": " : "",
               errno != 0 ? std::strerror(errno) : "");
  return rc == 0 ? 1 : rc;
}

void print_usage(std::FILE* out) {
  std::fprintf(out, "usage: helix-analyze COMMAND [options]   (helix-analyze COMMAND --help)\n\ncommands:\n");
  for (const Command& c : kCommands) std::fprintf(out, "  %-10s %s\n", c.name, c.summary);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    print_usage(stderr);
    return 2;
  }
  const std::string_view name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    print_usage(stdout);
    return 0;
  }
  for (const Command& c : kCommands) {
    if (name == c.name) {
      try {
        return checked_stdout(c.name, c.run(argc - 1, argv + 1));
      } catch (const std::exception& e) {
        std::fprintf(stderr, "helix-analyze %s: error: %s\n", c.name, e.what());
        return 1;
      }
    }
  }
  std::fprintf(stderr, "helix-analyze: unknown command '%s'\n", argv[1]);
  print_usage(stderr);
  return 2;
}
