// The autopilot control law (DDS-free; the node and the offline closed-loop tests share it).
//
// Outer loops (position or airspeed, altitude) command velocities; velocity errors command horizontal
// accelerations, which become attitude offsets about the trim attitude (a = g tan(angle) ~ g angle); attitude,
// heading and vertical-speed errors command body angular accelerations and a vertical acceleration, and the
// inverse of the quasi-steady control matrix turns those into control increments about the trim controls of
// the schedule at the current forward speed (paper §III: trim feed-forward + hold loops).
#pragma once

#include "helix/autopilot/gains.hpp"
#include "helix/autopilot/schedule.hpp"
#include "helix/model/model.hpp"

#include <string>
#include <utility>
#include <vector>

namespace helix::autopilot {

enum class Mode {
  HoverHold,     // hold the position, altitude and heading at engagement
  Attitude,      // hold the attitude, altitude and heading at engagement
  AirspeedHold,  // fly straight at the commanded airspeed, holding altitude and heading at engagement
};

// What the controller measures (VehicleState fields, SI).
struct Measurement {
  double sim_time_s = 0.0;
  Eigen::Vector3d p_E = Eigen::Vector3d::Zero();      // NED position, m
  Eigen::Vector3d euler = Eigen::Vector3d::Zero();    // phi, theta, psi, rad
  Eigen::Vector3d v_B = Eigen::Vector3d::Zero();      // body velocity, m/s
  Eigen::Vector3d omega_B = Eigen::Vector3d::Zero();  // p, q, r, rad/s
  model::PilotControls controls_in_effect;            // what the FDM applied last frame
};

// A height profile above the engagement point: (time since engagement s, height m) points, linear between
// them, the last height held after the last point; empty: hold the engagement altitude. A profile that ends
// below the ground lands (the altitude loop then lowers the collective on the gear).
using AltitudeProfile = std::vector<std::pair<double, double>>;

// The profile's height and climb rate at time t since engagement (0 and 0 when empty).
double profile_height(const AltitudeProfile& profile, double t_s) noexcept;
double profile_climb_rate(const AltitudeProfile& profile, double t_s) noexcept;

// "0s:0m,5s:3m,20s:25m" (times and heights with units, times increasing): the profile; throws
// std::invalid_argument naming the part.
AltitudeProfile parse_altitude_profile(const std::string& text);

struct Targets {
  Mode mode = Mode::HoverHold;
  double airspeed_mps = 0.0;  // AirspeedHold only
  AltitudeProfile altitude_profile;  // HoverHold and Attitude: the altitude reference follows it
};

class Controller {
 public:
  Controller(const Gains& gains, const Plan& plan, const model::ControlRanges& ranges, Targets targets);

  // Captures the references from `m` and starts the handover ramp from m.controls_in_effect.
  void engage(const Measurement& m);
  bool engaged() const noexcept { return engaged_; }
  // Controls for measurement `m` (sim time must not go backwards). Allocates nothing.
  model::PilotControls update(const Measurement& m) noexcept;

  Eigen::Vector3d reference_position() const noexcept { return p_ref_E_; }
  double reference_heading() const noexcept { return psi_ref_; }

 private:
  Eigen::Vector4d accelerations(const Measurement& m, double dt, double forward_speed) noexcept;
  Eigen::Vector2d horizontal_acceleration(const Measurement& m, const Eigen::Vector3d& v_E, double dt) noexcept;

  Gains g_;
  Plan plan_;
  model::ControlRanges ranges_;
  Targets targets_;
  bool engaged_ = false;
  double t_engage_ = 0.0, t_last_ = 0.0;
  model::PilotControls u_engage_;
  Eigen::Vector3d p_ref_E_ = Eigen::Vector3d::Zero();
  double psi_ref_ = 0.0, phi_ref_ = 0.0, theta_ref_ = 0.0;
  double int_heading_ = 0.0, int_altitude_ = 0.0;
  Eigen::Vector2d int_position_H_ = Eigen::Vector2d::Zero();
};

// Wraps an angle to (-pi, pi].
double wrap_pi(double angle_rad) noexcept;

}  // namespace helix::autopilot
