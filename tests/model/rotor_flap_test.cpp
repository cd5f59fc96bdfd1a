// Flap dynamics against closed forms: vacuum flap frequency, Lock-number damping, flapping due to body rates.
#include "model_test_support.hpp"

#include "helix/model/rotor.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <vector>

namespace helix::model::test {
namespace {

// Central differences with h = 1e-6 on a linear-in-state problem: relative error ~1e-8.
constexpr double kJacobianTol = 1e-6;
// Midpoint rule, 64 segments, on int r^3 dr (Lock number): relative error h^2/2 = 1.2e-4; plus the
// O(beta_dot^2) nonlinearity of the finite difference. 1e-3 relative.
constexpr double kLockTol = 1e-3;
// Zero-crossing period from RK4 samples at 1 ms with linear interpolation: ~1e-4 relative.
constexpr double kPeriodTol = 1e-3;

RotorParams vacuum(RotorParams r) {
  AirfoilParams& a = r.blade.airfoil;
  a.cl_alpha_per_rad = a.cd0 = a.cd1_per_rad = a.cd2_per_rad2 = a.cm0 = 0.0;
  a.cl_A = a.cm_B = a.cm_C = a.cd_D = a.cd_E = 0.0;
  return r;
}

std::vector<double> sorted_abs_imag(const Eigen::Matrix<double, 6, 6>& J) {
  const Eigen::VectorXcd ev = J.eigenvalues();
  std::vector<double> im;
  for (int i = 0; i < 6; ++i) im.push_back(std::abs(ev[i].imag()));
  std::sort(im.begin(), im.end());
  return im;
}

TEST(RotorFlap, VacuumFrequencyMatchesLambdaBeta) {
  const RotorParams r = vacuum(puma_main_rotor());
  const Model m = make_model(isolated_rotor_params(r));
  const StateVector x = make_state(m, Vec3::Zero(), 0.0, 0.0, 0.0, Vec3::Zero());
  EvalOptions opt;
  opt.rotor_body_acceleration_coupling = false;
  const auto J = flap_jacobian(m, x, Inputs{}, opt);
  // lambda_beta^2 = 1 + e S/I + K/(I Omega^2) = 1 + 0.3*256/1280 + 33032/(1280*28.3^2) for the Puma.
  const double om = r.nominal_speed_rad_s;
  const double lb = std::sqrt(1.0 + 0.3 * 256.0 / 1280.0 + 33032.0 / (1280.0 * om * om));
  EXPECT_NEAR(lb * lb, flap_frequency_ratio_squared(r), 1e-12);
  // Coning: beta_0_ddot = -lambda_beta^2 Omega^2 beta_0.
  EXPECT_NEAR(J(3, 0) / (-lb * lb * om * om), 1.0, kJacobianTol);
  // Non-rotating frame: collective +-lambda_beta Omega, cyclic +-(lambda_beta -+ 1) Omega.
  const std::vector<double> im = sorted_abs_imag(J);
  const double expected[6] = {(lb - 1) * om, (lb - 1) * om, lb * om, lb * om, (lb + 1) * om, (lb + 1) * om};
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(im[i] / expected[i], 1.0, kJacobianTol) << i;
}

TEST(RotorFlap, VacuumFreeResponsePeriod) {
  const RotorParams r = vacuum(puma_main_rotor());
  const Model m = make_model(isolated_rotor_params(r));
  StateVector x = make_state(m, Vec3::Zero(), 0.0, 0.0, 0.0, Vec3::Zero());
  const int f = m.layout.rotors[0].flap;
  x[f] = 0.02;
  const double dt = 0.001;
  std::vector<double> beta;
  for (int i = 0; i < 2000; ++i) {
    beta.push_back(x[f]);
    x = integrate_rotor_states(m, x, Inputs{}, dt, dt);
  }
  // Oscillation about the gravity droop: mean of the extremes; crossings by linear interpolation.
  const auto [lo, hi] = std::minmax_element(beta.begin(), beta.end());
  const double mid = 0.5 * (*lo + *hi);
  std::vector<double> t_cross;
  for (std::size_t i = 1; i < beta.size(); ++i) {
    const double a = beta[i - 1] - mid, b = beta[i] - mid;
    if (a * b < 0.0) t_cross.push_back(dt * (i - 1 + a / (a - b)));
  }
  ASSERT_GE(t_cross.size(), 10u);
  const double period = 2.0 * (t_cross.back() - t_cross.front()) / (t_cross.size() - 1);
  const double expected = 2.0 * std::numbers::pi / (std::sqrt(flap_frequency_ratio_squared(r)) * r.nominal_speed_rad_s);
  EXPECT_NEAR(period / expected, 1.0, kPeriodTol);
}

// Free body in vacuum (free fall, hub on the CG, shaft vertical): coning couples with heave. Blade
// I beta'' + I lb^2 Omega^2 beta = S a_z, body M a_z = N S beta'' give
// omega^2 = lb^2 Omega^2 / (1 - eps), eps = N S^2 / (I M). derivatives() solves the coupling exactly;
// the finite difference (h = 1e-6 on a linear problem) leaves ~1e-8.
constexpr double kTwoPassTol = 1e-6;

TEST(RotorFlap, VacuumConingCouplesWithHeaveOfAFreeBody) {
  const RotorParams r = vacuum(puma_main_rotor());
  const Model m = make_model(isolated_rotor_params(r));
  StateVector x = make_state(m, Vec3::Zero(), 0.0, 0.0, 0.0, Vec3::Zero());
  const int f = m.layout.rotors[0].flap;
  const double h = 1e-6;
  StateVector xp = x, xm = x;
  xp[f] += h;
  xm[f] -= h;
  const double k = (derivatives(m, xp, Inputs{}, {}, 0.0)[f + 3] - derivatives(m, xm, Inputs{}, {}, 0.0)[f + 3]) / (2 * h);
  const double om = r.nominal_speed_rad_s, lb2 = flap_frequency_ratio_squared(r);
  const double eps = 4.0 * 256.0 * 256.0 / (1280.0 * m.params.mass.mass_kg);
  EXPECT_NEAR(-k / (lb2 * om * om / (1.0 - eps)), 1.0, kTwoPassTol);
  EXPECT_GT(-k / (lb2 * om * om), 1.0 + 0.9 * eps);  // the coupling is really there
}

// Free body in vacuum with a stiff rotor (hub on the CG, shaft vertical, no hinge offset): the body and the
// rotor turn together, and the gyroscopic nutation of a body with spin angular momentum H = N I_beta Omega is
// omega_n = H / sqrt(Ixx Iyy) (Ixz = 0). The configured inertia is the whole aircraft's, the spinning blades
// included: derivatives() gives the body only the blades' flapping relative to it, through the coupled solve.
// Had it added the blades' inertia again (or taken it away), omega_n would be 14 % lower (or 21 % higher).
// Measured with K = 1e10 N m/rad (lambda_beta^2 = 1e4): 8.0948 against 8.0953 rad/s (the spring's finite
// stiffness; K = 1e7 gives 7.69).
TEST(RotorFlap, StiffRotorNutatesWithTheWholeAircraftsInertia) {
  RotorParams r = vacuum(puma_main_rotor());
  r.blade.hinge_offset_m = 0.0;
  r.blade.precone_rad = 0.0;
  r.blade.flap_spring_Nm_per_rad = 1e10;
  Params p = isolated_rotor_params(r);
  const double ixx = 9638.0, iyy = 33240.0;
  p.mass.inertia_kgm2 = Eigen::Vector3d(ixx, iyy, 25889.0).asDiagonal();
  const Model m = make_model(p);
  const StateVector x = make_state(m, Vec3::Zero(), 0.0, 0.0, 0.0, Vec3::Zero());
  // Jacobian over the body rates and the six flap states, with the coupling (free fall: nothing depends on
  // the attitude).
  const int f = m.layout.rotors[0].flap;
  std::vector<int> idx = {StateLayout::kRates, StateLayout::kRates + 1, StateLayout::kRates + 2};
  for (int i = 0; i < 6; ++i) idx.push_back(f + i);
  const Eigen::VectorXcd ev = state_jacobian(m, x, Inputs{}, EvalOptions{}, idx).eigenvalues();
  double slowest = 1e30;
  for (Eigen::Index i = 0; i < ev.size(); ++i)
    if (std::abs(ev[i].imag()) > 1e-3) slowest = std::min(slowest, std::abs(ev[i].imag()));
  const double H = r.blades * r.blade.flap_inertia_kgm2 * r.nominal_speed_rad_s;
  EXPECT_NEAR(slowest / (H / std::sqrt(ixx * iyy)), 1.0, 2e-4);
}

TEST(RotorFlap, LockNumberDamping) {
  // e = 0, K = 0, aero on, zero pitch and inflow: every flap mode decays at gamma Omega / 16.
  const RotorParams r = ideal_rotor(64);
  const Model m = make_model(isolated_rotor_params(r));
  StateVector x = make_state(m, Vec3::Zero(), 0.0, 0.0, 0.0, Vec3::Zero());
  x[m.layout.rotors[0].inflow] = 0.0;
  EvalOptions opt;
  opt.rotor_body_acceleration_coupling = false;
  const auto J = flap_jacobian(m, x, Inputs{}, opt, 1e-7);
  const double gamma = lock_number(r, 1.225), om = r.nominal_speed_rad_s;
  EXPECT_NEAR(J(3, 3) / (-gamma * om / 8.0), 1.0, kLockTol);
  const Eigen::VectorXcd ev = J.eigenvalues();
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(ev[i].real() / (-gamma * om / 16.0), 1.0, kLockTol) << ev[i];
}

// Steady flapping for body rates (p, q) in hover, e = 0, K = 0 (Padfield 2nd ed. §3.2.1, hover):
//   beta_1c = (16/gamma) q/Omega - p/Omega,   beta_1s = (16/gamma) p/Omega + q/Omega   (ccw rotor frame).
void check_rate_flapping(RotationDirection dir, double p, double q) {
  RotorParams r = ideal_rotor(64);
  r.direction = dir;
  const Model m = make_model(isolated_rotor_params(r));
  StateVector x = make_state(m, Vec3::Zero(), 0.0, 0.0, 0.0, Vec3::Zero(), Vec3(p, q, 0.0));
  x[m.layout.rotors[0].inflow] = 0.0;
  EvalOptions opt;
  opt.rotor_body_acceleration_coupling = false;
  const int f = m.layout.rotors[0].flap;
  // Newton on the (linear) flap equations.
  for (int it = 0; it < 2; ++it) {
    const auto J = flap_jacobian(m, x, Inputs{}, opt);
    const StateVector xd = derivatives(m, x, Inputs{}, {}, 0.0, nullptr, opt);
    x.segment<6>(f) -= J.lu().solve(xd.segment<6>(f));
  }
  const double gamma = lock_number(r, 1.225), om = r.nominal_speed_rad_s;
  const double b1c = 16.0 / gamma * q / om - p / om, b1s = 16.0 / gamma * p / om + q / om;
  const double scale = std::max(std::abs(b1c), std::abs(b1s));
  EXPECT_NEAR(x[f + 1], b1c, kLockTol * scale * 5);
  EXPECT_NEAR(x[f + 2], b1s, kLockTol * scale * 5);
}

TEST(RotorFlap, PitchRateFlappingCounterClockwise) { check_rate_flapping(RotationDirection::CounterClockwise, 0.0, 0.02); }
TEST(RotorFlap, RollRateFlappingCounterClockwise) { check_rate_flapping(RotationDirection::CounterClockwise, 0.02, 0.0); }
// A clockwise rotor's states are those of its mirror image: body (p, q) appear as (-p, q).
TEST(RotorFlap, PitchRateFlappingClockwise) { check_rate_flapping(RotationDirection::Clockwise, 0.0, 0.02); }

// The hub loads depend on the hub acceleration only through the flap accelerations, so their slope is
// loads_per_A * A_per_accel exactly (rotor.hpp). Checked against the change of rotor_flap_dynamics' loads
// when each of the six acceleration components changes by 1 (affine: no truncation error), at 10 stations
// (a scalar remainder in the station loops), with flapping, flap rates and body rates. The loads are O(1e5)
// and are differenced: 1e-9 of their size is rounding only. The yaw acceleration about the shaft does not
// move the flap equations, so it must not move the loads either; every other component does (by 1e2..1e4).
TEST(RotorFlap, HubLoadSlopesMatchTheChangeOfTheLoads) {
  RotorParams r = puma_main_rotor();
  r.azimuth_stations = 10;
  const RotorTables t = make_rotor_tables(r);
  FlapState flap;
  flap.beta << 0.06, 0.02, -0.015;
  flap.beta_dot << 0.01, -0.03, 0.02;
  HubKinematics kin;
  kin.v_air_R = Vec3(40.0, 2.0, 3.0);
  kin.omega_R = Vec3(0.05, -0.03, 0.02);
  kin.omega_dot_R = Vec3(0.1, 0.2, -0.1);
  kin.specific_force_R = Vec3(0.5, -0.3, -9.7);
  const double inflow[3] = {0.04, 0.01, -0.005};
  const Eigen::Vector3d theta(0.2, 0.01, -0.03);
  RotorAero aero;
  rotor_aerodynamics(r, t, theta, flap, inflow, kin, 1.225, aero);
  const RotorDynamics d0 = rotor_flap_dynamics(r, t, flap, kin, aero);
  const Eigen::Matrix<double, 6, 6> slope = d0.loads_per_A * d0.A_per_accel;
  const double tol = 1e-9 * (d0.force_R.norm() + d0.moment_R.norm());
  for (int j = 0; j < 6; ++j) {
    HubKinematics k1 = kin;
    if (j < 3) {
      k1.specific_force_R[j] += 1.0;
    } else {
      k1.omega_dot_R[j - 3] += 1.0;
    }
    const RotorDynamics d1 = rotor_flap_dynamics(r, t, flap, k1, aero);
    Eigen::Matrix<double, 6, 1> change;
    change << d1.force_R - d0.force_R, d1.moment_R - d0.moment_R;
    if (j < 5) {
      EXPECT_GT(change.norm(), 10.0) << j;  // the test has teeth
    } else {
      EXPECT_LT(change.norm(), tol);
    }
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(slope(i, j), change[i], tol) << i << ", " << j;
  }
}

}  // namespace
}  // namespace helix::model::test
