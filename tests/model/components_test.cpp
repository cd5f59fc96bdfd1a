// Stateless components and geometry against hand calculations: blade stations, twist variants, tail rotor
// closed form and momentum fixed point, stabilizer lift slope and loads, fuselage drag and Munk moment.
#include "model_test_support.hpp"

#include "helix/model/airfoil.hpp"
#include "helix/model/blade_geometry.hpp"
#include "helix/model/fast_math.hpp"
#include "helix/model/fuselage.hpp"
#include "helix/model/stabilizer.hpp"
#include "helix/model/tail_rotor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace helix::model::test {
namespace {

constexpr double kRoundingTol = 1e-12;  // hand formulas evaluated with the same doubles

TEST(FastMath, Atan2MatchesLibmOverAllQuadrants) {
  double worst = 0.0;
  for (int i = 0; i <= 100000; ++i) {
    const double a = -std::numbers::pi + 2.0 * std::numbers::pi * i / 100000.0;
    for (double r : {1e-6, 1.0, 300.0}) {
      double e = std::abs(fast_atan2(r * std::sin(a), r * std::cos(a)) - std::atan2(r * std::sin(a), r * std::cos(a)));
      if (e > std::numbers::pi) e = std::abs(e - 2.0 * std::numbers::pi);  // +-pi are the same angle
      worst = std::max(worst, e);
    }
  }
  EXPECT_LT(worst, kFastAtan2MaxError_rad);
  // The degree-7 Chebyshev series itself: 2.7e-13 measured in fast_math.hpp; 1e-12 leaves room for the
  // rounding of the octant reduction.
  EXPECT_LT(worst, 1e-12);
  EXPECT_EQ(fast_atan2(0.0, 1.0), 0.0);
  EXPECT_EQ(fast_atan2(0.0, 0.0), 0.0);
  EXPECT_TRUE(std::isnan(fast_atan2(std::nan(""), 1.0)));
  EXPECT_TRUE(std::isnan(fast_atan2(1.0, std::numeric_limits<double>::infinity())));
}

// The blade element's U and 1/U come from fast_polar beside its angle: the rounded square root and
// reciprocal of x^2 + y^2 (kSquareRoot) or fast_rsqrt's Newton steps (kNewton), within a few ulp of
// std::hypot over the speeds of a rotor and far beyond.
TEST(FastMath, PolarNormAndInverseNormMatchHypot) {
  double worst_norm = 0.0, worst_inv = 0.0, worst_newton = 0.0, worst_angle = 0.0;
  for (int i = 0; i <= 20000; ++i) {
    const double a = -std::numbers::pi + 2.0 * std::numbers::pi * i / 20000.0;
    for (double r : {1e-9, 1e-3, 1.0, 231.0, 1e6}) {
      const double x = r * std::cos(a), y = r * std::sin(a);
      double norm = -1.0, inv_norm = -1.0;
      fast_polar(y, x, norm, inv_norm);
      const double h = std::hypot(x, y);
      worst_norm = std::max(worst_norm, std::abs(norm - h) / h);
      worst_inv = std::max(worst_inv, std::abs(inv_norm * h - 1.0));
      double norm_n = -1.0, inv_n = -1.0;
      const double angle_n = fast_polar<PolarNorm::kNewton>(y, x, norm_n, inv_n);
      worst_newton = std::max({worst_newton, std::abs(norm_n - h) / h, std::abs(inv_n * h - 1.0)});
      worst_angle = std::max(worst_angle, std::abs(angle_n - fast_polar(y, x, norm, inv_norm)));
    }
  }
  EXPECT_LT(worst_newton, kFastRsqrtMaxRelError + 4 * std::numeric_limits<double>::epsilon());
  EXPECT_EQ(worst_angle, 0.0);  // the angle does not depend on the form of the norm
  EXPECT_LT(worst_norm, 4 * std::numeric_limits<double>::epsilon());
  EXPECT_LT(worst_inv, 4 * std::numeric_limits<double>::epsilon());
  double norm = -1.0, inv_norm = -1.0;
  EXPECT_EQ(fast_polar(0.0, 0.0, norm, inv_norm), 0.0);
  EXPECT_EQ(norm, 0.0);
  EXPECT_EQ(inv_norm, 0.0);
  fast_polar(3.0, -4.0, norm, inv_norm);
  EXPECT_EQ(norm, 5.0);
  EXPECT_EQ(inv_norm, 0.2);
  EXPECT_EQ(fast_polar<PolarNorm::kNewton>(0.0, 0.0, norm, inv_norm), 0.0);
  EXPECT_EQ(norm, 0.0);
  EXPECT_EQ(inv_norm, 0.0);
}

TEST(BladeGeometry, EqualAnnuliHaveEqualArea) {
  const BladeParams b = puma_main_rotor().blade;
  const BladeStations s = make_blade_stations(b, 7.5);
  ASSERT_EQ(s.count, 15);
  const double area = (7.5 * 7.5 - 1.45 * 1.45) / 15.0;  // per element, / pi
  double r_lo = 1.45, total_dr = 0.0;
  for (int i = 0; i < s.count; ++i) {
    const double r_hi = r_lo + s.dr_m[i];
    EXPECT_NEAR(r_hi * r_hi - r_lo * r_lo, area, 1e-9) << i;
    EXPECT_NEAR(s.r_m[i] * s.r_m[i], 0.5 * (r_lo * r_lo + r_hi * r_hi), 1e-9) << i;
    total_dr += s.dr_m[i];
    r_lo = r_hi;
  }
  EXPECT_NEAR(total_dr, 7.5 - 1.45, 1e-12);
}

TEST(BladeGeometry, TwistVariants) {
  BladeParams b = puma_main_rotor().blade;
  b.twist_rad = -0.2;
  const double R = 7.5, rc = 1.45, r = 5.0;
  b.twist_variant = TwistVariant::Linear;
  b.twist_start = TwistStart::Centre;
  EXPECT_NEAR(blade_twist_rad(b, R, r), -0.2 * r / R, kRoundingTol);
  b.twist_start = TwistStart::Cuff;
  EXPECT_NEAR(blade_twist_rad(b, R, r), -0.2 * (r - rc) / (R - rc), kRoundingTol);
  EXPECT_EQ(blade_twist_rad(b, R, 1.0), 0.0);  // inboard of the cuff: no twist
  b.twist_variant = TwistVariant::Quadratic;
  EXPECT_NEAR(blade_twist_rad(b, R, r), -0.2 * std::pow((r - rc) / (R - rc), 2), kRoundingTol);
  b.twist_variant = TwistVariant::Sqrt;
  b.twist_start = TwistStart::Centre;
  EXPECT_NEAR(blade_twist_rad(b, R, r), -0.2 * std::sqrt(r / R), kRoundingTol);
  EXPECT_NEAR(blade_twist_rad(b, R, R), -0.2, kRoundingTol);
}

TEST(TailRotor, ClosedFormThrustInHover) {
  const TailRotorParams t = puma_params().tail_rotors[0];
  const double th = 0.15, lam = 0.04, rho = 1.225;
  const TailRotorResult res = tail_rotor_evaluate(t, th, lam, Vec3::Zero(), rho);
  const double sigma = 5 * 0.18 / (std::numbers::pi * 1.56);
  const double ct = 0.5 * 5.7 * sigma * (th / 3.0 - lam / 2.0);
  const double tip = t.speed_rad_s * 1.56, area = std::numbers::pi * 1.56 * 1.56;
  EXPECT_NEAR(res.thrust_coefficient, ct, kRoundingTol);
  EXPECT_NEAR(res.thrust_N, t.blockage_factor * ct * rho * area * tip * tip, 1e-9);
  EXPECT_NEAR(res.force_B.y(), -res.thrust_N, 1e-9);
  EXPECT_NEAR(res.inflow_dot, (ct / (2.0 * lam) - lam) / 0.024, 1e-9);
}

TEST(TailRotor, SteadyInflowIsMomentumTheory) {
  const TailRotorParams t = puma_params().tail_rotors[0];
  // Fixed point of lambda_dot = 0 by bisection: lambda = sqrt(C_T / 2) (hover, Glauert).
  double lo = 1e-4, hi = 0.3;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (tail_rotor_evaluate(t, 0.2, mid, Vec3::Zero(), 1.225).inflow_dot > 0.0 ? lo : hi) = mid;
  }
  const TailRotorResult res = tail_rotor_evaluate(t, 0.2, lo, Vec3::Zero(), 1.225);
  EXPECT_NEAR(lo, std::sqrt(res.thrust_coefficient / 2.0), 1e-9);
}

TEST(TailRotor, ClimbAlongThrustReducesThrust) {
  const TailRotorParams t = puma_params().tail_rotors[0];
  const double hover = tail_rotor_evaluate(t, 0.2, 0.05, Vec3::Zero(), 1.225).thrust_N;
  const double climb = tail_rotor_evaluate(t, 0.2, 0.05, 5.0 * t.thrust_axis_B, 1.225).thrust_N;
  EXPECT_LT(climb, hover);
}

TEST(Stabilizer, FiniteWingLiftSlopeAndSmallAngleLift) {
  const StabilizerParams h = puma_params().stabilizers[1];
  const double a = finite_wing_lift_slope(6.0, 4.5);
  EXPECT_NEAR(a, 6.0 / (1.0 + 6.0 / (std::numbers::pi * 4.5)), kRoundingTol);
  // Horizontal fin (frame rotated 180 deg about x, lift along +z_B of the stabilizer's -z): level flight at
  // 40 m/s with a small downward air velocity component relative to the fin.
  const AirfoilParams af = finite_wing_airfoil(h);
  const Vec3 v_air(40.0, 0.0, 1.0);
  const SurfaceLoads l = stabilizer_loads(h, make_airfoil_kernel(af), v_air, 1.225);
  const Vec3 v_S = h.frame.R_BF.transpose() * v_air;
  const double alpha = std::atan2(v_S.z(), v_S.x());
  const AirfoilCoefficients c = airfoil_coefficients(af, alpha);
  const double q = 0.5 * 1.225 * (v_S.x() * v_S.x() + v_S.z() * v_S.z()) * h.area_m2;
  EXPECT_NEAR(c.cl, a * alpha, 1e-9);
  // Lift normal to the flow: its component along the flow is zero, drag zero (cd = 0 in the config).
  EXPECT_NEAR(l.force_B.dot(v_air), 0.0, 1e-9 * q);
  EXPECT_NEAR(l.force_B.norm(), q * std::abs(c.cl), 1e-9 * q);
  // w > 0: the fin moves down relative to the air, the air comes from below, the lift is up (-z_B).
  EXPECT_LT(l.force_B.z(), 0.0);
}

TEST(Fuselage, FlatPlateDragAndMunkMoment) {
  const FuselageParams f = puma_params().fuselages[0];
  const Vec3 v(50.0, 3.0, 4.0);
  const SurfaceLoads l = fuselage_loads(f, v, 1.225);
  const double V = v.norm(), q = 0.5 * 1.225 * V * V;
  EXPECT_NEAR(l.force_B.x(), -0.5 * 1.225 * 1.8 * V * 50.0, 1e-9);
  EXPECT_NEAR(l.force_B.y(), -0.5 * 1.225 * 7.9 * V * 3.0, 1e-9);
  EXPECT_NEAR(l.force_B.z(), -0.5 * 1.225 * 5.0 * V * 4.0, 1e-9);
  const double alpha = std::atan2(4.0, 50.0), beta = std::asin(3.0 / V);
  EXPECT_NEAR(l.moment_B.y(), q * 0.83 * 6.11 * std::sin(2.0 * alpha), 1e-9);
  EXPECT_NEAR(l.moment_B.z(), -q * 0.83 * 6.11 * std::sin(2.0 * beta), 1e-9);
  EXPECT_EQ(l.moment_B.x(), 0.0);
}

}  // namespace
}  // namespace helix::model::test
