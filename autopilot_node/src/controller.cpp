#include "helix/autopilot/controller.hpp"

#include "helix/common/units.hpp"
#include "helix/model/atmosphere.hpp"

#include <algorithm>
#include <cmath>

namespace helix::autopilot {
namespace {

// 3-2-1 direction cosine matrix body -> NED (Stevens & Lewis (1.3-20)).
Eigen::Matrix3d R_EB(const Eigen::Vector3d& euler) {
  return (Eigen::AngleAxisd(euler.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(euler.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(euler.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// NED horizontal (north, east) -> heading frame (forward, right) at heading psi.
Eigen::Vector2d to_heading_frame(double north, double east, double psi) {
  return {std::cos(psi) * north + std::sin(psi) * east, -std::sin(psi) * north + std::cos(psi) * east};
}

double clip(double x, double limit) { return std::clamp(x, -limit, limit); }

}  // namespace

double wrap_pi(double a) noexcept { return std::remainder(a, 2.0 * M_PI); }

double profile_height(const AltitudeProfile& p, double t) noexcept {
  if (p.empty()) return 0.0;
  if (t <= p.front().first) return p.front().second;
  for (std::size_t i = 1; i < p.size(); ++i) {
    if (t < p[i].first) {
      const double f = (t - p[i - 1].first) / (p[i].first - p[i - 1].first);
      return p[i - 1].second + f * (p[i].second - p[i - 1].second);
    }
  }
  return p.back().second;
}

double profile_climb_rate(const AltitudeProfile& p, double t) noexcept {
  for (std::size_t i = 1; i < p.size(); ++i) {
    if (t >= p[i - 1].first && t < p[i].first) return (p[i].second - p[i - 1].second) / (p[i].first - p[i - 1].first);
  }
  return 0.0;
}

AltitudeProfile parse_altitude_profile(const std::string& text) {
  AltitudeProfile p;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    const std::string part = text.substr(begin, end - begin);
    const std::size_t colon = part.find(':');
    if (colon == std::string::npos) throw std::invalid_argument("--altitude-profile: part '" + part + "': expected TIME:HEIGHT (5s:3m)");
    const units::Parsed t = units::parse_quantity(part.substr(0, colon), {units::Kind::Time});
    const units::Parsed h = units::parse_quantity(part.substr(colon + 1), {units::Kind::Length});
    if (!t.ok() || !h.ok()) throw std::invalid_argument("--altitude-profile: part '" + part + "': " + (t.ok() ? h.error : t.error));
    if (!p.empty() && !(t.si > p.back().first)) throw std::invalid_argument("--altitude-profile: part '" + part + "': times must increase");
    // Times of one run (up to 1e6 s, as --duration) and heights within the atmosphere model's span (20 km).
    if (!(t.si >= 0.0 && t.si <= 1e6) || !(std::abs(h.si) <= 20000.0))
      throw std::invalid_argument("--altitude-profile: part '" + part + "': times 0 s to 1e6 s, heights -20 km to 20 km");
    p.emplace_back(t.si, h.si);
    begin = end + 1;
  }
  return p;
}

Controller::Controller(const Gains& gains, const Plan& plan, const model::ControlRanges& ranges, Targets targets)
    : g_(gains), plan_(plan), ranges_(ranges), targets_(targets) {}

void Controller::engage(const Measurement& m) {
  engaged_ = true;
  t_engage_ = t_last_ = m.sim_time_s;
  u_engage_ = m.controls_in_effect;
  p_ref_E_ = m.p_E;
  phi_ref_ = m.euler.x(), theta_ref_ = m.euler.y(), psi_ref_ = m.euler.z();
  int_heading_ = int_altitude_ = 0.0;
  int_position_H_.setZero();
}

// Horizontal accelerations (forward, right) from the position or airspeed loop, heading frame.
Eigen::Vector2d Controller::horizontal_acceleration(const Measurement& m, const Eigen::Vector3d& v_E, double dt) noexcept {
  const double psi = m.euler.z();
  const Eigen::Vector2d v_H = to_heading_frame(v_E.x(), v_E.y(), psi);
  Eigen::Vector2d v_ref_H = Eigen::Vector2d::Zero();
  if (targets_.mode == Mode::HoverHold) {
    // Position error -> velocity reference (proportional + integral, limited): v_ref = k_x e + k_xi int e.
    const Eigen::Vector3d e_E = p_ref_E_ - m.p_E;
    const Eigen::Vector2d e_H = to_heading_frame(e_E.x(), e_E.y(), psi);
    int_position_H_ += e_H * dt;
    const double int_limit = g_.position_integral_rad_s > 0 ? g_.velocity_limit_mps / g_.position_integral_rad_s : 0.0;
    for (int k = 0; k < 2; ++k) int_position_H_[k] = clip(int_position_H_[k], int_limit);
    for (int k = 0; k < 2; ++k)
      v_ref_H[k] = clip(g_.position_bandwidth_rad_s * e_H[k] +
                            g_.position_bandwidth_rad_s * g_.position_integral_rad_s * int_position_H_[k],
                        g_.velocity_limit_mps);
  } else {
    v_ref_H = {targets_.airspeed_mps, 0.0};
  }
  // Velocity error -> acceleration, first-order loop at the velocity bandwidth.
  return g_.velocity_bandwidth_rad_s * (v_ref_H - v_H);
}

// Commanded (w_dot, p_dot, q_dot, r_dot): second-order attitude/heading loops, first-order vertical loop.
Eigen::Vector4d Controller::accelerations(const Measurement& m, double dt, double forward_speed) noexcept {
  const Eigen::Vector3d v_E = R_EB(m.euler) * m.v_B;
  double phi_ref = phi_ref_, theta_ref = theta_ref_;
  if (targets_.mode != Mode::Attitude) {
    // Small-angle attitude from acceleration (a_x = -g theta, a_y = g phi about the trim attitude).
    const Eigen::Vector2d a_H = horizontal_acceleration(m, v_E, dt);
    theta_ref = plan_.schedule.value(kTheta, forward_speed) + clip(-a_H.x() / model::kStandardGravity_mps2, g_.attitude_limit_rad);
    phi_ref = plan_.schedule.value(kPhi, forward_speed) + clip(a_H.y() / model::kStandardGravity_mps2, g_.attitude_limit_rad);
  }
  // Altitude (the engagement's, plus the profile's height) -> vertical-speed reference (PI plus the profile's
  // climb rate, limited) -> vertical acceleration.
  const double t_profile = m.sim_time_s - t_engage_;
  const double e_h = (-p_ref_E_.z() + profile_height(targets_.altitude_profile, t_profile)) - (-m.p_E.z());
  int_altitude_ = clip(int_altitude_ + e_h * dt, g_.altitude_integral_rad_s > 0 ? g_.vertical_speed_limit_mps / g_.altitude_integral_rad_s : 0.0);
  const double climb_ref = clip(g_.altitude_bandwidth_rad_s * (e_h + g_.altitude_integral_rad_s * int_altitude_) +
                                    profile_climb_rate(targets_.altitude_profile, t_profile),
                                g_.vertical_speed_limit_mps);
  const double a_down = g_.vertical_speed_bandwidth_rad_s * (-climb_ref - v_E.z());
  // Heading: PID on the wrapped heading error, on the yaw rate r.
  const double e_psi = wrap_pi(psi_ref_ - m.euler.z());
  int_heading_ = clip(int_heading_ + e_psi * dt, 0.5);
  const double wpsi = g_.heading_frequency_rad_s;
  const double r_dot = wpsi * wpsi * (e_psi + g_.heading_integral_rad_s * int_heading_) -
                       2.0 * g_.heading_damping * wpsi * m.omega_B.z();
  // Roll and pitch: second-order loops on the body rates.
  const double wr = g_.roll_frequency_rad_s, wp = g_.pitch_frequency_rad_s;
  const double p_dot = wr * wr * (phi_ref - m.euler.x()) - 2.0 * g_.roll_damping * wr * m.omega_B.x();
  const double q_dot = wp * wp * (theta_ref - m.euler.y()) - 2.0 * g_.pitch_damping * wp * m.omega_B.y();
  // Body w_dot ~ a_down for small attitudes.
  return {a_down, p_dot, q_dot, r_dot};
}

model::PilotControls Controller::update(const Measurement& m) noexcept {
  if (!engaged_) engage(m);
  const double dt = std::max(0.0, m.sim_time_s - t_last_);
  t_last_ = m.sim_time_s;
  const Eigen::Vector3d v_E = R_EB(m.euler) * m.v_B;
  const double forward_speed = std::max(0.0, to_heading_frame(v_E.x(), v_E.y(), m.euler.z()).x());
  // Trim feed-forward plus the control increments of the commanded accelerations: du = B^-1 a_cmd.
  const Eigen::Vector4d du = plan_.effectiveness.B_inv * accelerations(m, dt, forward_speed);
  const model::PilotControls trim = plan_.schedule.controls(forward_speed);
  model::PilotControls u{std::clamp(trim.collective + du[0], ranges_.collective.min, ranges_.collective.max),
                         std::clamp(trim.lateral_cyclic + du[1], ranges_.lateral_cyclic.min, ranges_.lateral_cyclic.max),
                         std::clamp(trim.longitudinal_cyclic + du[2], ranges_.longitudinal_cyclic.min,
                                    ranges_.longitudinal_cyclic.max),
                         std::clamp(trim.pedal + du[3], ranges_.pedal.min, ranges_.pedal.max)};
  // Handover ramp: linear blend from the controls in effect at engagement (continuous at engagement).
  const double alpha = g_.handover_ramp_s > 0 ? std::clamp((m.sim_time_s - t_engage_) / g_.handover_ramp_s, 0.0, 1.0) : 1.0;
  const auto blend = [alpha](double from, double to) { return from + alpha * (to - from); };
  return {blend(u_engage_.collective, u.collective), blend(u_engage_.lateral_cyclic, u.lateral_cyclic),
          blend(u_engage_.longitudinal_cyclic, u.longitudinal_cyclic), blend(u_engage_.pedal, u.pedal)};
}

}  // namespace helix::autopilot
