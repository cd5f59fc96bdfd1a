// A whole flight with the configurations' landing gear and engines (ground_start.hpp, ground_contact.hpp,
// drive_train.hpp): standing still on the gear for a minute, lifting off at the hover collective, an engine
// failure (the rotor decelerating at -Q/I, then stabilising in autorotation at a computed collective), a
// flare and landing from autorotation, the governor's droop and recovery, and trims the engines cannot hold.
#include "puma_fixture.hpp"

#include "helix/analysis/ground_start.hpp"
#include "helix/analysis/linearize.hpp"
#include "helix/analysis/simulate.hpp"
#include "helix/analysis/step_stability.hpp"
#include "helix/model/drive_train.hpp"
#include "helix/model/rigid_body.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace helix::analysis {
namespace {

using model::StateLayout;
using model::StateVector;
using testing::config_model;
using testing::kKt;

constexpr double kDeg = std::numbers::pi / 180.0;

// The rotor-side inertia of drive_train.hpp computed here from the parameters (blades and the rest).
double rotor_side_inertia(const model::Params& p) {
  double I = p.drive_train.inertia_kgm2;
  for (const model::RotorParams& r : p.rotors) {
    const double ratio = r.nominal_speed_rad_s / p.rotors[0].nominal_speed_rad_s;
    const model::BladeParams& b = r.blade;
    I += r.blades * (b.flap_inertia_kgm2 + 2.0 * b.hinge_offset_m * b.first_moment_kgm + b.mass_kg * b.hinge_offset_m * b.hinge_offset_m) *
         ratio * ratio;
  }
  return I;
}

// No creep: over 60 s at rest on the gear, the CG moves less than 1 cm and the attitude less
// than 0.1 deg (measured: ~1e-10 m), with the rotor turning, and the default RK4 step passes the step check
// on the ground.
TEST(GroundStart, StandsStillForAMinute) {
  for (const char* file : {"puma.xml", "bo105.xml", "tandem.xml"}) {
    const model::Model& m = config_model(file);
    const TrimResult g = ground_trim(m, {});
    ASSERT_TRUE(g.converged) << file << ": " << g.message;
    EXPECT_TRUE(g.on_ground);
    EXPECT_EQ(g.u.pilot.collective, m.params.controls.collective.min) << file;
    EXPECT_EQ(g.outputs.contacts_on_ground, m.layout.contact_count) << file;
    EXPECT_DOUBLE_EQ(g.outputs.rotor_speed_rad_s, m.params.rotors[0].nominal_speed_rad_s) << file;
    const StepCheck step = check_integration_step(m, g, model::kDefaultStep_s);
    EXPECT_TRUE(step.ok) << file << ": " << step.message;
    SimulationOptions o;
    o.duration_s = 60.0;
    double drift = 0.0, tilt = 0.0, speed = 0.0;
    const model::Vec3 e0 = model::euler_angles(g.x);
    const SimulationResult r = simulate(m, g, {}, o, [&](double, const StateVector& x, const model::Inputs&) {
      drift = std::max(drift, (x.segment<3>(StateLayout::kPosition) - g.x.segment<3>(StateLayout::kPosition)).norm());
      tilt = std::max(tilt, (model::euler_angles(x) - e0).cwiseAbs().maxCoeff());
      speed = std::max(speed, x.segment<3>(StateLayout::kVelocity).norm());
    });
    EXPECT_TRUE(r.ok && r.end_time_s == 60.0) << file << ": " << r.message;
    EXPECT_LT(drift, 0.01) << file;
    EXPECT_LT(tilt, 0.1 * kDeg) << file;
    EXPECT_LT(speed, 1e-6) << file << " (no chatter)";
  }
}

// No landing gear: the ground start says why it cannot be.
TEST(GroundStart, WithoutGearItIsRefused) {
  model::Params p = config_model("puma.xml").params;
  p.ground.contacts.clear();
  const TrimResult g = ground_trim(model::make_model(p), {});
  EXPECT_FALSE(g.converged);
  EXPECT_NE(g.message.find("no landing gear"), std::string::npos) << g.message;
}

// Lift-off when the thrust carries the weight: the collective (with the cyclic and pedal moving to their
// hover values) ramps up slowly; the last contact leaves the ground within 0.02 of the collective of a
// free-flight hover trim at the height where the unloaded gear just touches (the trim is the independent
// calculation of "thrust = weight"; the difference is the lag of the slow ramp and the struts' extension).
TEST(GroundStart, LiftOffAtTheHoverCollective) {
  const model::Model& m = config_model("puma.xml");
  const TrimResult g = ground_trim(m, {});
  ASSERT_TRUE(g.converged) << g.message;
  double touch = -INFINITY;
  for (const model::ContactParams& c : m.params.ground.contacts) touch = std::max(touch, c.p_B.z() - m.params.mass.cg_B.z());
  FlightCondition fc;
  fc.altitude_m = touch;
  const TrimResult hover = trim(m, fc);
  ASSERT_TRUE(hover.converged) << hover.message;
  const double ramp_s = 30.0, top = hover.u.pilot.collective + 0.05;
  const double t_hover = ramp_s * (hover.u.pilot.collective - g.u.pilot.collective) / (top - g.u.pilot.collective);
  auto ramp = [](const char* control, double amp, double width) {
    return script::parse_input(std::string("ramp:") + control + ":amp=" + std::to_string(amp) + ":start=0s:width=" +
                               std::to_string(width) + "s");
  };
  const std::vector<script::Input> in = {
      ramp("collective", top - g.u.pilot.collective, ramp_s),
      ramp("lateral_cyclic", hover.u.pilot.lateral_cyclic - g.u.pilot.lateral_cyclic, t_hover),
      ramp("longitudinal_cyclic", hover.u.pilot.longitudinal_cyclic - g.u.pilot.longitudinal_cyclic, t_hover),
      ramp("pedal", hover.u.pilot.pedal - g.u.pilot.pedal, t_hover)};
  SimulationOptions o;
  o.duration_s = ramp_s;
  double lift_off = NAN;
  simulate(m, g, in, o, [&](double, const StateVector& x, const model::Inputs& u) {
    model::Outputs out;
    model::derivatives(m, x, u, o.env, 0.0, &out);
    if (std::isnan(lift_off) && out.contacts_on_ground == 0) lift_off = u.pilot.collective;
  });
  ASSERT_FALSE(std::isnan(lift_off)) << "never left the ground";
  EXPECT_NEAR(lift_off, hover.u.pilot.collective, 0.02);
}

// After an engine failure in a governed hover both engines let go at once: at the first instant the rotor
// decelerates at -Q_L / I, Q_L the drive train's load (rotors and losses) and I the rotor side's inertia.
TEST(Autorotation, EntryDecelerationIsMinusQOverI) {
  const model::Model& m = config_model("puma.xml");
  FlightCondition fc;
  fc.altitude_m = 500.0;
  const TrimResult t = trim(m, fc);
  ASSERT_TRUE(t.converged) << t.message;
  model::Inputs u = t.u;
  for (model::EngineControls& e : u.engines) e.running = false;
  model::Outputs out;
  const StateVector d = model::derivatives(m, t.x, u, {}, 0.0, &out);
  const double expected = -out.load_torque_Nm / rotor_side_inertia(m.params);
  EXPECT_GT(out.load_torque_Nm, 0.0);
  EXPECT_NEAR(d[m.layout.rotor_speed], expected, 1e-9 * std::abs(expected));
  // The same from the running trim's state: engines running, no acceleration.
  EXPECT_LT(std::abs(model::derivatives(m, t.x, t.u, {}, 0.0)[m.layout.rotor_speed]), 1e-9);
}

// The flight-path angle of steady autorotation at `airspeed`: engine power zero (secant on the trim's power
// required, the drive train's load at nominal speed).
TrimResult autorotation_trim(const model::Model& m, double airspeed, double altitude) {
  FlightCondition fc;
  fc.airspeed_mps = airspeed;
  fc.altitude_m = altitude;
  double g0 = 0.0, g1 = -10.0 * kDeg;
  fc.flight_path_angle_rad = g0;
  double p0 = trim(m, fc).power_required_W;
  TrimResult t;
  for (int i = 0; i < 8; ++i) {
    fc.flight_path_angle_rad = g1;
    t = trim(m, fc);
    const double p1 = t.power_required_W;
    if (std::abs(p1) < 100.0) break;
    const double g2 = g1 - p1 * (g1 - g0) / (p1 - p0);
    g0 = g1, p0 = p1, g1 = g2;
  }
  return t;
}

// The pilot controls of `to` as offsets from those of `from`, as steps at `start` (script inputs).
std::vector<script::Input> steps_to(const model::PilotControls& from, const model::PilotControls& to, double start) {
  std::vector<script::Input> in;
  const double d[4] = {to.collective - from.collective, to.lateral_cyclic - from.lateral_cyclic,
                       to.longitudinal_cyclic - from.longitudinal_cyclic, to.pedal - from.pedal};
  const char* names[4] = {"collective", "lateral_cyclic", "longitudinal_cyclic", "pedal"};
  for (int c = 0; c < 4; ++c) {
    in.push_back(script::parse_input(std::string("step:") + names[c] + ":amp=" + std::to_string(d[c]) +
                                     ":start=" + std::to_string(start) + "s"));
  }
  return in;
}

// Engine failure in level flight at 80 kt: the rotor decays while the collective is held for 1 s, then with
// the controls of the steady autorotation at that speed (computed: the trim with zero engine power, about
// -12 deg) it recovers and stabilises near the nominal speed; with the level-flight collective kept instead
// it runs down. (Open loop: nobody flies the phugoid, 20 s stay near the autorotation.)
TEST(Autorotation, RotorSpeedDecaysThenStabilisesAtTheComputedCollective) {
  const model::Model& m = config_model("puma.xml");
  const double omega_n = m.params.rotors[0].nominal_speed_rad_s;
  FlightCondition fc;
  fc.airspeed_mps = 80 * kKt;
  fc.altitude_m = 1500.0;
  const TrimResult level = trim(m, fc);
  ASSERT_TRUE(level.converged) << level.message;
  const TrimResult autorotation = autorotation_trim(m, fc.airspeed_mps, fc.altitude_m);
  ASSERT_TRUE(autorotation.converged) << autorotation.message;
  EXPECT_LT(std::abs(autorotation.power_required_W), 100.0);
  EXPECT_NEAR(autorotation.condition.flight_path_angle_rad, -12.0 * kDeg, 2.0 * kDeg);
  auto run = [&](bool lower_collective) {
    std::vector<script::Input> in = {script::parse_input("engine_failure:start=0s")};
    if (lower_collective) {
      for (const script::Input& s : steps_to(level.u.pilot, autorotation.u.pilot, 1.0)) in.push_back(s);
    }
    SimulationOptions o;
    o.duration_s = 20.0;
    std::vector<double> omega;
    const SimulationResult r = simulate(m, level, in, o, [&](double, const StateVector& x, const model::Inputs&) {
      omega.push_back(x[m.layout.rotor_speed]);
    });
    EXPECT_TRUE(r.ok) << r.message;
    return omega;
  };
  const std::vector<double> held = run(true), kept = run(false);
  ASSERT_EQ(held.size(), 2001u);
  // Decay: within the first 2 s the rotor loses more than 5 % (measured: 11 %, to 25.2 rad/s).
  EXPECT_LT(*std::min_element(held.begin(), held.begin() + 200), 0.95 * omega_n);
  // Stabilised: from 15 s to 20 s within 1.5 % of nominal and changing by less than 0.05 rad/s^2 (measured:
  // 27.94 to 28.05 rad/s, 0.03 rad/s^2 and falling).
  for (std::size_t i = 1500; i < held.size(); ++i) {
    EXPECT_NEAR(held[i], omega_n, 0.015 * omega_n) << "t = " << i * 0.01;
    EXPECT_LT(std::abs(held[i] - held[i - 1]) / 0.01, 0.05) << "t = " << i * 0.01;
  }
  // With the level-flight collective the rotor runs down (measured: below 1 rad/s at 20 s).
  EXPECT_LT(kept.back(), 0.25 * omega_n);
}

// The governor's droop after a collective step in hover: the speed falls, peaks near the governor's time
// constant and recovers (isochronous: no lasting error). The closed form of drive_train.hpp for a load step
// dQ, dQ tau_g / (I e), is the droop without the engines' lag and without the rotor's own speed damping
// (its torque falls with the speed): the measured peak is of that order, below it by that damping.
TEST(Governor, CollectiveStepDroopsAndRecovers) {
  const model::Model& m = config_model("puma.xml");
  FlightCondition fc;
  fc.altitude_m = 500.0;
  const TrimResult t = trim(m, fc);
  ASSERT_TRUE(t.converged) << t.message;
  const double omega_n = m.params.rotors[0].nominal_speed_rad_s, tau = m.params.drive_train.governor_time_constant_s;
  // The load step: the quasi-steady torque change for the collective step (rotor states re-trimmed).
  const double dc = 0.05;
  model::Inputs u = t.u;
  u.pilot.collective += dc;
  StateVector x = t.x;
  trim_rotor_states(m, model_derivatives(m), x, u, TrimOptions{});
  model::Outputs before, after;
  model::derivatives(m, t.x, t.u, {}, 0.0, &before);
  model::derivatives(m, x, u, {}, 0.0, &after);
  const double dQ = after.load_torque_Nm - before.load_torque_Nm;
  const double I = rotor_side_inertia(m.params) + m.drive_train.engine_inertia_kgm2[0] + m.drive_train.engine_inertia_kgm2[1];
  const double closed_form = dQ * tau / (I * std::exp(1.0));
  SimulationOptions o;
  o.duration_s = 8.0 * tau;
  double droop = 0.0, t_droop = 0.0, last = 0.0;
  simulate(m, t, {script::parse_input("step:collective:amp=" + std::to_string(dc) + ":start=0s")}, o,
           [&](double time, const StateVector& s, const model::Inputs&) {
             const double e = omega_n - s[m.layout.rotor_speed];
             if (e > droop) droop = e, t_droop = time;
             last = e;
           });
  EXPECT_GT(dQ, 0.0);
  EXPECT_GT(droop, 0.3 * closed_form);
  EXPECT_LT(droop, 1.1 * closed_form);
  EXPECT_GT(t_droop, 0.3 * tau);
  EXPECT_LT(t_droop, 1.5 * tau);
  EXPECT_LT(std::abs(last), 0.05 * droop);
}

// A trim that needs more power than the engines have is reported, not converged silently: the Puma with its
// engines derated to 300 kW each in hover (it needs about 1 MW).
TEST(Trim, PowerRequiredBeyondPowerAvailableIsReported) {
  model::Params p = config_model("puma.xml").params;
  for (model::EngineParams& e : p.engines) e.max_power_W = 300e3;
  const model::Model m = model::make_model(p);
  FlightCondition fc;
  fc.altitude_m = 500.0;
  const TrimResult t = trim(m, fc);
  EXPECT_FALSE(t.converged);
  EXPECT_GT(t.power_required_W, t.power_available_W);
  EXPECT_NE(t.message.find("power required"), std::string::npos) << t.message;
  EXPECT_NE(t.message.find("exceeds power available"), std::string::npos) << t.message;
  // The same aircraft at its rating trims.
  const TrimResult ok = trim(config_model("puma.xml"), fc);
  EXPECT_TRUE(ok.converged) << ok.message;
  EXPECT_LT(ok.power_required_W, ok.power_available_W);
}

// linearize --full-order keeps the rotor speed, the engines and the governor: their rows are the drive
// train's (d Omega_dot / d Q_engine = 1 / I) and every mode of the governed drive train decays.
TEST(Linearize, FullOrderKeepsTheRotorSpeed) {
  const model::Model& m = config_model("puma.xml");
  FlightCondition fc;
  fc.airspeed_mps = 60 * kKt;
  fc.altitude_m = 500.0;
  const TrimResult t = trim(m, fc);
  ASSERT_TRUE(t.converged) << t.message;
  LinearizeOptions o;
  o.full_order = true;
  const LinearModel lm = linearize(m, t, o);
  const auto at = [&](const std::string& name) {
    return static_cast<Eigen::Index>(std::find(lm.states.begin(), lm.states.end(), name) - lm.states.begin());
  };
  const Eigen::Index omega = at("Omega"), engine = at("Q_engine[left]");
  ASSERT_LT(omega, lm.A.rows());
  ASSERT_LT(engine, lm.A.rows());
  const double I = rotor_side_inertia(m.params) + m.drive_train.engine_inertia_kgm2[0] + m.drive_train.engine_inertia_kgm2[1];
  EXPECT_NEAR(lm.A(omega, engine), 1.0 / I, 1e-6 / I);
  EXPECT_LT(lm.A(omega, omega), 0.0);  // the rotor's torque rises with its speed
  // Quasi-steady linear models do not see the drive train (the governor holds the speed).
  const LinearModel qs = linearize(m, t);
  EXPECT_EQ(qs.A.rows(), 9);
}

// A flare and landing from autorotation ends on the ground, not through it. The script, by the gear's height:
// steady autorotation at 80 kt from 60 m with both engines failed; the flare at 25 m (pitch 14 deg up),
// level (5 deg) at 2 m, the collective cushions below 5 m (a sink rate of 0.5 m/s asked, at most 0.6); on the
// ground the collective goes down at 0.2 per second and the brakes on. The test's pilot is a PD attitude
// hold on the trim's quasi-steady control matrix (cyclic and pedal) plus the sink-rate hold (collective):
// scripted targets, no knowledge of the ground model. Measured: touchdown at 1.5 m/s of sink and 18 m/s
// forward (a run-on landing), rotor at 83 %, stopped by the brakes; no strut beyond its maximum load, no
// crash. (Dumping the collective at the first contact instead slams the aircraft down with the negative
// thrust of this configuration's bottom collective: 3 m/s on the other wheels, a crash.)
TEST(Autorotation, FlareAndLandingEndsOnTheGround) {
  const model::Model& m = config_model("puma.xml");
  const TrimResult start = autorotation_trim(m, 80 * kKt, 60.0 + m.params.ground.contacts[0].p_B.z() - m.params.mass.cg_B.z());
  ASSERT_TRUE(start.converged) << start.message;
  // Quasi-steady control matrix d(p_dot, q_dot, r_dot, w_dot)/d(lat, lon, pedal, collective) at the
  // autorotation trim (linear-model rows p q r w; columns collective, lateral, longitudinal, pedal).
  LinearizeOptions lo;
  lo.pilot_inputs = true;
  const LinearModel lm = linearize(m, start, lo);
  Eigen::Matrix4d B;
  const int rows[4] = {5, 2, 7, 1}, cols[4] = {1, 2, 3, 0};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) B(r, c) = lm.B(rows[r], cols[c]);
  // Attitude: (lat, lon, pedal) -> (p_dot, q_dot, r_dot); cushion: collective -> w_dot.
  const Eigen::Matrix3d B_att_inv = B.topLeftCorner<3, 3>().inverse();
  const double B_w = B(3, 3);
  SimulationOptions o;
  const double dt = o.step_s;
  StateVector x = start.x;
  model::Inputs u = start.u;
  for (model::EngineControls& e : u.engines) e.running = false;
  const model::Vec3 e0 = model::euler_angles(start.x);
  const double gear = m.params.ground.contacts[0].p_B.z() - m.params.mass.cg_B.z();
  double max_load_ratio = 0.0, min_height = INFINITY, t_ground = -1.0;
  model::Outputs out;
  char why[160] = "";
  bool crashed = false;
  for (int k = 0; k < 3000 && !crashed; ++k) {  // 30 s
    model::derivatives(m, x, u, o.env, k * dt, &out);
    crashed = model::ground_crash(m, x, out, why, sizeof why);
    for (int i = 0; i < m.layout.contact_count; ++i) {
      max_load_ratio = std::max(max_load_ratio, out.contacts[static_cast<std::size_t>(i)].normal_N /
                                                    m.params.ground.contacts[static_cast<std::size_t>(i)].strut.max_load_N);
    }
    min_height = std::min(min_height, out.height_agl_m);
    if (t_ground < 0.0 && out.contacts_on_ground > 0) t_ground = k * dt;
    // Targets by the gear's height: the flare, then level; the cushion's sink rate.
    const double h = out.height_agl_m - gear;
    const model::Vec3 e = model::euler_angles(x);
    const double theta_cmd = h > 25.0 ? e0.y() : h > 2.0 ? 14.0 * kDeg : 5.0 * kDeg;
    const model::Vec3 rates = x.segment<3>(StateLayout::kRates);
    const double w_up = -(model::rotation_from_quaternion(x.segment<4>(StateLayout::kQuaternion)) *
                          model::Vec3(x.segment<3>(StateLayout::kVelocity))).z();
    const Eigen::Vector3d a_cmd(4.0 * (e0.x() - e.x()) - 4.0 * rates.x(),   // roll: omega_n 2 rad/s, zeta 1
                                4.0 * (theta_cmd - e.y()) - 4.0 * rates.y(),  // pitch
                                -2.0 * rates.z());                           // yaw rate
    const Eigen::Vector3d du = B_att_inv * a_cmd;
    const double dc = 8.0 * (0.5 + w_up) / B_w;  // w_dot (down) towards 0.5 m/s of sink
    if (t_ground >= 0.0) {
      // On the ground: the collective lowered at 0.2 per second, the stick back to the trim's, brakes on.
      u.pilot.collective = std::max(m.params.controls.collective.min, u.pilot.collective - 0.2 * dt);
      u.pilot.lateral_cyclic = start.u.pilot.lateral_cyclic;
      u.pilot.longitudinal_cyclic = start.u.pilot.longitudinal_cyclic;
      u.pilot.pedal = start.u.pilot.pedal;
      u.brake = 1.0;
    } else {
      const model::ControlRanges& r = m.params.controls;
      u.pilot.lateral_cyclic = std::clamp(start.u.pilot.lateral_cyclic + du[0], r.lateral_cyclic.min, r.lateral_cyclic.max);
      u.pilot.longitudinal_cyclic =
          std::clamp(start.u.pilot.longitudinal_cyclic + du[1], r.longitudinal_cyclic.min, r.longitudinal_cyclic.max);
      u.pilot.pedal = std::clamp(start.u.pilot.pedal + du[2], r.pedal.min, r.pedal.max);
      // Below 5 m; at most 0.6 (more stalls the slowed rotor and spends its speed at once).
      if (h < 5.0) u.pilot.collective = std::clamp(start.u.pilot.collective + dc, r.collective.min, 0.6);
    }
    x = model::rk4_step(m, x, u, o.env, k * dt, dt);
  }
  EXPECT_FALSE(crashed) << why;
  EXPECT_GT(t_ground, 0.0) << "never touched down";
  // Ends on the ground at rest: every contact loaded, nothing moving, the CG where the gear holds it.
  EXPECT_EQ(out.contacts_on_ground, m.layout.contact_count);
  EXPECT_LT(x.segment<3>(StateLayout::kVelocity).norm(), 0.05);
  EXPECT_LT(max_load_ratio, 1.0);
  EXPECT_GT(min_height, gear - 0.5) << "through the ground";
}

}  // namespace
}  // namespace helix::analysis
