// Command line of fdm_node. Quantities take units ("100Hz", "2ms", "60kt", "3deg", "500m").
#pragma once

#include "helix/analysis/flight_condition.hpp"
#include "helix/model/integrator.hpp"
#include "helix/sdk/qos.hpp"

#include <optional>
#include <string>

namespace helix::node {

struct NodeOptions {
  std::string config;
  std::string inflow;                 // "" = inflow_models.xml next to the config
  double rate_hz = 100.0;
  double integration_step_s = model::kDefaultStep_s;
  bool auto_step = true;              // --integration-step auto (the step is chosen for the model: sim_core.hpp)
  bool sched_fifo = false;
  int priority = 80;
  int cpu = -1;
  bool lock_memory = false;
  int vehicle_id = 1;
  int domain = -1;                    // -1: Cyclone's default domain
  analysis::FlightCondition trim;     // start condition
  bool start_advancing = true;        // --start advance|hold (air), ground (advancing)
  bool start_on_ground = false;       // --start ground: at rest on the gear at the pad
  double ground_elevation_m = 0.0;    // flat terrain
  double pad_north_m = 0.0, pad_east_m = 0.0, pad_heading_rad = 0.0;
  double realtime_factor = 1.0;       // 0: as fast as possible
  double duration_s = 0.0;            // 0: until SIGINT/SIGTERM
  std::string stats_csv;
  double status_interval_s = sdk::kSimStatusInterval_s;
  std::string snapshot_dir;           // where SimControl snapshots go ("" = refused)
  std::string initial_snapshot;       // start from this snapshot instead of the start trim's state
  int steps_per_frame = 5;            // derived: frame period / integration step
};

// Parses argv. Returns nothing and sets exit_code (0 for --help, 2 for bad usage, with the message
// printed) when the program should stop.
std::optional<NodeOptions> parse_node_options(int argc, char** argv, int& exit_code);

}  // namespace helix::node
