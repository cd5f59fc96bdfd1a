// Reading a recorded run back (recording.hpp).
#include "helix/replay/recording.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <sys/stat.h>

#include "helix/common/text.hpp"
#include "helix/logger/fields.hpp"

namespace helix::replay {
namespace {

using logger::Field;
using logger::Topic;

[[noreturn]] void fail(const std::string& where, const std::string& what) { throw std::runtime_error(where + ": " + what); }

bool exists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

// The fields of the CSV's columns, from FILE.columns ("N name [unit]" per line, column 1 = sim_time_s).
std::vector<const Field*> read_columns(const std::string& csv, Topic topic) {
  const std::string path = csv + ".columns";
  std::ifstream in(path);
  if (!in) fail(path, std::string("cannot read: ") + std::strerror(errno));
  std::vector<const Field*> fields;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    std::istringstream words(line);
    int number = 0;
    std::string name;
    if (!(words >> number >> name) || number != n) fail(path + ":" + std::to_string(n), "expected '" + std::to_string(n) + " name [unit]'");
    const Field* f = nullptr;
    for (const Field& candidate : logger::fields_of(topic))
      if (candidate.name == name) f = &candidate;
    if (f == nullptr) fail(path + ":" + std::to_string(n), "'" + name + "' is not a field of " + std::string(logger::topic_name(topic)));
    fields.push_back(f);
  }
  // Every field of the topic must be there, or the replayed sample would not be the one published.
  for (const Field& f : logger::fields_of(topic))
    if (std::find(fields.begin(), fields.end(), &f) == fields.end())
      fail(path, "column '" + std::string(f.name) + "' is missing: this is not a complete record (the logger's default "
                 "set writes one)");
  return fields;
}

// Every row of `csv` as a sample of T (fields set from their columns).
template <class T>
std::vector<T> read_rows(const std::string& csv, Topic topic) {
  const std::vector<const Field*> fields = read_columns(csv, topic);
  std::ifstream in(csv);
  if (!in) fail(csv, std::string("cannot read: ") + std::strerror(errno));
  std::vector<T> rows;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.empty() || line[0] == '#') continue;  // a --header line
    T sample{};
    // Comma-separated values, each finite and normal (text::parse_real: no NaN, infinity or denormal is
    // published from a file).
    std::size_t start = 0;
    for (std::size_t c = 0; c < fields.size(); ++c) {
      const std::size_t comma = line.find(',', start);
      if (comma == std::string::npos && c + 1 < fields.size())
        fail(csv + ":" + std::to_string(n), "expected " + std::to_string(fields.size()) + " values, found " + std::to_string(c + 1));
      const std::string_view value = std::string_view(line).substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      const text::Number v = text::parse_real(value);
      if (!v.ok()) fail(csv + ":" + std::to_string(n), "column " + std::to_string(c + 1) + " (" + std::string(fields[c]->name) + "): " + v.error);
      fields[c]->set(&sample, v.value);
      start = comma == std::string::npos ? line.size() + 1 : comma + 1;
    }
    if (start <= line.size()) fail(csv + ":" + std::to_string(n), "more than " + std::to_string(fields.size()) + " values");
    rows.push_back(sample);
  }
  return rows;
}

}  // namespace

Recording read_recording(const std::string& run_dir) {
  Recording r;
  r.run_dir = run_dir;
  const std::string states = run_dir + "/vehicle_state_full.csv";
  if (!exists(states)) fail(states, "not found (helix-replay replays a run directory of the logger's default set)");
  r.states = read_rows<helix_VehicleState>(states, Topic::VehicleState);
  if (r.states.empty()) fail(states, "no samples");
  const std::string controls = run_dir + "/pilot_controls_full.csv";
  if (exists(controls)) r.controls = read_rows<helix_PilotControls>(controls, Topic::PilotControls);
  // Frame period: the median of the sim-time steps between consecutive frames.
  std::vector<double> steps;
  for (std::size_t i = 1; i < r.states.size(); ++i)
    if (r.states[i].frame == r.states[i - 1].frame + 1) steps.push_back(r.states[i].sim_time_s - r.states[i - 1].sim_time_s);
  if (steps.empty()) fail(states, "fewer than two consecutive frames: no frame period");
  std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2), steps.end());
  r.frame_period_s = steps[steps.size() / 2];
  if (!(r.frame_period_s > 0.0)) fail(states, "sim time does not advance between frames");
  return r;
}

std::vector<Event> timeline(const Recording& r) {
  std::vector<Event> events;
  events.reserve(r.states.size() + r.controls.size());
  for (std::size_t i = 0; i < r.controls.size(); ++i) events.push_back({Event::Kind::Controls, i, r.controls[i].sim_time_s});
  for (std::size_t i = 0; i < r.states.size(); ++i) events.push_back({Event::Kind::State, i, r.states[i].sim_time_s});
  std::stable_sort(events.begin(), events.end(), [](const Event& a, const Event& b) { return a.sim_time_s < b.sim_time_s; });
  return events;
}

std::size_t seek(const std::vector<Event>& events, double t) {
  const auto it = std::lower_bound(events.begin(), events.end(), t, [](const Event& e, double v) { return e.sim_time_s < v; });
  return static_cast<std::size_t>(it - events.begin());
}

}  // namespace helix::replay
