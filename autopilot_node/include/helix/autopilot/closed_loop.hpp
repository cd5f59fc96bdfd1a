// Offline closed loop: the Controller flying the model through model::rk4_step, no DDS, faster than real time.
// Used to tune the gains and by the tests (tests/autopilot).
#pragma once

#include <string>
#include <vector>

#include "helix/autopilot/controller.hpp"
#include "helix/common/input_script.hpp"
#include "helix/model/integrator.hpp"
#include "helix/model/model.hpp"

namespace helix::autopilot {

struct ClosedLoopOptions {
  double duration_s = 30.0;
  double integration_step_s = model::kDefaultStep_s;  // the fdm_node default RK4 step
  double controller_period_s = 0.02;  // 50 Hz, a whole multiple of the step
  // Controls the "pilot" held before engagement (the FDM's controls in effect at handover).
  model::PilotControls controls_before;
  // Disturbance: body velocity added to the initial state (e.g. a gust-like kick), m/s.
  Eigen::Vector3d initial_velocity_offset_B = Eigen::Vector3d::Zero();
};

struct ClosedLoopResult {
  bool finite = true;
  double max_horizontal_error_m = 0.0;  // from the engagement position
  double max_altitude_error_m = 0.0;
  double max_heading_error_rad = 0.0;
  double max_attitude_rad = 0.0;         // max |phi - phi_0|, |theta - theta_0|
  double max_control_step = 0.0;         // largest change of any control between controller updates
  double final_horizontal_error_m = 0.0;
  double final_ground_speed_mps = 0.0;   // horizontal speed at the end (airspeed hold; no wind)
  model::PilotControls first_controls;   // the first command after engagement
};

// A flight from the ground (analysis/ground_start.hpp's ground trim): the pilot's script (offsets around the
// ground controls, helix/common/input_script.hpp) until the aircraft lifts off, then the controller engaged
// there (its altitude profile flies the rest: climb, descent, landing); the gear, crash limits and brakes of
// the model throughout, as in fdm_node.
struct TakeOffOptions {
  double duration_s = 80.0;
  double integration_step_s = model::kDefaultStep_s;
  double controller_period_s = 0.02;
  std::vector<script::Input> pilot_script;
  model::Environment env;
};

struct TakeOffResult {
  bool ok = true;               // no crash, finite
  std::string message;          // the crash, or a non-finite state
  double lift_off_s = -1.0;     // when the last contact left the ground (the controller engaged)
  double touchdown_s = -1.0;    // the first contact after lift-off
  double max_height_m = 0.0;    // of the CG above its height on the pad
  double max_attitude_rad = 0.0;  // largest |phi|, |theta| in the air
  double touchdown_sink_mps = 0.0;
  bool ends_on_ground = false;  // every contact on the ground at the end
  int final_contacts = 0;       // contacts on the ground at the end
  double final_collective = 0.0;
  double final_speed_mps = 0.0;
};

TakeOffResult fly_take_off(const model::Model& m, const model::StateVector& x_ground, const model::Inputs& u_ground,
                           Controller& controller, const TakeOffOptions& options);

// Flies `x0` (e.g. a trimmed hover state) with the controller engaged at t = 0.
ClosedLoopResult fly(const model::Model& m, const model::StateVector& x0, Controller& controller,
                     const ClosedLoopOptions& options);

// The controller's measurement of a model state (what the FDM would publish in VehicleState).
Measurement measure(const model::StateVector& x, double t, const model::PilotControls& in_effect);

}  // namespace helix::autopilot
