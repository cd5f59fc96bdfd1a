// Rotor speed as a state (drive_train.hpp): the rotor kernel at another speed is the similarity transform of
// the nominal one; at the nominal speed the degree of freedom changes nothing; an engine failure starts the
// rotor decelerating at -Q/I; the governor's load-step response is the critically damped closed form; the
// power limit lapses with the density; a failed engine is disengaged.
#include "model_test_support.hpp"

#include "helix/model/atmosphere.hpp"
#include "helix/model/drive_train.hpp"
#include "helix/model/rotor.hpp"

#include <cmath>

namespace helix::model::test {
namespace {

// The Puma of Appendix A with two engines and a governed drive train (data of config/ground_and_engines.xml).
Params puma_with_engines(bool dof) {
  Params p = puma_params();
  add_puma_engines(p, dof);
  return p;
}

// A hover-like state of the model with its drive train at the governed steady state for this state's load.
StateVector governed_state(const Model& m, const Inputs& u) {
  StateVector x = make_state(m, Vec3(0, 0, -300), 0.01, 0.03, 0.0, Vec3(20.0, 1.0, 0.5), Vec3(0.02, -0.01, 0.03));
  Outputs o;
  derivatives(m, x, u, {}, 0.0, &o);
  for (int k = 0; k < m.layout.engine_count; ++k) x[m.layout.engine_torque[static_cast<std::size_t>(k)]] = o.load_torque_Nm / 2.0;
  x[m.layout.governor] = o.load_torque_Nm;
  return x;
}

// Aerodynamic similarity: at k times the speed with every velocity (hub, body rates, flap rates, induced
// inflow: the inflow states are ratios to the NOMINAL tip speed, so they scale by k too) times k, the angles
// of attack are the same and every load is k^2 times the nominal one; so are the flap accelerations without
// gravity and without the flap spring and damper (structural terms, not scaled).
TEST(RotorSpeed, TheKernelAtAnotherSpeedIsTheSimilarityTransform) {
  RotorParams r = puma_main_rotor();
  r.blade.flap_spring_Nm_per_rad = r.blade.flap_damping_Nms_per_rad = 0.0;
  const RotorTables t = make_rotor_tables(r);
  const double k = 1.13;
  HubKinematics kin;
  kin.v_air_R = Vec3(25.0, -3.0, 2.0);
  kin.omega_R = Vec3(0.05, -0.02, 0.04);
  FlapState flap;
  flap.beta = Eigen::Vector3d(0.06, -0.02, 0.01);
  flap.beta_dot = Eigen::Vector3d(0.05, -0.1, 0.08);
  const double inflow[3] = {0.04, 0.01, -0.005};
  const Eigen::Vector3d theta(0.2, 0.03, -0.05);
  RotorAero nominal, fast;
  rotor_aerodynamics(r, t, theta, flap, inflow, kin, 1.1, nominal);
  HubKinematics kin_k = kin;
  kin_k.v_air_R *= k;
  kin_k.omega_R *= k;
  FlapState flap_k = flap;
  flap_k.beta_dot *= k;
  const double inflow_k[3] = {k * inflow[0], k * inflow[1], k * inflow[2]};
  rotor_aerodynamics(r, t, theta, flap_k, inflow_k, kin_k, 1.1, RotorSpeed{k * r.nominal_speed_rad_s, 0.0}, fast);
  // fast_math's U = sqrt(.) is not exactly scale invariant: relative 1e-12.
  constexpr double kTol = 1e-10;
  EXPECT_NEAR(fast.torque_Nm / nominal.torque_Nm, k * k, kTol);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(fast.force_R_total[i], k * k * nominal.force_R_total[i], kTol * nominal.force_R_total.norm());
    EXPECT_NEAR(fast.inflow_forcing[static_cast<std::size_t>(i)], k * k * nominal.inflow_forcing[static_cast<std::size_t>(i)],
                kTol * std::abs(nominal.inflow_forcing[0]));
  }
  // Stage 2 without gravity: the flap accelerations scale with k^2 as well.
  const RotorDynamics d0 = rotor_flap_dynamics(r, t, flap, kin, nominal);
  const RotorDynamics dk = rotor_flap_dynamics(r, t, flap_k, kin_k, fast, RotorSpeed{k * r.nominal_speed_rad_s, 0.0});
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(dk.beta_ddot[i], k * k * d0.beta_ddot[i], kTol * d0.beta_ddot.norm()) << i;
}

// The rotor speed state held at nominal with the engines at the load: every other derivative and output is
// today's (the model without the degree of freedom) to 1e-9 relative (the speed's derivative is the rounding
// of Q_E - Q_L, ~1e-16 of the torque).
TEST(RotorSpeed, HeldAtNominalEverythingIsAsWithoutTheDegreeOfFreedom) {
  const Model on = make_model(puma_with_engines(true)), off = make_model(puma_with_engines(false));
  ASSERT_EQ(on.layout.size, off.layout.size + 4);  // Omega, two engine torques, the governor
  Inputs u;
  u.pilot = {0.55, 0.1, -0.05, 0.2};
  const StateVector x_on = governed_state(on, u);
  const StateVector x_off = x_on.head(off.layout.size);
  Outputs o_on, o_off;
  const StateVector d_on = derivatives(on, x_on, u, {}, 0.0, &o_on), d_off = derivatives(off, x_off, u, {}, 0.0, &o_off);
  EXPECT_LT(std::abs(d_on[on.layout.rotor_speed]), 1e-12);
  for (int i = 0; i < off.layout.size; ++i) EXPECT_NEAR(d_on[i], d_off[i], 1e-9 * (1.0 + std::abs(d_off[i]))) << i;
  EXPECT_NEAR(o_on.rotors[0].thrust_N, o_off.rotors[0].thrust_N, 1e-9 * std::abs(o_off.rotors[0].thrust_N));
  EXPECT_NEAR(o_on.power_W, o_off.power_W, 1e-9 * o_off.power_W);
  EXPECT_DOUBLE_EQ(o_on.rotor_speed_rad_s, 28.3);
  EXPECT_NEAR(o_on.engine_power_W, o_on.load_torque_Nm * 28.3, 1e-9 * o_on.engine_power_W);
}

// Engine failure: both engines disengage at once, so at the first instant I_rotor Omega_dot = -Q_L with the
// rotor side's inertia alone: the blades, N_b (I_beta + 2 e S_beta + m e^2), and the rest (600 kg-m^2).
TEST(RotorSpeed, AfterAnEngineFailureTheRotorDeceleratesAtMinusQOverI) {
  const Params p = puma_with_engines(true);
  const Model m = make_model(p);
  Inputs u;
  u.pilot = {0.55, 0.0, 0.0, 0.1};
  const StateVector x = governed_state(m, u);
  for (EngineControls& e : u.engines) e.running = false;
  Outputs o;
  const StateVector d = derivatives(m, x, u, {}, 0.0, &o);
  const BladeParams& b = p.rotors[0].blade;
  const double I = 4.0 * (b.flap_inertia_kgm2 + 2.0 * b.hinge_offset_m * b.first_moment_kgm +
                          b.mass_kg * b.hinge_offset_m * b.hinge_offset_m) + 600.0;
  EXPECT_GT(o.load_torque_Nm, 1e4);
  EXPECT_NEAR(d[m.layout.rotor_speed], -o.load_torque_Nm / I, 1e-12 * o.load_torque_Nm / I);
  EXPECT_EQ(o.engine_torque_Nm, 0.0);
  // One engine out: the other keeps driving with its torque (and its inertia).
  u.engines[0].running = true;
  const StateVector d1 = derivatives(m, x, u, {}, 0.0, &o);
  const double I1 = I + 0.05 * 84.6 * 84.6;
  EXPECT_NEAR(d1[m.layout.rotor_speed], (x[m.layout.engine_torque[0]] - o.load_torque_Nm) / I1, 1e-9);
}

// The governor alone (engines 1000 times faster than the loop): a load step dQ from the governed state gives
// the speed error e(t) = (dQ / I) t exp(-t / tau_g), the critically damped closed form of drive_train.hpp;
// the droop peaks at t = tau_g with dQ tau_g / (I e), and the speed recovers (isochronous: no lasting error).
TEST(Governor, LoadStepResponseIsTheCriticallyDampedClosedForm) {
  Params p = puma_with_engines(true);
  for (EngineParams& e : p.engines) e.time_constant_s = 1e-3;
  const Model m = make_model(p);
  const DriveTrainModel& d = m.drive_train;
  const double I = d.rotor_inertia_kgm2 + d.engine_inertia_kgm2[0] + d.engine_inertia_kgm2[1];
  const double Q0 = 2.0e4, dQ = 4.0e3, tau = 1.0;
  DriveTrainState s;
  s.omega_rad_s = d.reference_speed_rad_s;
  s.engine_torque_Nm = {Q0 / 2.0, Q0 / 2.0};
  s.governor_Nm = Q0;
  const std::array<EngineControls, kMaxEngines> run{};
  // RK4 on the drive-train states at 0.1 ms (the 1 ms engine lag resolved).
  auto f = [&](const Eigen::Vector4d& y, double) {
    DriveTrainState z = s;
    z.omega_rad_s = y[0];
    z.engine_torque_Nm = {y[1], y[2]};
    z.governor_Nm = y[3];
    const DriveTrainResult r = drive_train_evaluate(d, p.engines, z, Q0 + dQ, 1.0, run, true);
    return Eigen::Vector4d(r.omega_dot, r.engine_torque_dot[0], r.engine_torque_dot[1], r.governor_dot);
  };
  Eigen::Vector4d y(s.omega_rad_s, s.engine_torque_Nm[0], s.engine_torque_Nm[1], s.governor_Nm);
  const double dt = 1e-4;
  double worst = 0.0, peak = 0.0, t_peak = 0.0;
  for (int i = 0; i <= 150000; ++i) {
    const double t = i * dt;
    const double e = d.reference_speed_rad_s - y[0];
    const double closed = dQ / I * t * std::exp(-t / tau);
    worst = std::max(worst, std::abs(e - closed));
    if (e > peak) peak = e, t_peak = t;
    y = rk4_generic(f, y, t, dt);
  }
  const double e_peak = dQ * tau / (I * std::exp(1.0));
  // The engine lag (1e-3 of tau) shifts the response by about that fraction.
  EXPECT_LT(worst, 3e-3 * e_peak);
  EXPECT_NEAR(peak, e_peak, 3e-3 * e_peak);
  EXPECT_NEAR(t_peak, tau, 5e-3);
  // After 15 tau_g the closed form is 15 e^-14 = 1.2e-5 of the peak: recovered, no lasting error.
  EXPECT_LT(std::abs(d.reference_speed_rad_s - y[0]), 1e-4 * e_peak);
}

// Power available P_max sigma^n; beyond it the engines saturate, and the governor's integral stays bounded
// (back-calculation); with the governor off the throttle sets the power between idle and the maximum.
TEST(Governor, PowerLimitLapseSaturationAndThrottle) {
  const Params p = puma_with_engines(true);
  const Model m = make_model(p);
  const DriveTrainModel& d = m.drive_train;
  const double sigma = isa(3000.0).density_kg_m3 / kIsaSeaLevelDensity_kg_m3;
  EXPECT_NEAR(engine_power_available(p.engines[0], sigma), 1175e3 * std::pow(sigma, 0.7), 1e-6);
  DriveTrainState s;
  s.omega_rad_s = 0.95 * d.reference_speed_rad_s;  // drooped
  s.governor_Nm = 1e6;                             // a demand far beyond the limit
  const std::array<EngineControls, kMaxEngines> run{};
  const DriveTrainResult r = drive_train_evaluate(d, p.engines, s, 0.0, sigma, run, true);
  const double q_max = engine_power_available(p.engines[0], sigma) / s.omega_rad_s;
  EXPECT_NEAR(r.engine_torque_dot[0], q_max / 0.2, 1e-6);  // towards the limit from zero torque
  EXPECT_LT(r.governor_dot, 0.0);                          // the integral winds back
  EXPECT_NEAR(r.power_available_W, 2.0 * engine_power_available(p.engines[0], sigma), 1e-6);
  std::array<EngineControls, kMaxEngines> idle{}, full{};
  idle[0].throttle = idle[1].throttle = 0.0;
  const double omega = d.reference_speed_rad_s;
  s.omega_rad_s = omega;
  EXPECT_NEAR(drive_train_evaluate(d, p.engines, s, 0.0, 1.0, idle, false).engine_torque_dot[0], 60e3 / omega / 0.2, 1e-6);
  EXPECT_NEAR(drive_train_evaluate(d, p.engines, s, 0.0, 1.0, full, false).engine_torque_dot[0], 1175e3 / omega / 0.2, 1e-6);
  // A failed engine spools down and transmits nothing.
  std::array<EngineControls, kMaxEngines> failed{};
  failed[0].running = failed[1].running = false;
  s.engine_torque_Nm = {1e4, 1e4};
  const DriveTrainResult f = drive_train_evaluate(d, p.engines, s, 5e3, 1.0, failed, true);
  EXPECT_EQ(f.transmitted_Nm, 0.0);
  EXPECT_NEAR(f.engine_torque_dot[0], -1e4 / 0.2, 1e-9);
  EXPECT_NEAR(f.omega_dot, -5e3 / d.rotor_inertia_kgm2, 1e-12);
  EXPECT_EQ(f.running, 0);
}

}  // namespace
}  // namespace helix::model::test
