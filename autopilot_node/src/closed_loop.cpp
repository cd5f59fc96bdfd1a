#include "helix/autopilot/closed_loop.hpp"

#include <algorithm>
#include <cmath>

#include "helix/model/integrator.hpp"

namespace helix::autopilot {

Measurement measure(const model::StateVector& x, double t, const model::PilotControls& in_effect) {
  using L = model::StateLayout;
  Measurement m;
  m.sim_time_s = t;
  m.p_E = x.segment<3>(L::kPosition);
  m.euler = model::euler_angles(x);
  m.v_B = x.segment<3>(L::kVelocity);
  m.omega_B = x.segment<3>(L::kRates);
  m.controls_in_effect = in_effect;
  return m;
}

namespace {
double max_step(const model::PilotControls& a, const model::PilotControls& b) {
  return std::max({std::abs(a.collective - b.collective), std::abs(a.lateral_cyclic - b.lateral_cyclic),
                   std::abs(a.longitudinal_cyclic - b.longitudinal_cyclic), std::abs(a.pedal - b.pedal)});
}
}  // namespace

ClosedLoopResult fly(const model::Model& m, const model::StateVector& x0, Controller& controller,
                     const ClosedLoopOptions& o) {
  ClosedLoopResult r;
  model::StateVector x = x0;
  x.segment<3>(model::StateLayout::kVelocity) += o.initial_velocity_offset_B;
  const Measurement m0 = measure(x0, 0.0, o.controls_before);
  controller.engage(m0);
  model::Inputs u;
  u.pilot = o.controls_before;
  const int substeps = std::max(1, static_cast<int>(std::lround(o.controller_period_s / o.integration_step_s)));
  const int updates = static_cast<int>(std::lround(o.duration_s / o.controller_period_s));
  double t = 0.0;
  for (int k = 0; k < updates && r.finite; ++k) {
    // Controller update at the sample instant, then the model over one controller period (zero-order hold).
    const model::PilotControls cmd = controller.update(measure(x, t, u.pilot));
    if (k == 0) r.first_controls = cmd;
    r.max_control_step = std::max(r.max_control_step, max_step(cmd, u.pilot));
    u.pilot = cmd;
    for (int s = 0; s < substeps; ++s, t += o.integration_step_s) x = model::rk4_step(m, x, u, {}, t, o.integration_step_s);
    r.finite = model::all_finite(x);
    // Deviation from the engagement references.
    const Measurement now = measure(x, t, u.pilot);
    const Eigen::Vector3d e = now.p_E - m0.p_E;
    r.final_horizontal_error_m = std::hypot(e.x(), e.y());
    r.max_horizontal_error_m = std::max(r.max_horizontal_error_m, r.final_horizontal_error_m);
    const Eigen::Vector3d v_E = (Eigen::AngleAxisd(now.euler.z(), Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(now.euler.y(), Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(now.euler.x(), Eigen::Vector3d::UnitX())) * now.v_B;
    r.final_ground_speed_mps = std::hypot(v_E.x(), v_E.y());
    r.max_altitude_error_m = std::max(r.max_altitude_error_m, std::abs(e.z()));
    r.max_heading_error_rad = std::max(r.max_heading_error_rad, std::abs(wrap_pi(now.euler.z() - m0.euler.z())));
    r.max_attitude_rad = std::max({r.max_attitude_rad, std::abs(now.euler.x() - m0.euler.x()), std::abs(now.euler.y() - m0.euler.y())});
  }
  return r;
}

TakeOffResult fly_take_off(const model::Model& m, const model::StateVector& x_ground, const model::Inputs& u_ground,
                           Controller& controller, const TakeOffOptions& o) {
  TakeOffResult r;
  model::StateVector x = x_ground;
  model::Inputs u = u_ground;
  model::Outputs out;
  model::derivatives(m, x, u, o.env, 0.0, &out);
  const double pad_height = out.height_agl_m;
  const int period = std::max(1, static_cast<int>(std::lround(o.controller_period_s / o.integration_step_s)));
  const long steps = std::lround(o.duration_s / o.integration_step_s);
  char why[160];
  for (long k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * o.integration_step_s;
    // The state's gear: crash, lift-off (the controller takes over), touchdown.
    model::derivatives(m, x, u, o.env, t, &out);
    if (model::ground_crash(m, x, out, why, sizeof why)) {
      r.ok = false;
      r.message = "crash at t = " + std::to_string(t) + " s: " + why;
      return r;
    }
    const bool on_ground = out.contacts_on_ground > 0;
    if (r.lift_off_s < 0.0 && !on_ground) {
      r.lift_off_s = t;
      controller.engage(measure(x, t, u.pilot));
    }
    if (r.lift_off_s >= 0.0 && r.touchdown_s < 0.0 && on_ground) {
      r.touchdown_s = t;
      double sink = 0.0;
      for (int i = 0; i < m.layout.contact_count; ++i) sink = std::max(sink, out.contacts[static_cast<std::size_t>(i)].penetration_rate_mps);
      r.touchdown_sink_mps = sink;
    }
    if (r.lift_off_s >= 0.0 && r.touchdown_s < 0.0) {
      r.max_height_m = std::max(r.max_height_m, out.height_agl_m - pad_height);
      const model::Vec3 e = model::euler_angles(x);
      r.max_attitude_rad = std::max({r.max_attitude_rad, std::abs(e.x()), std::abs(e.y())});
    }
    r.ends_on_ground = out.contacts_on_ground == m.layout.contact_count;
    r.final_contacts = out.contacts_on_ground;
    r.final_collective = u.pilot.collective;
    r.final_speed_mps = x.segment<3>(model::StateLayout::kVelocity).norm();
    if (k == steps) break;
    // Controls: the pilot's script before lift-off, the controller's (at its period) after.
    if (r.lift_off_s < 0.0) {
      const Controls d = script::offsets(o.pilot_script, t);
      u.pilot = {u_ground.pilot.collective + d[Control::Collective], u_ground.pilot.lateral_cyclic + d[Control::LateralCyclic],
                 u_ground.pilot.longitudinal_cyclic + d[Control::LongitudinalCyclic], u_ground.pilot.pedal + d[Control::Pedal]};
    } else if (k % period == 0) {
      u.pilot = controller.update(measure(x, t, u.pilot));
    }
    x = model::rk4_step(m, x, u, o.env, t, o.integration_step_s);
    if (!model::all_finite(x)) {
      r.ok = false;
      r.message = "non-finite state at t = " + std::to_string(t) + " s";
      return r;
    }
  }
  return r;
}

}  // namespace helix::autopilot
