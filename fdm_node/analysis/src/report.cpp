// JSON and CSV outputs of the analyses (report.hpp).
#include "helix/analysis/report.hpp"

#include "helix/common/units.hpp"

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

namespace helix::analysis {
namespace {

using nlohmann::json;
const double kDeg = units::in_unit(1.0, "deg");  // deg per rad

json rotors_json(const model::Model& m, const TrimResult& t) {
  json out = json::array();
  for (int k = 0; k < m.layout.rotor_count; ++k) {
    const auto& sl = m.layout.rotors[static_cast<size_t>(k)];
    const model::RotorOutput& o = t.outputs.rotors[static_cast<size_t>(k)];
    const Eigen::Vector3d beta = trim_flap(m, t, k);
    out.push_back({{"name", m.params.rotors[static_cast<size_t>(k)].name},
                   {"theta_0_deg", o.theta_rad[0] * kDeg}, {"theta_1c_deg", o.theta_rad[1] * kDeg},
                   {"theta_1s_deg", o.theta_rad[2] * kDeg}, {"beta_0_deg", beta[0] * kDeg},
                   {"beta_1c_deg", beta[1] * kDeg}, {"beta_1s_deg", beta[2] * kDeg},
                   {"lambda_0", sl.inflow_count ? t.x[sl.inflow] : 0.0}, {"thrust_N", o.thrust_N},
                   {"torque_Nm", o.torque_Nm}, {"power_kW", o.power_W / 1e3}});
  }
  return out;
}

json tail_rotors_json(const model::Model& m, const TrimResult& t) {
  json out = json::array();
  for (int k = 0; k < m.layout.tail_rotor_count; ++k) {
    const model::TailRotorOutput& o = t.outputs.tail_rotors[static_cast<size_t>(k)];
    out.push_back({{"name", m.params.tail_rotors[static_cast<size_t>(k)].name},
                   {"theta_0_deg", o.theta_0_rad * kDeg}, {"lambda_0", t.x[m.layout.tail_inflow[static_cast<size_t>(k)]]},
                   {"thrust_N", o.thrust_N}, {"power_kW", o.power_W / 1e3}});
  }
  return out;
}

json vec3_json(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

json harmonics_json(const Harmonics3& h) {
  json cos = json::array(), sin = json::array();
  for (size_t i = 0; i < h.cos.size(); ++i) cos.push_back(vec3_json(h.cos[i])), sin.push_back(vec3_json(h.sin[i]));
  return {{"mean", vec3_json(h.mean)}, {"cos", cos}, {"sin", sin}};
}

// The periodic trim of individual blades: azimuth step, convergence, and per rotor the hub loads' mean and
// harmonics 1 .. H (cos[h-1], sin[h-1]; body axes x y z) and blade 0's flap coefficients.
json periodic_json(const model::Model& m, const PeriodicTrim& p) {
  json rotors = json::array();
  for (size_t k = 0; k < p.rotors.size(); ++k) {
    const PeriodicRotor& r = p.rotors[k];
    json jr = {{"name", m.params.rotors[k].name}, {"blades", r.blades},
               {"hub_force_N", harmonics_json(r.hub_force_B)}, {"hub_moment_Nm", harmonics_json(r.hub_moment_B)},
               {"blade0_flap_deg", {{"beta_0", r.blade0_flap[0] * kDeg}, {"beta_1c", r.blade0_flap[1] * kDeg},
                                    {"beta_1s", r.blade0_flap[2] * kDeg}, {"beta_2c", r.blade0_flap_2[0] * kDeg},
                                    {"beta_2s", r.blade0_flap_2[1] * kDeg}}}};
    if (r.blades > 0 && static_cast<int>(r.hub_force_B.cos.size()) >= r.blades) {
      const size_t n = static_cast<size_t>(r.blades - 1);
      jr["n_per_rev"] = {{"harmonic", r.blades},
                         {"hub_force_cos_N", vec3_json(r.hub_force_B.cos[n])}, {"hub_force_sin_N", vec3_json(r.hub_force_B.sin[n])},
                         {"hub_moment_cos_Nm", vec3_json(r.hub_moment_B.cos[n])}, {"hub_moment_sin_Nm", vec3_json(r.hub_moment_B.sin[n])}};
    }
    rotors.push_back(jr);
  }
  return {{"azimuth_step_deg", p.azimuth_step_rad * kDeg}, {"steps_per_revolution", p.steps_per_revolution},
          {"harmonics", p.harmonics}, {"periodicity", p.periodicity}, {"revolutions", p.revolutions},
          {"first_revolution_changes", p.first_revolution_changes}, {"revolution_changes", p.revolution_changes},
          {"rotors", rotors},
          {"axes", "body axes x y z; harmonics cos[h-1], sin[h-1] of h/rev over the rotor azimuth Psi of blade 0"}};
}

json matrix_json(const MatX& M) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index j = 0; j < M.cols(); ++j) row.push_back(M(i, j));
    rows.push_back(row);
  }
  return rows;
}

json eigen_json(const Eigen::VectorXcd& ev) {
  json out = json::array();
  for (Eigen::Index i = 0; i < ev.size(); ++i) out.push_back({ev[i].real(), ev[i].imag()});
  return out;
}

}  // namespace

json trim_to_json(const model::Model& m, const TrimResult& t) {
  const FlightCondition& c = t.condition;
  json j;
  j["converged"] = t.converged;
  j["iterations"] = t.iterations;
  j["residual_norm"] = t.residual_norm;
  j["rotor_residual"] = t.rotor_residual;
  j["message"] = t.message;
  j["free_variables"] = t.free_variables;
  j["condition"] = {{"airspeed_mps", c.airspeed_mps}, {"flight_path_angle_deg", c.flight_path_angle_rad * kDeg},
                    {"altitude_m", c.altitude_m},
                    {"turn_radius_m", std::isfinite(c.turn_radius_m) ? json(c.turn_radius_m) : json("inf")},
                    {"turn", c.turn == TurnDirection::Clockwise ? "cw" : "ccw"},
                    {"track_angle_deg", c.track_angle_rad * kDeg}, {"turn_rate_radps", turn_rate_rad_s(c)}};
  j["state"] = {{"u_mps", t.x[7]},      {"v_mps", t.x[8]},      {"w_mps", t.x[9]},
                {"p_radps", t.x[10]},   {"q_radps", t.x[11]},   {"r_radps", t.x[12]},
                {"phi_deg", t.phi_rad * kDeg}, {"theta_deg", t.theta_rad * kDeg}};
  j["controls"] = {{"collective", t.u.pilot.collective}, {"lateral_cyclic", t.u.pilot.lateral_cyclic},
                   {"longitudinal_cyclic", t.u.pilot.longitudinal_cyclic}, {"pedal", t.u.pilot.pedal}};
  j["rotors"] = rotors_json(m, t);
  j["tail_rotors"] = tail_rotors_json(m, t);
  j["power_kW"] = t.outputs.power_W / 1e3;
  j["shaft_power_kW"] = t.outputs.shaft_power_W / 1e3;  // with the transmission losses
  if (!m.params.engines.empty()) {
    // What the rotors need from the engines through the drive train, and what the running engines have here.
    j["engine_power_required_kW"] = t.power_required_W / 1e3;
    j["engine_power_available_kW"] = t.power_available_W / 1e3;
  }
  if (t.periodic) j["periodic"] = periodic_json(m, *t.periodic);
  return j;
}

json linear_to_json(const LinearModel& lm) {
  json j;
  j["states"] = lm.states;
  j["inputs"] = lm.inputs;
  j["state_units"] = lm.state_units;
  j["input_units"] = lm.input_units;
  j["A"] = matrix_json(lm.A);
  j["B"] = matrix_json(lm.B);
  j["G"] = matrix_json(lm.G);
  j["x0"] = std::vector<double>(lm.x0.data(), lm.x0.data() + lm.x0.size());
  j["u0"] = std::vector<double>(lm.u0.data(), lm.u0.data() + lm.u0.size());
  j["eigenvalues"] = eigen_json(lm.eigenvalues);
  if (lm.A.rows() >= 8) {
    j["eigenvalues_longitudinal"] = eigen_json(sorted_eigenvalues(longitudinal_block(lm.A)));
    j["eigenvalues_lateral"] = eigen_json(sorted_eigenvalues(lateral_block(lm.A)));
  }
  json d = json::object();
  for (const auto& [name, value] : lm.derivatives) d[name] = value;
  j["derivatives"] = d;
  j["derivatives_definition"] = kDerivativeDefinition;
  j["note"] = lm.note;
  return j;
}

void write_linear_csv(std::ostream& os, const LinearModel& lm) {
  os << std::setprecision(12) << "matrix,row";
  for (const std::string& s : lm.states) os << "," << s;
  os << "\n";
  for (Eigen::Index i = 0; i < lm.A.rows(); ++i) {
    os << "A," << lm.states[static_cast<size_t>(i)];
    for (Eigen::Index k = 0; k < lm.A.cols(); ++k) os << "," << lm.A(i, k);
    os << "\n";
  }
  os << "matrix,row";
  for (const std::string& s : lm.inputs) os << "," << s;
  os << "\n";
  for (Eigen::Index i = 0; i < lm.B.rows(); ++i) {
    os << "B," << lm.states[static_cast<size_t>(i)];
    for (Eigen::Index k = 0; k < lm.B.cols(); ++k) os << "," << lm.B(i, k);
    os << "\n";
  }
}

std::vector<std::string> trim_csv_header(const model::Model& m) {
  std::vector<std::string> h = {"airspeed_kt", "airspeed_mps", "converged", "residual_norm", "collective",
                                "lateral_cyclic", "longitudinal_cyclic", "pedal", "theta_deg", "phi_deg"};
  for (const auto& r : m.params.rotors)
    for (const char* s : {"theta_0_deg", "theta_1c_deg", "theta_1s_deg", "beta_0_deg", "beta_1c_deg",
                          "beta_1s_deg", "lambda_0", "thrust_N", "power_kW"})
      h.push_back(r.name + "." + s);
  for (const auto& r : m.params.tail_rotors)
    for (const char* s : {"theta_0_deg", "thrust_N", "power_kW"}) h.push_back(r.name + "." + s);
  h.push_back("power_kW");
  h.push_back("shaft_power_kW");
  return h;
}

std::vector<double> trim_csv_row(const model::Model& m, const TrimResult& t) {
  const double V = t.condition.airspeed_mps;
  std::vector<double> v = {units::in_unit(V, "kt"), V, t.converged ? 1.0 : 0.0, t.residual_norm,
                           t.u.pilot.collective, t.u.pilot.lateral_cyclic, t.u.pilot.longitudinal_cyclic,
                           t.u.pilot.pedal, t.theta_rad * kDeg, t.phi_rad * kDeg};
  for (int k = 0; k < m.layout.rotor_count; ++k) {
    const auto& sl = m.layout.rotors[static_cast<size_t>(k)];
    const model::RotorOutput& o = t.outputs.rotors[static_cast<size_t>(k)];
    const Eigen::Vector3d beta = trim_flap(m, t, k);
    for (double d : {o.theta_rad[0] * kDeg, o.theta_rad[1] * kDeg, o.theta_rad[2] * kDeg, beta[0] * kDeg,
                     beta[1] * kDeg, beta[2] * kDeg, sl.inflow_count ? t.x[sl.inflow] : 0.0,
                     o.thrust_N, o.power_W / 1e3})
      v.push_back(d);
  }
  for (int k = 0; k < m.layout.tail_rotor_count; ++k) {
    const model::TailRotorOutput& o = t.outputs.tail_rotors[static_cast<size_t>(k)];
    for (double d : {o.theta_0_rad * kDeg, o.thrust_N, o.power_W / 1e3}) v.push_back(d);
  }
  v.push_back(t.outputs.power_W / 1e3);
  v.push_back(t.outputs.shaft_power_W / 1e3);
  return v;
}

}  // namespace helix::analysis
