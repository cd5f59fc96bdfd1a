// Newton solver on analytic systems with known roots (newton.hpp).
#include "helix/analysis/newton.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace helix::analysis {
namespace {

// Root accuracy requested from the solver and checked on x: the solver's residual tolerance 1e-12 with
// O(1) Jacobians puts x within ~1e-12 of the root; 1e-9 leaves room for conditioning.
constexpr double kRootTolerance = 1e-9;

TEST(Newton, LinearSystemInOneStep) {
  MatX A(3, 3);
  A << 4, 1, 0, 1, 3, 1, 0, 1, 2;
  VecX b(3);
  b << 1, 2, 3;
  const VecX expected = A.lu().solve(b);
  NewtonOptions o;
  o.tolerance = 1e-12;
  const NewtonResult r = solve_newton([&](const VecX& x) -> VecX { return A * x - b; }, VecX::Zero(3), o);
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_LE(r.iterations, 2);  // exact up to the FD Jacobian's rounding
  EXPECT_LT((r.x - expected).norm(), kRootTolerance);
}

TEST(Newton, RosenbrockGradientRoot) {
  // Rosenbrock residual form r = (10 (y - x^2), 1 - x): root (1, 1), a curved valley that needs damping.
  auto f = [](const VecX& v) -> VecX {
    VecX r(2);
    r << 10.0 * (v[1] - v[0] * v[0]), 1.0 - v[0];
    return r;
  };
  NewtonOptions o;
  o.tolerance = 1e-12;
  const NewtonResult r = solve_newton(f, (VecX(2) << -1.2, 1.0).finished(), o);
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_NEAR(r.x[0], 1.0, kRootTolerance);
  EXPECT_NEAR(r.x[1], 1.0, kRootTolerance);
}

TEST(Newton, TranscendentalWithScales) {
  // x = cos(x) scaled by 1e-3 in the variable and 1e3 in the residual: scaling must not change the root.
  auto f = [](const VecX& v) -> VecX { return VecX::Constant(1, 1e3 * (std::cos(v[0] * 1e3) - v[0] * 1e3)); };
  NewtonOptions o;
  o.tolerance = 1e-12;
  o.variable_scale = VecX::Constant(1, 1e-3);
  o.residual_scale = VecX::Constant(1, 1e3);
  const NewtonResult r = solve_newton(f, VecX::Zero(1), o);
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_NEAR(r.x[0] * 1e3, 0.7390851332151607, kRootTolerance);
}

TEST(Newton, FreeVariableIsReportedAndHeld) {
  // Three unknowns, the third moves no residual (a control the configuration does not have).
  auto f = [](const VecX& v) -> VecX {
    VecX r(3);
    r << v[0] + v[1] - 3.0, v[0] - v[1] - 1.0, std::sin(v[0]) - std::sin(2.0);
    return r;
  };
  NewtonOptions o;
  o.tolerance = 1e-12;
  const NewtonResult r = solve_newton(f, (VecX(3) << 0.0, 0.0, 0.7).finished(), o);
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_NEAR(r.x[0], 2.0, kRootTolerance);
  EXPECT_NEAR(r.x[1], 1.0, kRootTolerance);
  EXPECT_DOUBLE_EQ(r.x[2], 0.7);
  ASSERT_EQ(r.free_variables.size(), 1u);
  EXPECT_EQ(r.free_variables[0], 2);
}

TEST(Newton, ReportsFailureWithoutRoot) {
  // x^2 + 1 = 0 has no real root: the solver must stop and say so, not loop or claim success.
  auto f = [](const VecX& v) -> VecX { return VecX::Constant(1, v[0] * v[0] + 1.0); };
  const NewtonResult r = solve_newton(f, VecX::Constant(1, 0.5));
  EXPECT_FALSE(r.converged);
  EXPECT_FALSE(r.message.empty());
  EXPECT_GE(r.residual_max_scaled, 1.0);
  EXPECT_EQ(r.worst_residual, 0);
}

TEST(Newton, ChordReuseConvergesWithFewerJacobians) {
  // A mildly nonlinear 4x4 system: the reused Jacobian must reach the same root.
  auto f = [](const VecX& v) -> VecX {
    VecX r(4);
    for (int i = 0; i < 4; ++i) r[i] = 3.0 * v[i] + 0.1 * std::sin(v[(i + 1) % 4]) - (i + 1.0);
    return r;
  };
  NewtonOptions full;
  full.tolerance = 1e-12;
  NewtonOptions chord = full;
  chord.reuse_jacobian_below_ratio = 0.5;
  const NewtonResult a = solve_newton(f, VecX::Zero(4), full);
  const NewtonResult b = solve_newton(f, VecX::Zero(4), chord);
  ASSERT_TRUE(a.converged && b.converged);
  EXPECT_LT((a.x - b.x).norm(), kRootTolerance);
  EXPECT_LT(b.evaluations, a.evaluations);
}

// A variable scale so small that its finite-difference step is lost in round-off (a denormal control
// range made it so): the Jacobian column would be 0/0. The solve ends with a message naming the column
// instead of handing NaN to the SVD (whose solve() then read uninitialised memory).
TEST(Newton, StepLostInRoundOffEndsWithMessage) {
  auto f = [](const VecX& v) -> VecX {
    VecX r(2);
    r << v[0] - 1.0, v[1] - 2.0;
    return r;
  };
  NewtonOptions o;
  o.variable_scale = VecX::Ones(2);
  o.variable_scale[1] = 2.5e-321;
  const NewtonResult r = solve_newton(f, VecX::Zero(2), o);
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.message.find("Jacobian column 1 is not finite"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("lost in round-off"), std::string::npos) << r.message;
}

// A residual that is finite at the iterate but not beside it: the same end, no SVD of NaN.
TEST(Newton, NonFiniteResidualBesideTheIterateEndsWithMessage) {
  auto f = [](const VecX& v) -> VecX {
    VecX r(1);
    r << (v[0] == 0.0 ? 1.0 : std::numeric_limits<double>::quiet_NaN());
    return r;
  };
  const NewtonResult r = solve_newton(f, VecX::Zero(1), {});
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.message.find("Jacobian column 0 is not finite"), std::string::npos) << r.message;
}

// A reused Jacobian that is not finite is replaced by a fresh one, and the solve still converges.
TEST(Newton, NonFiniteInitialJacobianIsRecomputed) {
  auto f = [](const VecX& v) -> VecX { return VecX::Constant(1, 2.0 * v[0] - 1.0); };
  const MatX bad = MatX::Constant(1, 1, std::numeric_limits<double>::quiet_NaN());
  NewtonOptions o;
  o.initial_jacobian = &bad;
  o.tolerance = 1e-12;
  const NewtonResult r = solve_newton(f, VecX::Zero(1), o);
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_NEAR(r.x[0], 0.5, kRootTolerance);
}

}  // namespace
}  // namespace helix::analysis
