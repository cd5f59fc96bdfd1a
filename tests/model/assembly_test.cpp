// The assembled model: determinism, non-finite input safety, free fall with all aerodynamics off (blade
// inertia consistent with the rigid-body mass), rotor pitch damping sign, RK4 step convergence.
#include "model_test_support.hpp"

#include "helix/model/mixing.hpp"
#include "helix/model/rigid_body.hpp"
#include "helix/model/rotor.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

namespace helix::model::test {
namespace {

// Free fall: gravity only, evaluated in double precision: 1e-9 m/s^2.
constexpr double kFreeFallTol_mps2 = 1e-9;
// RK4 step convergence over 10 s of free (untrimmed, yawing) flight near hover, at the default step
// (kDefaultStep_s = 10 ms) against half of it. Measured (Puma): 4 ms vs 2 ms: |dv| 8e-9 m/s, |dw| 9e-10
// rad/s, |d euler| 4e-9 rad; 2 ms vs 1 ms: 2.4e-10, 2e-12, 2e-11 (ratio >= 16 of a 4th-order method), so
// 10 ms vs 5 ms extrapolates to ~2e-6 m/s, 2e-7 rad/s, 1e-6 rad; the tolerances are 10x that: a piloted
// response is resolved far better than the model's fidelity (step study in the README: 10 ms differs from
// 1 ms by <= 2.5e-5 m/s and 1.9e-4 rad/s in 10 s of doublet and 3-2-1-1 responses).
constexpr double kConvergenceTol_mps = 2e-5;
constexpr double kConvergenceTol_rad_s = 2e-6;
constexpr double kConvergenceTol_rad = 1e-5;

Params vacuum_puma() {
  Params p = puma_params();
  auto zero = [](AirfoilParams& a) {
    a.cl_alpha_per_rad = a.cd0 = a.cd1_per_rad = a.cd2_per_rad2 = a.cm0 = 0.0;
    a.cl_A = a.cm_B = a.cm_C = a.cd_D = a.cd_E = 0.0;
  };
  zero(p.rotors[0].blade.airfoil);
  for (auto& s : p.stabilizers) zero(s.airfoil);
  for (auto& f : p.fuselages) f.f0x_m2 = f.f0y_m2 = f.f0z_m2 = f.K = 0.0;
  for (auto& t : p.tail_rotors) t.lift_curve_slope_per_rad = 0.0;
  return p;
}

TEST(Assembly, DeterministicAtFixedState) {
  const Model m = make_model(puma_params());
  const StateVector x = make_state(m, Vec3(0, 0, -300), 0.05, 0.02, 0.3, Vec3(20, 1, 0.5), Vec3(0.01, 0.02, -0.01));
  Inputs u;
  u.pilot = {0.55, 0.1, -0.1, 0.05};
  const StateVector a = derivatives(m, x, u, {}, 0.0);
  const StateVector b = derivatives(m, x, u, {}, 0.0);
  for (int i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << i;  // bitwise
}

TEST(Assembly, NonFiniteStateDoesNotCrash) {
  const Model m = make_model(puma_params());
  StateVector x = make_state(m, Vec3(0, 0, -300), 0.0, 0.0, 0.0, Vec3::Zero());
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    for (int i : {2, 3, 7, 11, m.layout.rotors[0].flap, m.layout.rotors[0].inflow, m.layout.tail_inflow[0]}) {
      StateVector y = x;
      y[i] = bad;
      const StateVector d = derivatives(m, y, Inputs{}, {}, 0.0);
      const StateVector next = rk4_step(m, y, Inputs{}, {}, 0.0, 0.002);
      EXPECT_FALSE(all_finite(d) && all_finite(next)) << "entry " << i;  // reported to the caller, no crash
    }
  }
}

TEST(Assembly, FreeFallWithAerodynamicsOff) {
  const Model m = make_model(vacuum_puma());
  const StateVector x = make_state(m, Vec3(0, 0, -300), 0.1, 0.2, 0.3, Vec3::Zero());
  Outputs out;
  const StateVector d = derivatives(m, x, Inputs{}, {}, 0.0, &out);
  const Mat3 R_EB = rotation_from_quaternion(x.segment<4>(3));
  const Vec3 g_B = R_EB.transpose() * Vec3(0, 0, kStandardGravity_mps2);
  // In free fall the blades feel no weight: no droop, no hub loads, the body accelerates at g.
  EXPECT_TRUE(vectors_near(d.segment<3>(7), g_B, kFreeFallTol_mps2));
  EXPECT_TRUE(vectors_near(d.segment<3>(10), Vec3::Zero(), kFreeFallTol_mps2));
  EXPECT_NEAR(d[m.layout.rotors[0].flap + 3], 0.0, kFreeFallTol_mps2);
}

TEST(Assembly, RotorPitchAndRollDampingAreNegative) {
  const Model m = make_model(puma_params());
  Inputs u;
  u.pilot.collective = 0.6;
  auto steady_moment = [&](const Vec3& w) {
    StateVector x = make_state(m, Vec3(0, 0, -100), 0.0, 0.0, 0.0, Vec3::Zero(), w);
    x = integrate_rotor_states(m, x, u, 4.0, 0.002);
    Outputs out;
    derivatives(m, x, u, {}, 0.0, &out);
    return out.rotors[0].loads.moment_B;
  };
  const Vec3 m0 = steady_moment(Vec3::Zero());
  EXPECT_LT(steady_moment(Vec3(0, 0.05, 0)).y() - m0.y(), 0.0);
  EXPECT_LT(steady_moment(Vec3(0.05, 0, 0)).x() - m0.x(), 0.0);
}

// The coupled body acceleration of derivatives() is a fixed point: re-evaluating the flap equations with
// it (hub kinematics rebuilt here independently, tilted shaft, hub off the CG, clockwise rotor) reproduces
// the rotor loads, flap accelerations and body accelerations. Rounding only: 1e-7 relative.
constexpr double kFixedPointTol = 1e-7;

TEST(Assembly, CoupledBodyAccelerationIsAFixedPoint) {
  const Model m = make_model(puma_params());
  const StateVector x0 = make_state(m, Vec3(0, 0, -300), 0.05, -0.04, 0.3, Vec3(35, 2, 1), Vec3(0.05, -0.03, 0.08));
  StateVector x = x0;
  for (int i = StateLayout::kBodySize; i < x.size(); ++i) x[i] += 0.01 * std::sin(1.7 * i);
  Inputs u;
  u.pilot = {0.55, 0.1, -0.2, 0.1};
  u.wind_E_mps = Vec3(2, -1, 0.5);
  Outputs out;
  const StateVector d = derivatives(m, x, u, {}, 0.0, &out);
  // Hub kinematics of the rotor with the body acceleration of d.
  const RotorParams& rotor = m.params.rotors[0];
  const bool mir = m.rotor_tables[0].mirrored;
  const Mat3 R_EB = rotation_from_quaternion(x.segment<4>(3));
  const Vec3 v = x.segment<3>(7), w = x.segment<3>(10), vd = d.segment<3>(7), wd = d.segment<3>(10);
  const Vec3 r = rotor.hub.p_BF_B - m.params.mass.cg_B;
  const Vec3 a_hub = vd + w.cross(v) + wd.cross(r) + w.cross(w.cross(r));
  const Mat3 R_HB = rotor.hub.R_BF.transpose();
  HubKinematics k;
  k.v_air_R = mirror_polar(R_HB * (v + w.cross(r) - R_EB.transpose() * u.wind_E_mps), mir);
  k.omega_R = mirror_axial(R_HB * w, mir);
  k.omega_dot_R = mirror_axial(R_HB * wd, mir);
  k.specific_force_R = mirror_polar(R_HB * (a_hub - R_EB.transpose() * Vec3(0, 0, kStandardGravity_mps2)), mir);
  const int f = m.layout.rotors[0].flap;
  const FlapState flap{x.segment<3>(f), x.segment<3>(f + 3)};
  RotorAero aero;
  rotor_aerodynamics(rotor, m.rotor_tables[0], rotor_control_pitch(rotor, u.pilot), flap,
                     x.data() + m.layout.rotors[0].inflow, k, out.density_kg_m3, aero);
  const RotorDynamics dyn = rotor_flap_dynamics(rotor, m.rotor_tables[0], flap, k, aero);
  // Rotor loads, flap accelerations, body accelerations.
  const Vec3 F = rotor.hub.R_BF * mirror_polar(dyn.force_R, mir);
  const Vec3 M = rotor.hub.R_BF * mirror_axial(dyn.moment_R, mir) + r.cross(F);
  EXPECT_TRUE(vectors_near(F, out.rotors[0].loads.force_B, kFixedPointTol * F.norm()));
  EXPECT_TRUE(vectors_near(M, out.rotors[0].loads.moment_B, kFixedPointTol * M.norm()));
  EXPECT_TRUE(vectors_near(dyn.beta_ddot, d.segment<3>(f + 3), kFixedPointTol * dyn.beta_ddot.norm()));
  const Vec3 F_total = out.total.force_B - out.rotors[0].loads.force_B + F;
  const Vec3 M_total = out.total.moment_B - out.rotors[0].loads.moment_B + M;
  const BodyDerivatives bd = rigid_body_derivatives(m.params.mass.mass_kg, m.params.mass.inertia_kgm2,
                                                    m.inertia_inv_kgm2, x.segment<4>(3), v, w, F_total, M_total);
  EXPECT_TRUE(vectors_near(bd.v_dot_B, vd, 1e-9));
  EXPECT_TRUE(vectors_near(bd.omega_dot_B, wd, 1e-9));
  // The test has teeth: without the coupling the accelerations differ by much more than the tolerance.
  EvalOptions off;
  off.rotor_body_acceleration_coupling = false;
  const StateVector d_off = derivatives(m, x, u, {}, 0.0, nullptr, off);
  EXPECT_GT((d_off.segment<6>(7) - d.segment<6>(7)).norm(), 1e-4);
  std::printf("coupling changes [v_dot, omega_dot] by %.3g\n", (d_off.segment<6>(7) - d.segment<6>(7)).norm());
}

StateVector fly(const Model& m, double dt, double duration) {
  StateVector x = make_state(m, Vec3(0, 0, -300), 0.0, 0.0, 0.0, Vec3(5.0, 0.0, 0.0));
  x = integrate_rotor_states(m, x, Inputs{{0.6, 0.0, 0.0, 0.3}}, 1.0, 0.001);  // settle rotor states first
  Inputs u{{0.6, 0.0, 0.0, 0.3}};
  const int n = static_cast<int>(duration / dt + 0.5);
  for (int i = 0; i < n; ++i) x = rk4_step(m, x, u, {}, i * dt, dt);
  return x;
}

TEST(Assembly, Rk4HalvingTheDefaultStepConverges) {
  const Model m = make_model(puma_params());
  const StateVector a = fly(m, kDefaultStep_s, 10.0);
  const StateVector b = fly(m, 0.5 * kDefaultStep_s, 10.0);
  ASSERT_TRUE(all_finite(a) && all_finite(b));
  std::printf("10 ms vs 5 ms after 10 s: |dv| %.3g m/s, |dw| %.3g rad/s, |d euler| %.3g rad\n",
              (a.segment<3>(7) - b.segment<3>(7)).cwiseAbs().maxCoeff(),
              (a.segment<3>(10) - b.segment<3>(10)).cwiseAbs().maxCoeff(),
              (euler_angles(a) - euler_angles(b)).cwiseAbs().maxCoeff());
  EXPECT_TRUE(vectors_near(a.segment<3>(7), b.segment<3>(7), kConvergenceTol_mps));
  EXPECT_TRUE(vectors_near(a.segment<3>(10), b.segment<3>(10), kConvergenceTol_rad_s));
  EXPECT_TRUE(vectors_near(euler_angles(a), euler_angles(b), kConvergenceTol_rad));
}

}  // namespace
}  // namespace helix::model::test
