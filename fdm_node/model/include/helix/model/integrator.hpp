// The one integrator of the model state: classical fixed-step Runge-Kutta 4 on model.hpp's derivatives().
// Nothing else in the code base integrates state (DESIGN.md §2).
#pragma once

#include "helix/model/model.hpp"

#include <utility>

namespace helix::model {

// The default RK4 step of fdm_node, helix-analyze simulate and the autopilot's closed loop: one step per
// 100 Hz frame. Evidence (README "Integration step"): with Pitt-Peters or uniform inflow the fastest mode of
// every shipped configuration is the Puma's tail-rotor inflow in hover, -168 1/s, stable up to 16.6 ms;
// over 10 s doublet and 3-2-1-1 responses 10 ms differs from 1 ms by at most 2.5e-5 m/s and 1.9e-4 rad/s.
// Faster modes (Peters-He of high radial order) are refused by analysis::check_integration_step.
inline constexpr double kDefaultStep_s = 0.010;

// Classical RK4 on any x_dot = f(x, t) with a vector-like state (Eigen vectors): the scheme itself, shared by
// rk4_step and by the small closed-form ODE tests (Butcher 1987; Press et al., Numerical Recipes, eq. 17.1.3).
template <class State, class F>
State rk4_generic(F&& f, const State& x, double t, double dt) {
  const State k1 = f(x, t);
  const State k2 = f(State(x + (0.5 * dt) * k1), t + 0.5 * dt);
  const State k3 = f(State(x + (0.5 * dt) * k2), t + 0.5 * dt);
  const State k4 = f(State(x + dt * k3), t + dt);
  return State(x + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4));
}

// One RK4 step x(t) -> x(t + dt) (Butcher 1987; Press et al., Numerical Recipes, eq. 17.1.3). After the
// step, the attitude quaternion is renormalized to unit length. This is a projection back onto the
// constraint manifold |q| = 1 that the exact solution satisfies (RK4 drifts off it by O(dt^5) per step);
// it carries no information between steps and no hidden state, so the step stays a pure function of x.
// Non-finite derivatives are not filtered: check the result with check_state().
StateVector rk4_step(const Model& model, const StateVector& x, const Inputs& u, const Environment& env,
                     double t, double dt, const EvalOptions& options = {});

// True when every entry of x is finite (no NaN, no +-inf).
bool all_finite(const StateVector& x);

// Result of checking a state: finite, or the index of the first entry that is not (-1 when all finite).
struct StepCheck {
  bool finite = true;
  int first_bad_index = -1;
};
StepCheck check_state(const StateVector& x);

// Renormalizes the quaternion entries of x in place (no-op for a zero quaternion). Used by rk4_step.
void normalize_quaternion(StateVector& x);

}  // namespace helix::model
