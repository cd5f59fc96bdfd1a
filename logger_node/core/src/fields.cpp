// Field tables of VehicleState, PilotControls and SimStatus, written by hand from idl/helix.idl (one entry
// per numeric field, IDL order). Units follow the field-name suffixes of the IDL; "pilot" = pilot units of
// the config's <metrics> ranges; "-" = dimensionless or a count.
#include "helix/logger/fields.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <type_traits>

namespace helix::logger {
namespace {

// A value read back as a double into a field of type F: integers, booleans and enums from the exact
// double the CSV holds (the logger writes every value in the shortest form that reads back exactly).
template <class F>
F from_double(double v) {
  if constexpr (std::is_enum_v<F>) return static_cast<F>(static_cast<long long>(v));
  else if constexpr (std::is_same_v<F, bool>) return v != 0.0;
  else return static_cast<F>(v);
}

// One table entry: the field `f` of wire type `T`, read as a double and written from one.
#define HELIX_FIELD(T, f, unit)                                                                       \
  Field {                                                                                             \
    #f, unit, [](const void* s) { return static_cast<double>(static_cast<const T*>(s)->f); },         \
        [](void* s, double v) { static_cast<T*>(s)->f = from_double<decltype(T::f)>(v); }             \
  }

#define VS(f, unit) HELIX_FIELD(helix_VehicleState, f, unit)
constexpr std::array kVehicleState{
    VS(vehicle_id, "-"),      VS(frame, "-"),        VS(sim_time_s, "s"),        VS(x_n_m, "m"),
    VS(y_e_m, "m"),           VS(z_d_m, "m"),        VS(phi_rad, "rad"),         VS(theta_rad, "rad"),
    VS(psi_rad, "rad"),       VS(u_mps, "m/s"),      VS(v_mps, "m/s"),           VS(w_mps, "m/s"),
    VS(p_radps, "rad/s"),     VS(q_radps, "rad/s"),  VS(r_radps, "rad/s"),       VS(ax_mps2, "m/s^2"),
    VS(ay_mps2, "m/s^2"),     VS(az_mps2, "m/s^2"),  VS(airspeed_mps, "m/s"),    VS(altitude_m, "m"),
    VS(beta_0_rad, "rad"),    VS(beta_1c_rad, "rad"), VS(beta_1s_rad, "rad"),    VS(lambda_0, "-"),
    VS(lambda_1c, "-"),       VS(lambda_1s, "-"),    VS(lambda_0_tail, "-"),     VS(collective, "pilot"),
    VS(lateral_cyclic, "pilot"), VS(longitudinal_cyclic, "pilot"), VS(pedal, "pilot"), VS(thrust_n, "N"),
    VS(torque_nm, "N*m"),     VS(power_w, "W"),      VS(height_agl_m, "m"),      VS(rotor_speed_radps, "rad/s"),
};
#undef VS

#define PC(f, unit) HELIX_FIELD(helix_PilotControls, f, unit)
constexpr std::array kPilotControls{
    PC(vehicle_id, "-"), PC(source_id, "-"),         PC(sample, "-"),             PC(sim_time_s, "s"),
    PC(collective, "pilot"), PC(lateral_cyclic, "pilot"), PC(longitudinal_cyclic, "pilot"), PC(pedal, "pilot"),
};
#undef PC

#define SS(f, unit) HELIX_FIELD(helix_SimStatus, f, unit)
constexpr std::array kSimStatus{
    SS(vehicle_id, "-"),     SS(state, "-"),          SS(last_request_id, "-"), SS(sim_time_s, "s"),
    SS(frame, "-"),          SS(overruns, "-"),       SS(skipped_sim_time_s, "s"), SS(compute_p50_s, "s"),
    SS(compute_p99_s, "s"),  SS(compute_max_s, "s"),  SS(wake_p50_s, "s"),      SS(wake_p99_s, "s"),
    SS(wake_max_s, "s"),     SS(pilot_alive, "-"),    SS(controlling_source_id, "-"),
    SS(inputs.rejected_pilot_controls, "-"), SS(inputs.rejected_trim_commands, "-"),
    SS(inputs.rejected_sim_controls, "-"),   SS(inputs.coalesced_trim_commands, "-"),
    SS(inputs.foreign_state_samples, "-"),   SS(inputs.withheld_states, "-"),
    SS(inputs.command_max_s, "s"),           SS(inputs.trim_in_progress, "-"),
    SS(snapshots.saved, "-"),                SS(snapshots.last_restored, "-"),
    SS(snapshots.failed, "-"),
};
#undef SS
#undef HELIX_FIELD

constexpr std::array kTopics{Topic::VehicleState, Topic::PilotControls, Topic::SimStatus};

// Case-insensitive equality of two names.
bool same_name(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

// The field called `name` in `fields`, or nullptr.
const Field* find_field(std::span<const Field> fields, std::string_view name) {
  for (const Field& f : fields)
    if (f.name == name) return &f;
  return nullptr;
}

}  // namespace

std::string_view topic_name(Topic topic) {
  switch (topic) {
    case Topic::VehicleState: return "VehicleState";
    case Topic::PilotControls: return "PilotControls";
    case Topic::SimStatus: return "SimStatus";
  }
  return "?";
}

Topic topic_or_throw(std::string_view name) {
  for (Topic t : kTopics)
    if (same_name(name, topic_name(t))) return t;
  throw std::invalid_argument("unknown topic '" + std::string(name) +
                              "'; valid topics: VehicleState, PilotControls, SimStatus");
}

std::span<const Field> fields_of(Topic topic) {
  switch (topic) {
    case Topic::VehicleState: return kVehicleState;
    case Topic::PilotControls: return kPilotControls;
    case Topic::SimStatus: return kSimStatus;
  }
  return {};
}

std::vector<std::string> all_column_names(Topic topic) {
  std::vector<std::string> names;
  for (const Field& f : fields_of(topic))
    if (f.name != "sim_time_s") names.emplace_back(f.name);
  return names;
}

const Field& time_field(Topic topic) { return *find_field(fields_of(topic), "sim_time_s"); }

std::string valid_columns(Topic topic) {
  std::string out;
  for (const Field& f : fields_of(topic)) {
    if (!out.empty()) out += ", ";
    out += f.name;
  }
  return out;
}

std::vector<const Field*> resolve_columns(Topic topic, const std::vector<std::string>& names) {
  std::vector<const Field*> columns;
  for (const std::string& name : names) {
    // The time column is implicit: accept it in the list without repeating it.
    if (name == "sim_time_s" || name == "time") continue;
    const Field* field = find_field(fields_of(topic), name);
    if (field == nullptr)
      throw std::invalid_argument("unknown column '" + name + "' for " + std::string(topic_name(topic)) +
                                  "; valid columns: " + valid_columns(topic));
    if (std::find(columns.begin(), columns.end(), field) != columns.end())
      throw std::invalid_argument("column '" + name + "' listed twice");
    columns.push_back(field);
  }
  if (columns.empty()) throw std::invalid_argument("no columns besides time; valid columns: " + valid_columns(topic));
  return columns;
}

}  // namespace helix::logger
