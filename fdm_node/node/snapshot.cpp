// Snapshot JSON (snapshot.hpp).
#include "snapshot.hpp"

#include "helix/analysis/state_names.hpp"
#include "helix/common/input_file.hpp"
#include "helix/common/output_file.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace helix::node {
namespace {

using nlohmann::json;

// Format 2 adds the systems (engines, governor, brake); a format-1 file has none and is refused.
constexpr const char* kFormat = "helix-snapshot 2";

json controls_json(const model::PilotControls& c) {
  return {{"collective", c.collective}, {"lateral_cyclic", c.lateral_cyclic},
          {"longitudinal_cyclic", c.longitudinal_cyclic}, {"pedal", c.pedal}};
}

json systems_json(const model::Model& model, const model::Inputs& u) {
  json engines = json::array();
  for (std::size_t k = 0; k < model.params.engines.size(); ++k)
    engines.push_back({{"name", model.params.engines[k].name}, {"running", u.engines[k].running}, {"throttle", u.engines[k].throttle}});
  return {{"engines", engines}, {"governor_on", u.governor_on}, {"brake", u.brake}};
}

[[noreturn]] void fail(const std::string& source, const std::string& what) {
  throw std::runtime_error(source + ": " + what);
}

// A finite number at `key` of `object` (`where` names the object in messages).
double number_at(const json& object, const char* key, const std::string& where, const std::string& source) {
  const auto it = object.find(key);
  if (it == object.end() || !it->is_number()) fail(source, where + key + ": missing or not a number");
  const double v = it->get<double>();
  if (!std::isfinite(v)) fail(source, where + key + ": not finite");
  return v;
}

// A boolean at `key` of `object`.
bool bool_at(const json& object, const char* key, const std::string& where, const std::string& source) {
  const auto it = object.find(key);
  if (it == object.end() || !it->is_boolean()) fail(source, where + key + ": missing or not true/false");
  return it->get<bool>();
}

// The systems of a snapshot, one engine entry per engine of the model, by name.
model::Inputs parse_systems(const model::Model& model, const json& doc, const std::string& source) {
  const auto systems = doc.find("systems");
  if (systems == doc.end() || !systems->is_object()) fail(source, "systems: missing");
  model::Inputs u;
  const auto engines = systems->find("engines");
  if (engines == systems->end() || !engines->is_array()) fail(source, "systems/engines: missing");
  if (engines->size() != model.params.engines.size())
    fail(source, "systems/engines has " + std::to_string(engines->size()) + " entries, this model " +
                     std::to_string(model.params.engines.size()) + " engines (a snapshot of another configuration?)");
  for (std::size_t k = 0; k < engines->size(); ++k) {
    const json& e = (*engines)[k];
    const std::string where = "systems/engines[" + std::to_string(k) + "]/";
    if (!e.is_object()) fail(source, where + ": not an object");
    if (e.value("name", std::string()) != model.params.engines[k].name)
      fail(source, where + "name: '" + e.value("name", std::string()) + "' where this model has '" +
                       model.params.engines[k].name + "'");
    u.engines[k].running = bool_at(e, "running", where, source);
    u.engines[k].throttle = number_at(e, "throttle", where, source);
    if (!(u.engines[k].throttle >= 0.0 && u.engines[k].throttle <= 1.0)) fail(source, where + "throttle: outside [0, 1]");
  }
  u.governor_on = bool_at(*systems, "governor_on", "systems/", source);
  u.brake = number_at(*systems, "brake", "systems/", source);
  if (!(u.brake >= 0.0 && u.brake <= 1.0)) fail(source, "systems/brake: outside [0, 1]");
  return u;
}

}  // namespace

std::string snapshot_json(const model::Model& model, const Snapshot& s, const std::string& config, int vehicle_id) {
  const std::vector<analysis::StateEntry> names = analysis::state_entries(model);
  json state = json::array();
  for (int i = 0; i < model.layout.size; ++i) {
    const analysis::StateEntry& e = names[static_cast<std::size_t>(i)];
    state.push_back({{"name", e.name}, {"unit", e.unit}, {"value", s.x[i]}});
  }
  json doc = {{"format", kFormat},
              {"config", config},
              {"vehicle_id", vehicle_id},
              {"frame", s.frame},
              {"sim_time_s", s.sim_time_s},
              {"frame_period_s", s.frame_period_s},
              {"controls", controls_json(s.controls)},
              {"systems", systems_json(model, s.systems)},
              {"state", state}};
  // nlohmann writes doubles with max_digits10 (17) significant digits: they read back exactly.
  return doc.dump(1) + "\n";
}

Snapshot parse_snapshot(const model::Model& model, const std::string& text, const std::string& source) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    fail(source, std::string("not JSON: ") + e.what());
  }
  if (!doc.is_object() || doc.value("format", std::string()) != kFormat)
    fail(source, std::string("not a snapshot (\"format\" is not \"") + kFormat + "\")");
  Snapshot s;
  const auto frame = doc.find("frame");
  if (frame == doc.end() || !frame->is_number_unsigned()) fail(source, "frame: missing or not a whole number");
  s.frame = frame->get<std::uint64_t>();
  s.sim_time_s = number_at(doc, "sim_time_s", "", source);
  s.frame_period_s = number_at(doc, "frame_period_s", "", source);
  const auto controls = doc.find("controls");
  if (controls == doc.end() || !controls->is_object()) fail(source, "controls: missing");
  s.controls.collective = number_at(*controls, "collective", "controls/", source);
  s.controls.lateral_cyclic = number_at(*controls, "lateral_cyclic", "controls/", source);
  s.controls.longitudinal_cyclic = number_at(*controls, "longitudinal_cyclic", "controls/", source);
  s.controls.pedal = number_at(*controls, "pedal", "controls/", source);
  s.systems = parse_systems(model, doc, source);
  s.systems.pilot = s.controls;
  // The state, entry by entry, against the model's own names: a snapshot of another layout is refused.
  const auto state = doc.find("state");
  if (state == doc.end() || !state->is_array()) fail(source, "state: missing");
  const std::vector<analysis::StateEntry> names = analysis::state_entries(model);
  if (static_cast<int>(state->size()) != model.layout.size)
    fail(source, "state has " + std::to_string(state->size()) + " entries, this model " +
                     std::to_string(model.layout.size) + " (a snapshot of another configuration?)");
  s.x = model::StateVector::Zero(model.layout.size);
  for (int i = 0; i < model.layout.size; ++i) {
    const json& entry = (*state)[static_cast<std::size_t>(i)];
    const std::string where = "state[" + std::to_string(i) + "]/";
    if (!entry.is_object()) fail(source, where + ": not an object");
    const std::string name = entry.value("name", std::string());
    const std::string& expected = names[static_cast<std::size_t>(i)].name;
    if (name != expected)
      fail(source, where + "name: '" + name + "' where this model has '" + expected +
                       "' (a snapshot of another configuration?)");
    s.x[i] = number_at(entry, "value", where, source);
  }
  return s;
}

Snapshot read_snapshot(const model::Model& model, const std::string& path) {
  std::string text;
  if (const std::string problem = io::read_input_file(path, text); !problem.empty()) fail(path, problem);
  return parse_snapshot(model, text, path);
}

void write_snapshot_file(const std::string& path, const std::string& text) {
  std::string error;
  if (!io::write_whole_file("--snapshot-dir", path, text, error, true)) throw std::runtime_error(error);
}

std::string snapshot_path(const std::string& dir, unsigned number) {
  char name[32];
  std::snprintf(name, sizeof name, "%03u.json", number);
  return dir + "/" + name;
}

}  // namespace helix::node
