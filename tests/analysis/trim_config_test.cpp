// Trims of the shipped configurations (config/*.xml) with the blade-element model: residuals, turn and
// climb kinematics, steadiness of the nonlinear simulation from the trim.
#include "puma_fixture.hpp"

#include "helix/analysis/simulate.hpp"
#include "helix/analysis/sweep.hpp"
#include "helix/model/rigid_body.hpp"
#include "helix/analysis/trim.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace helix::analysis {
namespace {

using testing::config_model;
using testing::kKt;

constexpr double kAccelTolerance = 1e-6;   // TrimOptions default, m/s^2 and rad/s^2
constexpr double kKinematic = 1e-9;        // eq. (9)-(15) identities: rounding only
// Rotor states at rest: every rotor derivative (with eq. 22) below 1e-7 of Omega (flap rates, inflow) or
// Omega^2 (flap accelerations): ten times the TrimOptions rotor tolerance for the final Gauss-Seidel pass.
constexpr double kRotorRest = 1e-7;

double rotor_rest(const model::Model& m, const TrimResult& t) {
  model::EvalOptions o;
  o.rotor_body_acceleration_coupling = false;
  const model::StateVector xd = model::derivatives(m, t.x, t.u, {}, 0.0, nullptr, o);
  double worst = 0.0;
  for (int k = 0; k < m.layout.rotor_count; ++k) {
    const auto& sl = m.layout.rotors[static_cast<size_t>(k)];
    const double W = m.params.rotors[static_cast<size_t>(k)].nominal_speed_rad_s;
    for (int i = 0; i < 3; ++i) worst = std::max({worst, std::abs(xd[sl.flap + i]) / W, std::abs(xd[sl.flap + 3 + i]) / (W * W)});
    for (int i = 0; i < sl.inflow_count; ++i) worst = std::max(worst, std::abs(xd[sl.inflow + i]) / W);
  }
  for (int k = 0; k < m.layout.tail_rotor_count; ++k)
    worst = std::max(worst, std::abs(xd[m.layout.tail_inflow[static_cast<size_t>(k)]]) /
                                m.params.tail_rotors[static_cast<size_t>(k)].speed_rad_s);
  return worst;
}

double flight_path_angle(const TrimResult& t) {
  const Eigen::Quaterniond q(t.x[3], t.x[4], t.x[5], t.x[6]);
  const Eigen::Vector3d v_E = q.normalized().toRotationMatrix() * Eigen::Vector3d(t.x.segment<3>(7));
  return std::asin(-v_E.z() / v_E.norm());
}

TEST(TrimPuma, HoverTo160ktConverges) {
  const model::Model& m = config_model("puma.xml");
  std::vector<double> speeds;
  for (int kt = 0; kt <= 160; kt += 10) speeds.push_back(kt * kKt);
  const auto pts = sweep_airspeed(m, {}, speeds);
  for (const TrimResult& t : pts) {
    SCOPED_TRACE(t.condition.airspeed_mps / kKt);
    ASSERT_TRUE(t.converged) << t.message;
    EXPECT_LT(t.residual_norm, kAccelTolerance);
    EXPECT_LT(rotor_rest(m, t), kRotorRest);
    // The body velocity is the requested airspeed (eq. 14) and the rates are zero in straight flight.
    EXPECT_NEAR(t.x.segment<3>(7).norm(), t.condition.airspeed_mps, kKinematic);
    EXPECT_LT(t.x.segment<3>(10).norm(), kKinematic);
  }
}

TEST(TrimConfigs, Bo105AndTandemTrim) {
  for (const char* name : {"bo105.xml", "tandem.xml", "puma_us.xml"}) {
    const model::Model& m = config_model(name);
    for (double kt : {0.0, 60.0, 120.0}) {
      FlightCondition fc;
      fc.airspeed_mps = kt * kKt;
      const TrimResult t = trim(m, fc);
      SCOPED_TRACE(std::string(name) + " " + std::to_string(kt) + " kt");
      ASSERT_TRUE(t.converged) << t.message;
      EXPECT_LT(t.residual_norm, kAccelTolerance);
      EXPECT_LT(rotor_rest(m, t), kRotorRest);
    }
  }
}

TEST(TrimPuma, CoordinatedTurn) {
  const model::Model& m = config_model("puma.xml");
  const double V = 80 * kKt, R = 500.0, g = model::kStandardGravity_mps2;
  FlightCondition straight;
  straight.airspeed_mps = V;
  const TrimResult s = trim(m, straight);
  ASSERT_TRUE(s.converged) << s.message;
  for (TurnDirection dir : {TurnDirection::Clockwise, TurnDirection::CounterClockwise}) {
    FlightCondition fc = straight;
    fc.turn_radius_m = R;
    fc.turn = dir;
    const TrimResult t = trim(m, fc, {}, &s);
    ASSERT_TRUE(t.converged) << t.message;
    const double sign = dir == TurnDirection::Clockwise ? 1.0 : -1.0;
    // psi_dot = V cos(gamma) / R, eq. (15), from the trimmed rates through the Euler kinematics.
    EXPECT_NEAR(euler_rates(t.phi_rad, t.theta_rad, t.x.segment<3>(10)).z(), sign * V / R, kKinematic);
    // Bank of a coordinated level turn: atan(V^2/(g R)) for a pure lift vector. Not exact here: the
    // straight-flight trim already rolls ~1-2 deg to balance the tail-rotor thrust, and the rotor thrust
    // vector tilts with lateral flapping; 2.5 deg bounds both (measured offset is printed on failure).
    const double ideal = sign * std::atan(V * V / (g * R));
    EXPECT_NEAR(t.phi_rad, ideal, 2.5 * std::numbers::pi / 180) << "straight-flight phi " << s.phi_rad;
  }
}

TEST(TrimPuma, ClimbReproducesFlightPathAngle) {
  const model::Model& m = config_model("puma.xml");
  for (double gamma_deg : {-6.0, 3.0, 8.0}) {
    FlightCondition fc;
    fc.airspeed_mps = 70 * kKt;
    fc.flight_path_angle_rad = gamma_deg * std::numbers::pi / 180;
    const TrimResult t = trim(m, fc);
    ASSERT_TRUE(t.converged) << t.message;
    EXPECT_NEAR(flight_path_angle(t), fc.flight_path_angle_rad, kKinematic);
  }
}

TEST(TrimPuma, ClimbingTurnWithTrackAngle) {
  // Helical climb (gamma 5 deg, R 300 m, ccw) with 10 deg track angle: gamma, psi_dot (eq. 15) and
  // chi = X - Psi (azimuth of the NED velocity minus the heading) all reproduced exactly.
  const model::Model& m = config_model("puma.xml");
  FlightCondition fc;
  fc.airspeed_mps = 70 * kKt;
  fc.flight_path_angle_rad = 5 * std::numbers::pi / 180;
  fc.turn_radius_m = 300.0;
  fc.turn = TurnDirection::CounterClockwise;
  fc.track_angle_rad = 10 * std::numbers::pi / 180;
  const TrimResult t = trim(m, fc);
  ASSERT_TRUE(t.converged) << t.message;
  EXPECT_NEAR(flight_path_angle(t), fc.flight_path_angle_rad, kKinematic);
  EXPECT_NEAR(euler_rates(t.phi_rad, t.theta_rad, t.x.segment<3>(10)).z(),
              -fc.airspeed_mps * std::cos(fc.flight_path_angle_rad) / fc.turn_radius_m, kKinematic);
  const Eigen::Quaterniond q(t.x[3], t.x[4], t.x[5], t.x[6]);
  const Eigen::Vector3d v_E = q.normalized().toRotationMatrix() * Eigen::Vector3d(t.x.segment<3>(7));
  EXPECT_NEAR(std::atan2(v_E.y(), v_E.x()) - fc.heading_rad, fc.track_angle_rad, kKinematic);
}

// The Puma with a denormal collective range (the reader refuses it; built here around the reader): the
// trim's variable scale is then a quarter of 1e-320 and its finite-difference step underflows. The trim
// ends, not converged, with the reason, instead of stepping with uninitialised SVD output.
TEST(TrimPuma, DenormalControlRangeFailsWithMessage) {
  model::Params p = config_model("puma.xml").params;
  p.controls.collective = {0.0, 1e-320};
  const model::Model m = model::make_model(p);
  FlightCondition fc;
  fc.airspeed_mps = 60 * kKt;
  const TrimResult t = trim(m, fc);
  EXPECT_FALSE(t.converged);
  EXPECT_NE(t.message.find("Jacobian column 2 is not finite"), std::string::npos) << t.message;
}

// simulate() refuses what its step count cannot be (a duration/step ratio beyond 1e7, which lround turned
// into no step at all), so no caller writes a header with no rows.
TEST(SimulatePuma, StepCountBeyondTheLimitIsRefused) {
  SimulationOptions o;
  std::string why;
  o.duration_s = 1e30;
  EXPECT_EQ(step_count(o, &why), -1);
  EXPECT_NE(why.find("more than the 1e+07"), std::string::npos) << why;
  o.duration_s = 1.0;
  o.step_s = 1e-300;
  EXPECT_EQ(step_count(o, &why), -1);
  o.step_s = 0.0;
  EXPECT_EQ(step_count(o, &why), -1);
  EXPECT_NE(why.find("must be positive"), std::string::npos) << why;
  o.step_s = 0.01;
  EXPECT_EQ(step_count(o), 100);
  const model::Model& m = config_model("puma.xml");
  FlightCondition fc;
  const TrimResult t = trim(m, fc);
  o.duration_s = 1e30;
  int samples = 0;
  const SimulationResult r = simulate(m, t, {}, o, [&](double, const model::StateVector&, const model::Inputs&) { ++samples; });
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(samples, 0);
}

TEST(SimulatePuma, FixedControlsStayAtTrim) {
  // With the trim controls held, the nonlinear model (full rotor coupling) starts at rest: over 2 s the
  // drift stays below 0.02 m/s and 2e-3 rad/s. Unstable modes (phugoid, hover oscillation: real parts
  // < 0.3 1/s) grow from the ~1e-7 trim residual by < e^0.6 in that time, far below these bounds; the
  // bounds catch a trim that is not an equilibrium of the simulated equations (e.g. eq. 22 mismatches).
  const model::Model& m = config_model("puma.xml");
  for (double kt : {0.0, 100.0}) {
    FlightCondition fc;
    fc.airspeed_mps = kt * kKt;
    const TrimResult t = trim(m, fc);
    ASSERT_TRUE(t.converged) << t.message;
    SimulationOptions o;
    o.duration_s = 2.0;
    o.env.ground_elevation_m = -1000.0;  // the trim is at sea level: the ground (and the gear) out of reach
    double dv = 0.0, dw = 0.0;
    const SimulationResult r = simulate(m, t, {}, o, [&](double, const model::StateVector& x, const model::Inputs&) {
      dv = std::max(dv, (x.segment<3>(7) - t.x.segment<3>(7)).cwiseAbs().maxCoeff());
      dw = std::max(dw, (x.segment<3>(10) - t.x.segment<3>(10)).cwiseAbs().maxCoeff());
    });
    EXPECT_TRUE(r.ok && r.end_time_s == o.duration_s) << r.message;
    EXPECT_LT(dv, 0.02) << kt << " kt";
    EXPECT_LT(dw, 2e-3) << kt << " kt";
  }
}

}  // namespace
}  // namespace helix::analysis
