// Modular first-order Newton trim, paper §IV.A.3 (see trim.hpp).
#include "helix/analysis/trim.hpp"

#include "trim_detail.hpp"

#include "helix/model/atmosphere.hpp"
#include "helix/model/drive_train.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace helix::analysis {
namespace detail {

using model::StateLayout;
using model::StateVector;

model::EvalOptions trim_eval_options() {
  model::EvalOptions o;
  o.rotor_body_acceleration_coupling = false;  // paper eq. (22)
  o.hold_rotor_speed = true;                   // the governor holds the rotor speed
  o.ground_contact = false;                    // a trim is of free flight (ground_start.hpp: on the ground)
  return o;
}

// The drive train at the governed steady state for the rotors' load torque Q_L (drive_train.hpp): Omega =
// Omega_n, each running engine's torque Q_L / n_running, the governor's integral Q_L (its demand with zero
// speed error), failed engines at zero torque. Exact (every drive-train derivative zero) unless an engine
// would need more than its power available, which trim() reports.
void set_drive_train(const model::Model& m, const DerivativeFunction& f, StateVector& x, const model::Inputs& u,
                     const model::EvalOptions& eval) {
  if (m.layout.rotor_speed < 0) return;
  x[m.layout.rotor_speed] = m.drive_train.reference_speed_rad_s;
  model::Outputs out;
  f(x, u, eval, &out);
  set_drive_train_torque(m, x, u, out.load_torque_Nm);
}

void set_drive_train_torque(const model::Model& m, StateVector& x, const model::Inputs& u, double load_torque_Nm) {
  const StateLayout& L = m.layout;
  if (L.rotor_speed < 0) return;
  x[L.rotor_speed] = m.drive_train.reference_speed_rad_s;
  int running = 0;
  for (int k = 0; k < L.engine_count; ++k) running += u.engines[static_cast<size_t>(k)].running ? 1 : 0;
  for (int k = 0; k < L.engine_count; ++k) {
    const bool on = u.engines[static_cast<size_t>(k)].running;
    x[L.engine_torque[static_cast<size_t>(k)]] = on && running > 0 ? load_torque_Nm / running : 0.0;
  }
  x[L.governor] = load_torque_Nm;
}

// Fuselage trim variables, eq. (16): (Theta, Phi, collective, lateral, longitudinal, pedal).
using Vec6 = Eigen::Matrix<double, 6, 1>;

void apply_variables(const VecX& v, const FlightCondition& fc, StateVector& x, model::Inputs& u) {
  set_body_state(fc, v[0], v[1], x);
  u.pilot.collective = v[2];
  u.pilot.lateral_cyclic = v[3];
  u.pilot.longitudinal_cyclic = v[4];
  u.pilot.pedal = v[5];
}

double range_width(const model::Range& r) { return r.max > r.min ? r.max - r.min : 1.0; }

double range_mid(const model::Range& r) { return 0.5 * (r.min + r.max); }

// Variable scales: attitudes 0.1 rad, controls a quarter of their range (the FD steps and step limits).
VecX variable_scale(const model::Params& p) {
  VecX s(6);
  s << 0.1, 0.1, 0.25 * range_width(p.controls.collective), 0.25 * range_width(p.controls.lateral_cyclic),
      0.25 * range_width(p.controls.longitudinal_cyclic), 0.25 * range_width(p.controls.pedal);
  return s;
}

VecX initial_variables(const model::Params& p, const TrimResult* start) {
  VecX v(6);
  if (start) {
    v << start->theta_rad, start->phi_rad, start->u.pilot.collective, start->u.pilot.lateral_cyclic,
        start->u.pilot.longitudinal_cyclic, start->u.pilot.pedal;
    return v;
  }
  // Upright start (Phi = 0, paper footnote j), level attitude, mid-range controls.
  v << 0.0, 0.0, range_mid(p.controls.collective), range_mid(p.controls.lateral_cyclic),
      range_mid(p.controls.longitudinal_cyclic), range_mid(p.controls.pedal);
  return v;
}

void take_newton_outcome(const NewtonResult& r, const VecX& body, const model::Inputs& u, double theta_rad,
                         double phi_rad, TrimResult& res) {
  res.u = u;
  res.theta_rad = theta_rad;
  res.phi_rad = phi_rad;
  res.body_residual = body;
  res.residual_norm = body.cwiseAbs().maxCoeff();
  res.iterations = r.iterations;
  res.evaluations = r.evaluations + 1;
}

void take_newton_result(const NewtonResult& r, const VecX& body, const model::Inputs& u, TrimResult& res) {
  take_newton_outcome(r, body, u, r.x[0], r.x[1], res);
  res.jacobian = r.jacobian;
  for (int j : r.free_variables) res.free_variables.push_back(kTrimVariableNames[static_cast<size_t>(j)]);
}

// Power required (the drive train's load at nominal speed) against the running engines' power available at
// the trim's density: more needed than available is not a trim the engines can hold.
void check_power(const model::Model& m, const model::Inputs& u, TrimResult& res) {
  if (m.params.engines.empty() || m.layout.rotor_count == 0) return;
  const double sigma = res.outputs.density_kg_m3 / model::kIsaSeaLevelDensity_kg_m3;
  double available = 0.0;
  int running = 0;
  for (std::size_t k = 0; k < m.params.engines.size() && k < u.engines.size(); ++k) {
    if (!u.engines[k].running) continue;
    available += model::engine_power_available(m.params.engines[k], sigma);
    ++running;
  }
  res.power_required_W = res.outputs.load_torque_Nm * m.params.rotors[0].nominal_speed_rad_s;
  res.power_available_W = available;
  if (res.power_required_W <= available) return;
  char buf[200];
  std::snprintf(buf, sizeof buf, "power required %.0f kW exceeds power available %.0f kW (%d engine%s at density ratio %.3f)",
                res.power_required_W / 1e3, available / 1e3, running, running == 1 ? "" : "s", sigma);
  res.converged = false;
  res.message = buf + (res.message.empty() ? std::string() : "; " + res.message);
}

}  // namespace detail

using namespace detail;

namespace {

using model::StateLayout;
using model::StateVector;

// One inner trim level: the state indices of one rotor or tail rotor, with their scales.
struct Slice {
  std::vector<int> index;
  VecX variable_scale;
  VecX residual_scale;
};

// Scales: flap angles ~0.1 rad, flap rates ~0.1 Omega, inflow ratios ~0.05; residuals d(beta)/dt by Omega,
// d(beta_dot)/dt by Omega^2, d(lambda)/dt by Omega (all then dimensionless per rotor revolution).
std::vector<Slice> rotor_slices(const model::Model& m) {
  std::vector<Slice> slices;
  const StateLayout& L = m.layout;
  for (int k = 0; k < L.rotor_count; ++k) {
    const double omega = std::max(1.0, m.params.rotors[static_cast<size_t>(k)].nominal_speed_rad_s);
    const auto& r = L.rotors[static_cast<size_t>(k)];
    Slice s;
    std::vector<double> vs, rs;
    for (int i = 0; i < 6; ++i) {
      s.index.push_back(r.flap + i);
      vs.push_back(i < 3 ? 0.1 : 0.1 * omega);
      rs.push_back(i < 3 ? omega : omega * omega);
    }
    for (int i = 0; i < r.inflow_count; ++i) {
      s.index.push_back(r.inflow + i);
      vs.push_back(0.05);
      rs.push_back(omega);
    }
    s.variable_scale = Eigen::Map<VecX>(vs.data(), static_cast<Eigen::Index>(vs.size()));
    s.residual_scale = Eigen::Map<VecX>(rs.data(), static_cast<Eigen::Index>(rs.size()));
    slices.push_back(std::move(s));
  }
  for (int k = 0; k < L.tail_rotor_count; ++k) {
    const double omega = std::max(1.0, m.params.tail_rotors[static_cast<size_t>(k)].speed_rad_s);
    Slice s;
    s.index = {L.tail_inflow[static_cast<size_t>(k)]};
    s.variable_scale = VecX::Constant(1, 0.05);
    s.residual_scale = VecX::Constant(1, omega);
    slices.push_back(std::move(s));
  }
  return slices;
}

VecX gather(const StateVector& x, const std::vector<int>& index) {
  VecX v(static_cast<Eigen::Index>(index.size()));
  for (size_t i = 0; i < index.size(); ++i) v[static_cast<Eigen::Index>(i)] = x[index[i]];
  return v;
}

void scatter(const VecX& v, const std::vector<int>& index, StateVector& x) {
  for (size_t i = 0; i < index.size(); ++i) x[index[i]] = v[static_cast<Eigen::Index>(i)];
}



double slices_residual(const std::vector<Slice>& slices, const StateVector& xdot) {
  double worst = 0.0;
  for (const Slice& s : slices)
    worst = std::max(worst, gather(xdot, s.index).cwiseQuotient(s.residual_scale).cwiseAbs().maxCoeff());
  return worst;
}

}  // namespace

bool has_individual_blades(const model::Model& m) {
  for (int k = 0; k < m.layout.rotor_count; ++k)
    if (m.layout.rotors[static_cast<size_t>(k)].blades > 0) return true;
  return false;
}

Eigen::Vector3d trim_flap(const model::Model& m, const TrimResult& t, int k) {
  const size_t i = static_cast<size_t>(k);
  if (t.periodic && i < t.periodic->rotors.size() && t.periodic->rotors[i].blades > 0) return t.periodic->rotors[i].blade0_flap;
  return model::multiblade_flap(m, t.x, k, m.params.rotors[i].nominal_speed_rad_s).beta;
}

DerivativeFunction model_derivatives(const model::Model& m, const model::Environment& env) {
  return [&m, env](const StateVector& x, const model::Inputs& u, const model::EvalOptions& o,
                   model::Outputs* out) { return model::derivatives(m, x, u, env, 0.0, out, o); };
}

void set_body_state(const FlightCondition& fc, double theta, double phi, StateVector& x) {
  // Position: altitude h (NED z down); attitude Euler 3-2-1; velocity eq. (14); rates eq. (9)-(11), (15).
  x.segment<3>(StateLayout::kPosition) << 0.0, 0.0, -fc.altitude_m;
  x.segment<4>(StateLayout::kQuaternion) = quaternion_from_euler(phi, theta, fc.heading_rad);
  x.segment<3>(StateLayout::kVelocity) =
      helical_body_velocity(fc.airspeed_mps, theta, phi, fc.flight_path_angle_rad, fc.track_angle_rad);
  x.segment<3>(StateLayout::kRates) = helical_body_rates(turn_rate_rad_s(fc), theta, phi);
}

double trim_rotor_states(const model::Model& m, const DerivativeFunction& f, StateVector& x,
                         const model::Inputs& u, const TrimOptions& options, RotorTrimCache* cache,
                         const model::Vec3* cg_specific_force_B) {
  // Individual blades have no steady state (dPsi/dt = Omega): their trim is periodic (periodic_trim).
  for (int k = 0; k < m.layout.rotor_count; ++k)
    if (m.layout.rotors[static_cast<size_t>(k)].blades > 0)
      throw std::invalid_argument("rotor '" + m.params.rotors[static_cast<size_t>(k)].name +
                                  "' has individual blades: its trim is periodic (periodic_trim), not x_dot = 0");
  const std::vector<Slice> slices = rotor_slices(m);
  if (slices.empty()) return 0.0;
  model::EvalOptions eval = trim_eval_options();
  if (cg_specific_force_B) eval.cg_specific_force_B = *cg_specific_force_B;
  // The rotor levels see the rotor speed held at nominal (trim_eval_options), so the drive train follows
  // from their torque once they are solved.
  if (m.layout.rotor_speed >= 0) x[m.layout.rotor_speed] = m.drive_train.reference_speed_rad_s;
  RotorTrimCache local;
  if (!cache) cache = &local;
  cache->jacobians.resize(slices.size());
  double worst = 0.0;
  // Gauss-Seidel over the rotors: each level solved with the others held, until all are at rest.
  for (int sweep = 0; sweep < 6; ++sweep) {
    for (size_t k = 0; k < slices.size(); ++k) {
      const Slice& s = slices[k];
      auto residual = [&](const VecX& v) {
        StateVector xt = x;
        scatter(v, s.index, xt);
        return gather(f(xt, u, eval, nullptr), s.index);
      };
      NewtonOptions no;
      no.max_iterations = options.rotor_max_iterations;
      no.tolerance = options.rotor_tolerance;
      no.variable_scale = s.variable_scale;
      no.residual_scale = s.residual_scale;
      no.reuse_jacobian_below_ratio = 0.5;  // chord Newton: the rotor Jacobian changes little between calls
      no.max_step = 5.0;                    // at most 0.5 rad of flapping, 0.25 of inflow ratio per step
      no.initial_jacobian = cache->jacobians[k].size() ? &cache->jacobians[k] : nullptr;
      NewtonResult r = solve_newton(residual, gather(x, s.index), no);
      scatter(r.x, s.index, x);
      if (r.jacobian.size()) cache->jacobians[k] = r.jacobian;
      if (slices.size() == 1) worst = r.residual_max_scaled;  // nothing else to wait for
    }
    if (slices.size() == 1) break;
    worst = slices_residual(slices, f(x, u, eval, nullptr));
    if (worst <= options.rotor_tolerance) break;
  }
  set_drive_train(m, f, x, u, eval);
  return worst;
}

namespace {





// Starting rotor states: no flapping, inflow ratio 0.05 (a typical hover value) on the first inflow
// state of each rotor and on each tail rotor; the inner Newton levels take it from there.
StateVector initial_state(const model::Model& m) {
  StateVector x = StateVector::Zero(m.layout.size);
  x[StateLayout::kQuaternion] = 1.0;
  for (int k = 0; k < m.layout.rotor_count; ++k)
    if (m.layout.rotors[static_cast<size_t>(k)].inflow_count > 0) x[m.layout.rotors[static_cast<size_t>(k)].inflow] = 0.05;
  for (int k = 0; k < m.layout.tail_rotor_count; ++k) x[m.layout.tail_inflow[static_cast<size_t>(k)]] = 0.05;
  if (m.layout.rotor_speed >= 0) x[m.layout.rotor_speed] = m.drive_train.reference_speed_rad_s;
  return x;
}

std::string format_failure(const TrimResult& r, int worst, const TrimOptions& o, const std::string& why) {
  char buf[256];
  const bool angular = worst >= 3;
  std::snprintf(buf, sizeof buf, "trim not converged (%s): worst residual %s = %.3g %s (tolerance %.1g)",
                why.c_str(), kTrimResidualNames[static_cast<size_t>(std::max(worst, 0))],
                r.body_residual[std::max(worst, 0)], angular ? "rad/s^2" : "m/s^2", o.tolerance);
  return buf;
}


}  // namespace

TrimResult trim(const model::Model& m, const FlightCondition& fc, const TrimOptions& options,
                const TrimResult* start, const DerivativeFunction* f_in) {
  if (!f_in && has_individual_blades(m)) return periodic_trim(m, fc, options, start);
  const DerivativeFunction f = f_in ? *f_in : model_derivatives(m, options.env);
  const model::EvalOptions eval = trim_eval_options();
  TrimResult res;
  res.condition = fc;
  StateVector x = start ? start->x : initial_state(m);
  model::Inputs u;
  RotorTrimCache cache;
  double rotor_worst = 0.0;
  // Fuselage residual, eq. (17), after the inner rotor levels. Every inner solve starts from the rotor
  // states of the current Newton iterate (`anchor`), so that finite differences around it see a smooth
  // function (a control without influence gives an exactly zero column) instead of path-dependent noise.
  StateVector anchor = x, last = x;
  auto residual = [&](const VecX& v) {
    x = anchor;
    apply_variables(v, fc, x, u);
    rotor_worst = trim_rotor_states(m, f, x, u, options, &cache);
    last = x;
    return VecX(f(x, u, eval, nullptr).segment<6>(StateLayout::kVelocity));
  };
  NewtonOptions no;
  no.max_iterations = options.max_iterations;
  no.tolerance = options.tolerance;
  no.variable_scale = variable_scale(m.params);
  no.fd_relative_step = 1e-5;  // 1e-6 rad of attitude: above the inner solve's noise (~1e-10), see header
  no.max_step = 2.0;           // at most 0.2 rad of attitude and half a control range per step
  no.reuse_jacobian_below_ratio = 0.2;
  // A control whose scaled influence is below 1e-6 of the strongest is free: the inner solves leave noise
  // of ~1e-10 relative in the residuals, which a 1e-5 FD step turns into ~1e-5..1e-7 spurious columns.
  no.singular_threshold = 1e-6;
  no.initial_jacobian = start && start->jacobian.size() ? &start->jacobian : nullptr;
  no.on_iterate = [&](const VecX&) { anchor = last; };
  const NewtonResult r = solve_newton(residual, initial_variables(m.params, start), no);
  // Re-evaluate at the solution for the outputs (the last evaluation may have been a rejected trial).
  const VecX body = residual(r.x);
  const StateVector xdot = f(x, u, eval, &res.outputs);
  res.x = x;
  detail::take_newton_result(r, body, u, res);
  res.rotor_residual = rotor_worst;
  res.converged = res.residual_norm <= options.tolerance && rotor_worst <= 10 * options.rotor_tolerance &&
                  body.allFinite();
  (void)xdot;
  if (!res.converged) {
    Eigen::Index worst = 0;
    body.cwiseAbs().maxCoeff(&worst);
    res.message = format_failure(res, static_cast<int>(worst), options, r.message.empty() ? "rotor levels" : r.message);
    if (rotor_worst > 10 * options.rotor_tolerance) {
      char buf[128];
      std::snprintf(buf, sizeof buf, "; rotor levels at %.3g (tolerance %.1g)", rotor_worst, options.rotor_tolerance);
      res.message += buf;
    }
  }
  check_power(m, u, res);
  for (const std::string& name : res.free_variables)
    res.message += (res.message.empty() ? "" : "; ") + name + " moves no residual: held at its start value";
  // A converged trim may need controls beyond their <metrics> ranges: the solution is kept and flagged.
  const model::Range* ranges[4] = {&m.params.controls.collective, &m.params.controls.lateral_cyclic,
                                   &m.params.controls.longitudinal_cyclic, &m.params.controls.pedal};
  for (int c = 0; c < 4; ++c) {
    const double v = r.x[2 + c];
    if (ranges[c]->max > ranges[c]->min && (v < ranges[c]->min || v > ranges[c]->max)) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s = %.4g outside its range [%g, %g]", kTrimVariableNames[static_cast<size_t>(2 + c)],
                    v, ranges[c]->min, ranges[c]->max);
      res.message += (res.message.empty() ? "" : "; ") + std::string(buf);
    }
  }
  return res;
}

}  // namespace helix::analysis
