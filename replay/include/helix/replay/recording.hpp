// A recorded run read back for helix-replay: the logger's complete record (vehicle_state_full.csv,
// pilot_controls_full.csv, each with its .columns file) as the samples that were published, in sim-time
// order. The logger writes every value in the shortest form that reads back exactly (std::to_chars), so a
// sample read here is bit for bit the one the FDM or the pilot published. No DDS here.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "helix.h"

namespace helix::replay {

struct Recording {
  std::string run_dir;
  std::vector<helix_VehicleState> states;      // in file order (sim time non-decreasing)
  std::vector<helix_PilotControls> controls;   // in file order; may be empty (a session without a pilot)
  double frame_period_s = 0.0;                 // from the states' sim times (median step)
};

// Reads <run_dir>/vehicle_state_full.csv and, when present, pilot_controls_full.csv. Throws
// std::runtime_error "file:line: message" for a missing file, a column the record lacks, a row with the wrong
// number of values or a value that is not a finite, normal number (text::parse_real).
Recording read_recording(const std::string& run_dir);

// One published sample of the merged timeline: index into states (kind State) or controls.
struct Event {
  enum class Kind { State, Controls };
  Kind kind;
  std::size_t index;
  double sim_time_s;
};

// States and controls merged by sim time (a control first when both have the same time, as the pilot's
// sample precedes the frame that uses it).
std::vector<Event> timeline(const Recording& r);

// First event with sim time >= t (events.size() when none).
std::size_t seek(const std::vector<Event>& events, double t);

}  // namespace helix::replay
