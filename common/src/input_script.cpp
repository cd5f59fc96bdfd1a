// Scripted inputs: the kind and key tables, the parser and the time functions (input_script.hpp).
#include "helix/common/input_script.hpp"

#include "helix/common/units.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace helix::script {
namespace {

// What a key's value may be.
enum class Sign { Any, NonNegative, Positive };

// One KEY of the grammar: its placeholder in input_help(), the kind of quantity (Dimensionless: a bare
// number), the sign rule and the field of Input it sets.
struct Key {
  std::string_view name;
  std::string_view placeholder;
  units::Kind unit;
  Sign sign;
  double Input::*field;
};

constexpr double kMaxAmplitude = 20.0;

constexpr std::array kKeys{
    Key{"amp", "A", units::Kind::Dimensionless, Sign::Any, &Input::amplitude},
    Key{"f0", "F0", units::Kind::Frequency, Sign::Positive, &Input::f0_hz},
    Key{"f1", "F1", units::Kind::Frequency, Sign::Positive, &Input::f1_hz},
    Key{"start", "T", units::Kind::Time, Sign::NonNegative, &Input::start_s},
    Key{"width", "W", units::Kind::Time, Sign::Positive, &Input::width_s},
    Key{"duration", "D", units::Kind::Time, Sign::Positive, &Input::duration_s},
    Key{"engine", "N", units::Kind::Dimensionless, Sign::Positive, &Input::engine},
};

// One KIND of the grammar: whether a CONTROL part follows it, and the keys it needs and accepts (in the
// order input_help() and the error messages list them; "" past the last).
struct KindRule {
  std::string_view name;
  InputKind kind;
  bool acts_on_control;
  std::array<std::string_view, 5> required;
  std::array<std::string_view, 2> optional;
};

constexpr std::array kKinds{
    KindRule{"step", InputKind::Step, true, {"amp", "start"}, {"width"}},
    KindRule{"ramp", InputKind::Ramp, true, {"amp", "start", "width"}, {}},
    KindRule{"doublet", InputKind::Doublet, true, {"amp", "start", "width"}, {}},
    KindRule{"3211", InputKind::Input3211, true, {"amp", "start", "width"}, {}},
    KindRule{"sweep", InputKind::Sweep, true, {"amp", "f0", "f1", "start", "duration"}, {}},
    KindRule{"engine_failure", InputKind::EngineFailure, false, {"start"}, {"engine"}},
    KindRule{"engine_restart", InputKind::EngineRestart, false, {"start"}, {"engine"}},
};

const Key* find_key(std::string_view name) {
  for (const Key& k : kKeys)
    if (k.name == name) return &k;
  return nullptr;
}

bool listed(const auto& names, std::string_view name) { return !name.empty() && std::ranges::count(names, name) > 0; }

// "amp, start, width (optional)".
std::string key_list(const KindRule& rule) {
  std::string s;
  for (auto k : rule.required)
    if (!k.empty()) s += (s.empty() ? "" : ", ") + std::string(k);
  for (auto k : rule.optional)
    if (!k.empty()) s += (s.empty() ? "" : ", ") + std::string(k) + " (optional)";
  return s;
}

// "step, doublet, 3211 or sweep".
std::string kind_list() {
  std::string s;
  for (std::size_t i = 0; i < kKinds.size(); ++i)
    s += (i == 0 ? "" : i + 1 == kKinds.size() ? " or " : ", ") + std::string(kKinds[i].name);
  return s;
}

std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> parts;
  for (std::size_t pos = 0;;) {
    const std::size_t next = s.find(sep, pos);
    parts.push_back(s.substr(pos, next - pos));
    if (next == std::string_view::npos) return parts;
    pos = next + 1;
  }
}

struct SpecError {
  std::string spec;
  [[noreturn]] void fail(std::string_view part, const std::string& message) const {
    throw std::invalid_argument("--input '" + spec + "': part '" + std::string(part) + "': " + message);
  }
};

const KindRule& parse_kind(std::string_view part, const SpecError& err) {
  for (const KindRule& rule : kKinds)
    if (rule.name == part) return rule;
  err.fail(part, "unknown input shape (expected " + kind_list() + ")");
}

// Sets the field of `key` from "value" (with units where the key has a dimension).
void set_key(Input& in, const Key& key, std::string_view part, std::string_view value, const SpecError& err) {
  const bool bare = key.unit == units::Kind::Dimensionless;
  const units::Parsed parsed = units::parse_quantity(value, {key.unit}, /*allow_bare=*/bare);
  if (!parsed.ok()) err.fail(part, parsed.error);
  if (!std::isfinite(parsed.si)) err.fail(part, "must be finite");
  if (key.sign == Sign::Positive && parsed.si <= 0.0) err.fail(part, std::string(key.name) + " must be positive");
  if (key.sign == Sign::NonNegative && parsed.si < 0.0) err.fail(part, std::string(key.name) + " must not be negative");
  // Pilot units: no configuration's control travels more than 20 (a range of -10 to 10, the reader's widest:
  // aircraft_config/src/limits.cpp), so a larger amplitude is a mistake (1e300 flew into a non-finite state).
  if (key.field == &Input::amplitude && std::abs(parsed.si) > kMaxAmplitude)
    err.fail(part, "amp is beyond the full travel of any control (|amp| <= 20 pilot units, the widest range -10 to 10)");
  in.*key.field = parsed.si;
}

}  // namespace

Input parse_input(std::string_view spec) {
  const SpecError err{std::string(spec)};
  const auto parts = split(spec, ':');
  if (parts.size() < 2)
    err.fail(spec, "expected SHAPE:CONTROL:key=value:... (e.g. step:collective:amp=0.05:start=1s) or "
                   "EVENT:key=value:... (e.g. engine_failure:start=20s)");
  const KindRule& rule = parse_kind(parts[0], err);
  Input in;
  in.kind = rule.kind;
  std::size_t first_key = 1;
  if (rule.acts_on_control) {
    in.control = parse_control(parts[1]);
    if (!in.control) err.fail(parts[1], "unknown control (expected one of " + control_names_list() + ")");
    first_key = 2;
  }
  // key=value parts, each once, only the keys of this kind.
  std::vector<std::string_view> seen;
  for (std::size_t i = first_key; i < parts.size(); ++i) {
    const std::size_t eq = parts[i].find('=');
    if (eq == std::string_view::npos) err.fail(parts[i], "expected key=value");
    const std::string_view name = parts[i].substr(0, eq);
    const Key* key = find_key(name);
    if (key == nullptr || !(listed(rule.required, name) || listed(rule.optional, name)))
      err.fail(parts[i], "unknown key " + std::string(name) + " for " + std::string(rule.name) + " (expected " + key_list(rule) + ")");
    if (listed(seen, name)) err.fail(parts[i], "key " + std::string(name) + " given twice");
    seen.push_back(name);
    set_key(in, *key, parts[i], parts[i].substr(eq + 1), err);
  }
  for (auto name : rule.required)
    if (!name.empty() && !listed(seen, name))
      err.fail(spec, "missing key " + std::string(name) + " (expected " + key_list(rule) + ")");
  if (in.engine != std::floor(in.engine)) err.fail(spec, "engine must be a whole number (1, 2, ...)");
  return in;
}

double evaluate(const Input& in, double t_s) {
  const double tau = t_s - in.start_s;
  if (tau < 0.0) return 0.0;
  const double w = in.width_s, a = in.amplitude;
  switch (in.kind) {
    // Step: A from start, for `width` or for ever.
    case InputKind::Step: return (w <= 0.0 || tau < w) ? a : 0.0;
    // Ramp: linearly from 0 to A over `width`, then held.
    case InputKind::Ramp: return tau < w ? a * tau / w : a;
    // Doublet: +A for w, -A for w.
    case InputKind::Doublet: return tau < w ? a : tau < 2.0 * w ? -a : 0.0;
    // 3-2-1-1: +A 3w, -A 2w, +A w, -A w.
    case InputKind::Input3211:
      return tau < 3.0 * w ? a : tau < 5.0 * w ? -a : tau < 6.0 * w ? a : tau < 7.0 * w ? -a : 0.0;
    // Linear sweep, phase 2 pi (f0 tau + (f1 - f0) tau^2 / (2 T)); instantaneous frequency f0 + (f1 - f0) tau / T.
    case InputKind::Sweep: {
      if (tau >= in.duration_s) return 0.0;
      const double phase = 2.0 * std::numbers::pi * (in.f0_hz * tau + (in.f1_hz - in.f0_hz) * tau * tau / (2.0 * in.duration_s));
      return a * std::sin(phase);
    }
    // Events act on no control (engine_running() gives their meaning).
    case InputKind::EngineFailure:
    case InputKind::EngineRestart: return 0.0;
  }
  return 0.0;
}

bool engine_running(const std::vector<Input>& inputs, int engine_index, double t_s) {
  bool running = true;
  double latest = -1.0;
  for (const Input& in : inputs) {
    if (in.kind != InputKind::EngineFailure && in.kind != InputKind::EngineRestart) continue;
    const bool names_it = in.engine == 0.0 || static_cast<int>(in.engine) == engine_index + 1;
    // The latest event at or before t wins; of two at the same time, the later one in the list.
    if (!names_it || in.start_s > t_s || in.start_s < latest) continue;
    latest = in.start_s;
    running = in.kind == InputKind::EngineRestart;
  }
  return running;
}

bool has_engine_events(const std::vector<Input>& inputs) {
  for (const Input& in : inputs)
    if (in.kind == InputKind::EngineFailure || in.kind == InputKind::EngineRestart) return true;
  return false;
}

Controls offsets(const std::vector<Input>& inputs, double t_s) {
  Controls sum;
  for (const Input& in : inputs)
    if (in.control) sum[*in.control] += evaluate(in, t_s);
  return sum;
}

namespace {
// How long an input changes after its start (a step without width: not at all after it).
double length_s(const Input& in) {
  switch (in.kind) {
    case InputKind::Step: return in.width_s;
    case InputKind::Ramp: return in.width_s;
    case InputKind::Doublet: return 2.0 * in.width_s;
    case InputKind::Input3211: return 7.0 * in.width_s;
    case InputKind::Sweep: return in.duration_s;
    case InputKind::EngineFailure:
    case InputKind::EngineRestart: return 0.0;
  }
  return 0.0;
}
}  // namespace

double end_s(const std::vector<Input>& inputs) {
  double end = 0.0;
  for (const Input& in : inputs) end = std::max(end, in.start_s + length_s(in));
  return end;
}

std::string input_help() {
  // (append rather than operator+: GCC 12 -Wrestrict false positive on literal + std::string)
  std::string help;
  for (const KindRule& rule : kKinds) {
    help.append(help.empty() ? "" : " | ").append(rule.name).append(rule.acts_on_control ? ":CONTROL" : "");
    for (auto name : rule.required)
      if (!name.empty()) help.append(":").append(name).append("=").append(find_key(name)->placeholder);
    for (auto name : rule.optional)
      if (!name.empty()) help.append("[:").append(name).append("=").append(find_key(name)->placeholder).append("]");
  }
  std::string controls = control_names_list();
  for (std::size_t pos; (pos = controls.find(", ")) != std::string::npos;) controls.replace(pos, 2, " | ");
  return help.append("; CONTROL = ").append(controls).append("; amp in pilot units, times and frequencies with a unit (1s, 0.1Hz)");
}

}  // namespace helix::script
