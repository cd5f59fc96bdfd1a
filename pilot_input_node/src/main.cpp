// pilot_input_node: joystick, keyboard, scripted or trim-hold pilot controls published over DDS.
#include <cstdio>
#include <iostream>
#include <optional>

#include "helix/dds/dds.hpp"
#include "node.hpp"

int main(int argc, char** argv) {
  // A line at a time: the launcher and a log file see each event when it happens, not at exit.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  // Before any participant or thread: SIGINT/SIGTERM go to the shutdown guard only.
  helix::dds::ShutdownSignal::block_signals();
  // A bad command line is one line and exit 2; a failure while running is exit 1.
  std::optional<helix::pilot::NodeOptions> options;
  try {
    options = helix::pilot::parse_options(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "pilot_input_node: " << e.what() << " (see --help)\n";
    return 2;
  }
  if (!options) return 0;
  try {
    return helix::pilot::run_node(*options);
  } catch (const std::exception& e) {
    std::cerr << "pilot_input_node: " << e.what() << "\n";
    return 1;
  }
}
