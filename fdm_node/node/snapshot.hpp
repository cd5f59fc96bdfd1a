// Snapshots of the simulation (DUECA's DUSIME snapshots): the complete model state, every entry of the flat
// state vector by name (analysis/state_names.hpp, derived from the model's StateLayout, so every state a
// model has is in it: body, flapping, inflow, gear, drive train), the controls in effect, the aircraft's
// systems as commanded (each engine running or failed and its throttle, the governor, the wheel brake: inputs,
// not states, so a snapshot after an engine failure restores a failed engine), the frame counter and sim time. Written as JSON (numbers with 17 significant digits: a restored state is
// bit for bit the saved one). No DDS here.
#pragma once

#include "helix/model/model.hpp"

#include <cstdint>
#include <string>

namespace helix::node {

struct Snapshot {
  std::uint64_t frame = 0;
  double sim_time_s = 0.0;
  double frame_period_s = 0.0;
  model::StateVector x;
  model::PilotControls controls;
  model::Inputs systems;  // engines, governor, brake (its pilot controls unused: `controls` holds them)
};

// The JSON text of a snapshot of `model` (config: the configuration file, for the reader's information).
std::string snapshot_json(const model::Model& model, const Snapshot& s, const std::string& config, int vehicle_id);

// Parses a snapshot for `model`. Throws std::runtime_error "<source>: <what>" when the text is not a
// snapshot, a value is missing or not finite, its state names differ from the model's (another
// configuration or layout: the first differing entry is named), or its engines are not the model's.
Snapshot parse_snapshot(const model::Model& model, const std::string& text, const std::string& source);

// Reads and parses a snapshot file (errors as parse_snapshot, or "<path>: <reason>" for a file that is
// missing, unreadable, not a regular file or larger than io::kMaxInputFileBytes).
Snapshot read_snapshot(const model::Model& model, const std::string& path);

// Writes `text` to `path` whole and synced to the disk (io::write_whole_file: a staging file renamed over
// it); throws std::runtime_error "--snapshot-dir: <path>: <reason>".
void write_snapshot_file(const std::string& path, const std::string& text);

// "<dir>/NNN.json" (three digits at least).
std::string snapshot_path(const std::string& dir, unsigned number);

}  // namespace helix::node
