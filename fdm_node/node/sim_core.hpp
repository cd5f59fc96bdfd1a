// The node's simulation core (DUECA's model module without the I/O): owns the state, steps it with the
// one integrator, holds/advances/resets, and refuses non-finite or diverging states. No DDS here, so the
// frame body can be tested (and counted for allocations) on its own.
#pragma once

#include "helix/model/integrator.hpp"
#include "helix/model/model.hpp"

#include <array>
#include <cstdint>

namespace helix::node {

enum class SimMode { Hold, Advance };

struct SimTiming {
  double frame_period_s = 0.01;
  double integration_step_s = model::kDefaultStep_s;
  int steps_per_frame = 5;  // frame_period / integration_step, checked to be a whole number
};

// Bounds beyond which the state is called diverged (a helicopter in normal flight never reaches them).
struct DivergenceLimits {
  double max_speed_mps = 300.0;      // well above any helicopter's V_NE
  double max_rate_radps = 20.0;      // > 1100 deg/s
  double max_flap_rad = 1.0;         // 57 deg of flapping: far outside the rigid-blade model's validity
};

// The sample the node publishes, in model terms (the node converts it to helix_VehicleState).
// Every field of a sample finite (what may be published).
struct VehicleSample;
bool all_finite(const VehicleSample& s) noexcept;

struct VehicleSample {
  std::uint64_t frame = 0;
  double sim_time_s = 0.0;
  model::Vec3 p_E = model::Vec3::Zero();
  model::Vec3 euler = model::Vec3::Zero();
  model::Vec3 v_B = model::Vec3::Zero();
  model::Vec3 omega_B = model::Vec3::Zero();
  model::Vec3 accel_B = model::Vec3::Zero();
  double airspeed_mps = 0.0, altitude_m = 0.0;
  double height_agl_m = 0.0;       // altitude above the environment's ground elevation
  double rotor_speed_radps = 0.0;  // main (first) rotor speed
  std::array<double, 3> beta{};    // main rotor beta_0, beta_1c, beta_1s
  std::array<double, 3> lambda{};  // main rotor lambda_0, lambda_1c, lambda_1s (0 where absent)
  double lambda_0_tail = 0.0;
  model::PilotControls controls;
  double thrust_N = 0.0, torque_Nm = 0.0, power_W = 0.0;
};

class SimCore {
 public:
  SimCore(const model::Model& model, const model::Environment& env, const SimTiming& timing,
          const DivergenceLimits& limits = {});

  // A new trim: state and controls become the reset point, the state is reset to it, sim time kept.
  void set_trim(const model::StateVector& x_trim, const model::PilotControls& controls_trim);
  void reset_to_trim() noexcept;
  // A snapshot: the state and the frame counter (sim time = frame x frame period); the reset point is kept.
  void restore(const model::StateVector& x, std::uint64_t frame) noexcept;
  double frame_period_s() const noexcept { return timing_.frame_period_s; }
  void set_mode(SimMode mode) noexcept { mode_ = mode; }
  SimMode mode() const noexcept { return mode_; }

  // One frame: when advancing, steps_per_frame RK4 steps with the given controls, then the safety check.
  // On a non-finite or diverged state the last good state is kept, the mode becomes Hold and error() says
  // why. Returns false in that case. Allocation-free.
  bool step_frame(const model::PilotControls& controls) noexcept;

  // Advances the frame counter without integrating (sim time skipped after an overrun resynchronization
  // is NOT added: the counter is the simulated time). Kept for clarity of the contract.
  std::uint64_t frame() const noexcept { return frame_; }
  double sim_time_s() const noexcept { return static_cast<double>(frame_) * timing_.frame_period_s; }
  const model::StateVector& state() const noexcept { return x_; }
  const model::PilotControls& trim_controls() const noexcept { return trim_controls_; }
  const char* error() const noexcept { return error_.data(); }
  bool has_error() const noexcept { return error_[0] != '\0'; }
  void clear_error() noexcept { error_[0] = '\0'; }

  // Output sample for the current state (one evaluation of f for loads and accelerations). When any field
  // would be non-finite, `out` is left as it was (the last good sample) and false is returned: the node
  // never publishes a non-finite field.
  bool sample(const model::PilotControls& controls, VehicleSample& out) const noexcept;

 private:
  bool state_ok(const model::StateVector& x) noexcept;

  const model::Model& model_;
  model::Environment env_;
  SimTiming timing_;
  DivergenceLimits limits_;
  model::StateVector x_;
  model::StateVector x_trim_;
  model::PilotControls trim_controls_;
  SimMode mode_ = SimMode::Hold;
  std::uint64_t frame_ = 0;
  std::array<char, 160> error_{};
};

}  // namespace helix::node
