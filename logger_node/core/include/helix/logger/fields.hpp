// The loggable fields of the wire types (idl/helix.idl): one entry per numeric field with its name, unit and
// accessor, written by hand from the IDL. Char arrays (messages) are not loggable: kst plots numbers only.
#pragma once

#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "helix.h"  // idlc-generated C structs (types only: this library makes no DDS call)

namespace helix::logger {

// The topics a log file can take its rows from.
enum class Topic { VehicleState, PilotControls, SimStatus };

// Canonical topic name as used in --file and log XML ("VehicleState", ...).
std::string_view topic_name(Topic topic);

// Topic called `name` (case-insensitive); throws std::invalid_argument listing the valid topic names.
Topic topic_or_throw(std::string_view name);

// One loggable field: `get` reads it from a sample of the field's topic (passed as a const void*), `set`
// writes a value read back from a CSV into one (helix-replay; integers and enums from their exact double).
struct Field {
  std::string_view name;
  std::string_view unit;
  double (*get)(const void* sample);
  void (*set)(void* sample, double value);
};

// Every field of a topic except sim_time_s (which is column 1 of every file): the complete record of a
// sample, as replayed by helix-replay.
std::vector<std::string> all_column_names(Topic topic);

// Every loggable field of a topic, in IDL order (sim_time_s included).
std::span<const Field> fields_of(Topic topic);

// The time field (sim_time_s) of a topic: always column 1 of every file.
const Field& time_field(Topic topic);

// The fields named `names` of `topic`, in the given order. A name that is not a field throws
// std::invalid_argument("unknown column 'x' for VehicleState; valid columns: ..."). "sim_time_s" (or
// "time") is skipped: it is always the first column already. An empty list or a repeated name throws.
std::vector<const Field*> resolve_columns(Topic topic, const std::vector<std::string>& names);

// Comma-separated list of the valid column names of a topic (for error messages and --help).
std::string valid_columns(Topic topic);

// A sample of any logged topic, tagged with its topic (trivially copyable: it travels through the ring).
struct AnySample {
  Topic topic;
  union {
    helix_VehicleState vehicle_state;
    helix_PilotControls pilot_controls;
    helix_SimStatus sim_status;
  };
  const void* data() const { return &vehicle_state; }
};

}  // namespace helix::logger
