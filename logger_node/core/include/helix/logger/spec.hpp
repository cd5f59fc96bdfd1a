// What to log: one FileSpec per CSV file (name, topic, columns), from --file options, a log XML file or the
// default set of the paper (pilot_ctrls.csv and states.csv).
#pragma once

#include <string>
#include <vector>

#include "helix/logger/fields.hpp"

namespace helix::logger {

struct FileSpec {
  std::string name;                     // file name inside the run directory ("states.csv")
  Topic topic = Topic::VehicleState;    // where its rows come from (one row per sample)
  std::vector<const Field*> columns;    // after the time column (sim_time_s), which is always column 1
  bool strip_chart = true;              // a kst2 session file (<name>.kst) is written beside it
};

// Parses "NAME:topic:col,col,..." (a --file value). Throws std::invalid_argument with a message that says
// what is wrong (missing part, bad file name, unknown topic, unknown column with the valid names).
FileSpec parse_file_spec(const std::string& text);

// The default set: the paper's pilot_ctrls.csv (time + the four controls, PilotControls) and states.csv
// (time + u v w p q r, phi theta psi, x y z, flapping and inflow states, power, airspeed, altitude, height
// above ground; VehicleState); sim_status.csv (every SimStatus field: frame statistics, state, input and
// snapshot counters); and the complete record that helix-replay republishes, vehicle_state_full.csv and
// pilot_controls_full.csv (every field of every sample, no strip chart).
std::vector<FileSpec> default_specs();

// Reads a log XML file:
//   <log>
//     <file name="states.csv" topic="VehicleState">
//       <column name="u_mps"/> <column name="q_radps"/>
//     </file>
//   </log>
// All errors are collected and thrown together as std::invalid_argument, one "path:line: element: message"
// per line.
std::vector<FileSpec> load_log_xml(const std::string& path);

// Throws std::invalid_argument if two specs share a file name or a name is not a plain file name.
void check_specs(const std::vector<FileSpec>& specs);

// Validates a file name: non-empty, no '/', not "." or ".."; returns an error message or "".
std::string file_name_error(const std::string& name);

}  // namespace helix::logger
