// Test helpers for the flight model tests: isolated rotors, flap Jacobians, rotor-only integration with the
// body held fixed, a CompareMatrices-style vector check.
#pragma once

#include "puma_fixture.hpp"

#include "helix/model/integrator.hpp"
#include "helix/model/model.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace helix::model::test {

// A Params holding only the given rotor, hub at the CG, shaft vertical; body mass props of the Puma.
inline Params isolated_rotor_params(const RotorParams& rotor) {
  Params p = puma_params();
  p.rotors = {rotor};
  p.rotors[0].hub = Frame{};
  p.rotors[0].hub.p_BF_B = p.mass.cg_B;
  p.tail_rotors.clear();
  p.stabilizers.clear();
  p.fuselages.clear();
  return p;
}

// An "ideal" rotor for closed-form checks: no cutout, no hinge offset, no spring, constant chord, no twist,
// linear lift everywhere that matters (range +-12 deg), no drag, equal spacing, many segments.
inline RotorParams ideal_rotor(int segments = 100) {
  RotorParams r = puma_main_rotor();
  r.direction = RotationDirection::CounterClockwise;
  BladeParams& b = r.blade;
  b.discretization = Discretization::EqualSpacing;
  b.segments = segments;
  b.root_cutout_m = 0.0;
  b.hinge_offset_m = 0.0;
  b.flap_spring_Nm_per_rad = 0.0;
  b.twist_rad = 0.0;
  b.airfoil.cd0 = b.airfoil.cd1_per_rad = b.airfoil.cd2_per_rad2 = 0.0;
  r.inflow.kind = InflowKind::Uniform;
  r.inflow.max_harmonic = 0;
  r.inflow.max_radial_order = 1;
  r.inflow.state_count = 1;
  return r;
}

// Central-difference Jacobian of the derivatives of the states `idx` w.r.t. those states.
inline Eigen::MatrixXd state_jacobian(const Model& m, const StateVector& x, const Inputs& u, const EvalOptions& opt,
                                      const std::vector<int>& idx, double h = 1e-6) {
  const int n = static_cast<int>(idx.size());
  Eigen::MatrixXd J(n, n);
  for (int j = 0; j < n; ++j) {
    StateVector xp = x, xm = x;
    xp[idx[j]] += h;
    xm[idx[j]] -= h;
    const StateVector dp = derivatives(m, xp, u, {}, 0.0, nullptr, opt);
    const StateVector dm = derivatives(m, xm, u, {}, 0.0, nullptr, opt);
    for (int i = 0; i < n; ++i) J(i, j) = (dp[idx[i]] - dm[idx[i]]) / (2.0 * h);
  }
  return J;
}

// The same for the 6 flap states of rotor 0.
inline Eigen::Matrix<double, 6, 6> flap_jacobian(const Model& m, const StateVector& x, const Inputs& u,
                                                 const EvalOptions& opt, double h = 1e-6) {
  const int f = m.layout.rotors[0].flap;
  return state_jacobian(m, x, u, opt, {f, f + 1, f + 2, f + 3, f + 4, f + 5}, h);
}

// Integrates only the rotor and tail-rotor states with the body held fixed: classical RK4 on derivatives()
// with the body derivatives zeroed at every stage (a test harness, "the body on a sting"). The body does not
// accelerate, so the rotor equations run without the body-acceleration terms.
inline StateVector integrate_rotor_states(const Model& m, StateVector x, const Inputs& u, double duration_s,
                                          double dt_s, EvalOptions opt = {}) {
  opt.rotor_body_acceleration_coupling = false;
  auto f = [&](const StateVector& y) {
    StateVector d = derivatives(m, y, u, {}, 0.0, nullptr, opt);
    d.head<StateLayout::kBodySize>().setZero();
    return d;
  };
  const int steps = static_cast<int>(duration_s / dt_s + 0.5);
  for (int i = 0; i < steps; ++i) {
    const StateVector k1 = f(x);
    const StateVector k2 = f(x + 0.5 * dt_s * k1);
    const StateVector k3 = f(x + 0.5 * dt_s * k2);
    const StateVector k4 = f(x + dt_s * k3);
    x += dt_s / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return x;
}

// Prints both vectors on failure (Drake's CompareMatrices idea).
inline ::testing::AssertionResult vectors_near(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double tol) {
  if (a.size() != b.size()) return ::testing::AssertionFailure() << "size " << a.size() << " vs " << b.size();
  const double err = (a - b).cwiseAbs().maxCoeff();
  if (err <= tol) return ::testing::AssertionSuccess();
  Eigen::IOFormat fmt(Eigen::FullPrecision, 0, " ", "\n");
  return ::testing::AssertionFailure() << "max |a-b| = " << err << " > " << tol << "\na = "
                                       << a.transpose().format(fmt) << "\nb = " << b.transpose().format(fmt);
}

}  // namespace helix::model::test
