// autopilot_node command line (Boost.Program_options; quantities with units via helix::units).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "helix/autopilot/controller.hpp"
#include "helix/common/input_script.hpp"

namespace helix::autopilot {

struct NodeOptions {
  std::string config;
  std::string inflow;
  std::string gains;
  std::string trim_csv;                  // trim points from `helix-analyze sweep` CSV instead of trimming here
  std::vector<double> sweep_airspeeds_mps;
  double sweep_altitude_m = 500.0;
  int fit_degree = 3;
  Targets targets;
  int ownership_strength = 10;
  int vehicle_id = 1;
  int source_id = 100;
  int domain = -1;
  double rate_hz = 50.0;
  double duration_s = 0.0;   // wall time; 0: until SIGINT/SIGTERM
  double simulate_s = 0.0;   // > 0: offline closed loop from the hover trim, no DDS
  bool engage_at_lift_off = false;   // --engage lift-off
  bool simulate_from_ground = false; // --simulate --start ground
  std::vector<script::Input> pilot_script;  // --pilot-input
};

// nullopt after --help; throws boost::program_options::error or std::invalid_argument naming the option.
std::optional<NodeOptions> parse_options(int argc, char** argv);

}  // namespace helix::autopilot
