#include "sim_core.hpp"

#include "helix/model/integrator.hpp"

#include <cmath>
#include <cstdio>

namespace helix::node {

using model::StateLayout;

SimCore::SimCore(const model::Model& model, const model::Environment& env, const SimTiming& timing,
                 const DivergenceLimits& limits)
    : model_(model), env_(env), timing_(timing), limits_(limits) {
  x_ = model::StateVector::Zero(model.layout.size);
  x_trim_ = x_;
}

void SimCore::set_trim(const model::StateVector& x_trim, const model::PilotControls& controls_trim) {
  x_trim_ = x_trim;
  trim_controls_ = controls_trim;
  reset_to_trim();
}

void SimCore::reset_to_trim() noexcept {
  x_ = x_trim_;
  clear_error();
}

void SimCore::restore(const model::StateVector& x, std::uint64_t frame) noexcept {
  x_ = x;
  frame_ = frame;
  clear_error();
}

// Finite and inside the divergence bounds; otherwise says which quantity failed.
bool SimCore::state_ok(const model::StateVector& x) noexcept {
  const model::StepCheck check = model::check_state(x);
  if (!check.finite) {
    std::snprintf(error_.data(), error_.size(), "non-finite state (index %d) at t=%.3f s: holding last good state",
                  check.first_bad_index, sim_time_s());
    return false;
  }
  const double speed = x.segment<3>(StateLayout::kVelocity).norm();
  const double rate = x.segment<3>(StateLayout::kRates).norm();
  double flap = 0.0;
  for (int i = 0; i < model_.layout.rotor_count; ++i) {
    flap = std::max(flap, x.segment<3>(model_.layout.rotors[static_cast<std::size_t>(i)].flap).cwiseAbs().maxCoeff());
  }
  const char* what = nullptr;
  double value = 0.0, limit = 0.0;
  if (speed > limits_.max_speed_mps) what = "speed", value = speed, limit = limits_.max_speed_mps;
  else if (rate > limits_.max_rate_radps) what = "body rate", value = rate, limit = limits_.max_rate_radps;
  else if (flap > limits_.max_flap_rad) what = "flapping", value = flap, limit = limits_.max_flap_rad;
  if (what != nullptr) {
    std::snprintf(error_.data(), error_.size(), "diverged at t=%.3f s: %s %.3g exceeds %.3g: holding last good state",
                  sim_time_s(), what, value, limit);
    return false;
  }
  return true;
}

bool SimCore::step_frame(const model::PilotControls& controls) noexcept {
  if (mode_ != SimMode::Advance) return true;
  model::Inputs u;
  u.pilot = controls;
  model::StateVector x = x_;
  double t = sim_time_s();
  // frame_period / integration_step RK4 steps of the one integrator.
  for (int i = 0; i < timing_.steps_per_frame; ++i) {
    x = model::rk4_step(model_, x, u, env_, t, timing_.integration_step_s);
    t += timing_.integration_step_s;
  }
  if (!state_ok(x)) {
    mode_ = SimMode::Hold;
    return false;
  }
  x_ = x;
  ++frame_;
  return true;
}

bool all_finite(const VehicleSample& s) noexcept {
  bool ok = std::isfinite(s.sim_time_s) && s.p_E.allFinite() && s.euler.allFinite() && s.v_B.allFinite() &&
            s.omega_B.allFinite() && s.accel_B.allFinite();
  for (double v : {s.airspeed_mps, s.altitude_m, s.height_agl_m, s.rotor_speed_radps, s.beta[0], s.beta[1], s.beta[2], s.lambda[0], s.lambda[1], s.lambda[2],
                   s.lambda_0_tail, s.controls.collective, s.controls.lateral_cyclic, s.controls.longitudinal_cyclic,
                   s.controls.pedal, s.thrust_N, s.torque_Nm, s.power_W})
    ok = ok && std::isfinite(v);
  return ok;
}

bool SimCore::sample(const model::PilotControls& controls, VehicleSample& good) const noexcept {
  VehicleSample out;
  model::Inputs u;
  u.pilot = controls;
  model::Outputs o;
  model::derivatives(model_, x_, u, env_, sim_time_s(), &o);
  out.frame = frame_;
  out.sim_time_s = sim_time_s();
  out.p_E = x_.segment<3>(StateLayout::kPosition);
  out.euler = model::euler_angles(x_);
  out.v_B = x_.segment<3>(StateLayout::kVelocity);
  out.omega_B = x_.segment<3>(StateLayout::kRates);
  out.accel_B = o.accel_B;
  out.airspeed_mps = o.airspeed_mps;
  out.altitude_m = o.altitude_m;
  // Flat ground at the environment's elevation (the model's ground effect sees the same ground).
  out.height_agl_m = o.altitude_m - env_.ground_elevation_m;
  out.controls = controls;
  out.beta = {0.0, 0.0, 0.0};
  out.lambda = {0.0, 0.0, 0.0};
  if (model_.layout.rotor_count > 0) {
    const auto& slice = model_.layout.rotors[0];
    for (int k = 0; k < 3; ++k) out.beta[static_cast<std::size_t>(k)] = x_[slice.flap + k];
    for (int k = 0; k < std::min(3, slice.inflow_count); ++k) out.lambda[static_cast<std::size_t>(k)] = x_[slice.inflow + k];
    out.rotor_speed_radps = model_.params.rotors[0].nominal_speed_rad_s;
    out.thrust_N = o.rotors[0].thrust_N;
    out.torque_Nm = o.rotors[0].torque_Nm;
    out.power_W = o.rotors[0].power_W;
  }
  out.lambda_0_tail = model_.layout.tail_rotor_count > 0 ? x_[model_.layout.tail_inflow[0]] : 0.0;
  if (!all_finite(out)) return false;
  good = out;
  return true;
}

}  // namespace helix::node
