// The main rotor in forward flight against an independent calculation: Helisim's Puma rotor (4 rigid blades on
// a centre spring, clockwise) with the hub translating at 30 m/s (mu = 0.15), the uniform inflow held, no
// gravity, and no rates but a yaw rate for its derivative. The reference,
// tests/model/data/forward_flight_rotor.json, comes from tests/model/independent/forward_flight_rotor.py: each
// blade's exact 3-D element velocities and its exact flap equation, solved periodic by harmonic balance, hub
// loads from the blades' Newton-Euler reactions; written without Helix's code (ctest
// model.independent.forward_flight_reference reruns it against the file). Helix gives the multiblade rotor the
// same data and trims its flap states (beta_0, beta_1c, beta_1s) to equilibrium. The collective's side force
// and the hub's roll moment are the test's point: the disc tilts to port with collective (beta_1s falls), yet
// the side force and the roll moment about the hub grow to starboard, because the in-plane lift relative to
// the tip-path plane outgrows the thrust's tilt (docs/validation.md: Helisim's Puma model has the other sign).
#include "model_test_support.hpp"

#include "helix/model/rotor.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <memory>
#include <numbers>
#include <string>

namespace helix::model::test {
namespace {

using json = nlohmann::json;

// Helisim's Puma rotor (Padfield 2nd ed., Table 4A.1; config/validation/puma_helisim.xml), the reference's
// data: linear lift over the whole range that occurs (|alpha| < 1.2 rad), 40 equal segments, 16 azimuth
// stations (with the default 15 equal annuli and 8 stations the side force per collective is 1.13 times the
// reference's instead of 1.04).
RotorParams helisim_puma_rotor(const json& data) {
  RotorParams r = ideal_rotor(40);
  r.direction = RotationDirection::Clockwise;
  r.blades = data.at("N").get<int>();
  r.nominal_speed_rad_s = data.at("Omega").get<double>();
  r.radius_m = data.at("R").get<double>();
  r.azimuth_stations = 16;
  BladeParams& b = r.blade;
  b.mass_kg = 68.27;
  b.first_moment_kgm = data.at("S").get<double>();
  b.flap_inertia_kgm2 = data.at("I").get<double>();
  b.flap_spring_Nm_per_rad = data.at("K").get<double>();
  b.twist_rad = data.at("twist").get<double>();
  b.twist_start = TwistStart::Centre;
  b.root_chord_m = b.tip_chord_m = data.at("chord").get<double>();
  b.airfoil.cl_alpha_per_rad = data.at("a").get<double>();
  b.airfoil.alpha_l0_rad = 0.0;
  b.airfoil.cd0 = data.at("cd0").get<double>();
  b.airfoil.cd1_per_rad = 0.0;
  b.airfoil.cd2_per_rad2 = data.at("cd2").get<double>();
  b.airfoil.alpha_min_rad = -1.2;
  b.airfoil.alpha_max_rad = 1.2;
  return r;
}

struct Periodic {
  Eigen::Vector3d beta;
  Vec3 force, moment;  // hub axes of the clockwise rotor
};

// Flap states trimmed to zero acceleration (Newton on beta_ddot), then the hub loads. The rotor is
// computed in its mirror image (rotor.hpp): forces map back as S f, moments as -S m, S = diag(1, -1, 1).
Periodic periodic(const RotorParams& r, const RotorTables& t, const Eigen::Vector3d& theta, double u, double w,
                  double v_i, double rho, double yaw = 0.0) {
  const double inflow[kMaxInflowStates] = {v_i / (r.nominal_speed_rad_s * r.radius_m)};
  HubKinematics kin;
  kin.v_air_R = Vec3(u, 0.0, w);
  kin.omega_R = mirror_axial(Vec3(0.0, 0.0, yaw), true);  // hub axes turning at the yaw rate, no acceleration
  auto aero = std::make_unique<RotorAero>();
  auto eval = [&](const Eigen::Vector3d& beta) {
    FlapState f;
    f.beta = beta;
    rotor_aerodynamics(r, t, theta, f, inflow, kin, rho, *aero);
    return rotor_flap_dynamics(r, t, f, kin, *aero);
  };
  Eigen::Vector3d beta(0.1, 0.0, 0.0);
  for (int it = 0; it < 30; ++it) {
    const Eigen::Vector3d res = eval(beta).beta_ddot;
    if (res.norm() < 1e-10) break;
    Eigen::Matrix3d J;
    for (int j = 0; j < 3; ++j) {
      Eigen::Vector3d b = beta;
      b[j] += 1e-7;
      J.col(j) = (eval(b).beta_ddot - res) / 1e-7;
    }
    beta -= J.lu().solve(res);
  }
  const RotorDynamics d = eval(beta);
  EXPECT_LT(d.beta_ddot.norm(), 1e-8) << "flap trim did not converge";
  return {beta, Vec3(d.force_R.x(), -d.force_R.y(), d.force_R.z()),
          Vec3(-d.moment_R.x(), d.moment_R.y(), -d.moment_R.z())};
}

// The nine outputs in the reference's names.
constexpr std::array<const char*, 9> kOutputs = {"beta_0", "beta_1c", "beta_1s", "X", "Y", "Z", "L", "M", "N"};

json outputs(const Periodic& p) {
  return {{"beta_0", p.beta[0]}, {"beta_1c", p.beta[1]}, {"beta_1s", p.beta[2]}, {"X", p.force.x()},
          {"Y", p.force.y()},    {"Z", p.force.z()},     {"L", p.moment.x()},   {"M", p.moment.y()},
          {"N", p.moment.z()}};
}

json difference(const json& plus, const json& minus, double step) {
  json d;
  for (const auto& [k, v] : plus.items()) d[k] = (v.get<double>() - minus.at(k).get<double>()) / (2.0 * step);
  return d;
}

// The periodic state of the reference's case and its derivatives in theta_0, w and the yaw rate r.
struct Responses {
  json base, per_theta_0, per_w, per_r;
};

Responses responses(const RotorParams& r, const json& ref) {
  const json& c = ref.at("case");
  const json& rotor = ref.at("rotor");
  const RotorTables t = make_rotor_tables(r);
  const double u = c.at("u").get<double>(), w = c.at("w").get<double>(), v_i = rotor.at("v_i").get<double>();
  const double rho = rotor.at("rho").get<double>();
  const Eigen::Vector3d theta(c.at("theta_0_deg").get<double>() * kDeg, c.at("theta_1c_deg").get<double>() * kDeg,
                              c.at("theta_1s_deg").get<double>() * kDeg);
  const double h0 = c.at("d_theta_0_deg").get<double>() * kDeg, hw = c.at("d_w").get<double>();
  const double hr = c.at("d_r").get<double>();
  const Eigen::Vector3d d0(h0, 0.0, 0.0);
  return {outputs(periodic(r, t, theta, u, w, v_i, rho)),
          difference(outputs(periodic(r, t, theta + d0, u, w, v_i, rho)),
                     outputs(periodic(r, t, theta - d0, u, w, v_i, rho)), h0),
          difference(outputs(periodic(r, t, theta, u, w + hw, v_i, rho)),
                     outputs(periodic(r, t, theta, u, w - hw, v_i, rho)), hw),
          difference(outputs(periodic(r, t, theta, u, w, v_i, rho, hr)),
                     outputs(periodic(r, t, theta, u, w, v_i, rho, -hr)), hr)};
}

class RotorForwardFlight : public ::testing::Test {
 protected:
  void SetUp() override {
    std::ifstream in(std::string(HELIX_SOURCE_DIR) + "/tests/model/data/forward_flight_rotor.json");
    ASSERT_TRUE(in.good());
    ref_ = json::parse(in);
    const Responses h = responses(helisim_puma_rotor(ref_.at("rotor")), ref_);
    base_ = h.base, per_theta_0_ = h.per_theta_0, per_w_ = h.per_w, per_r_ = h.per_r;
  }

  // Helix's outputs within a relative tolerance of the reference's, in the order of kOutputs (beta_1s of the
  // base state, a few hundredths of a degree, within an absolute one).
  static void expect_near(const json& helix, const json& ref, const std::array<double, 9>& rel, double abs = 0.0) {
    for (std::size_t i = 0; i < kOutputs.size(); ++i) {
      const char* key = kOutputs[i];
      const double h = helix.at(key).get<double>(), r = ref.at(key).get<double>();
      EXPECT_NEAR(h, r, std::max(rel[i] * std::abs(r), abs)) << key << ": Helix " << h << ", independent " << r
                                                             << " (ratio " << h / r << ")";
    }
  }

  json ref_, base_, per_theta_0_, per_w_, per_r_;
};

// Measured (Helix / independent): b0 1.000, b1c 0.995, b1s 0.85 (-0.061 against -0.072 deg), X 1.028,
// Y 1.004, Z 1.001, L 1.077, M 0.987, N 0.998. The multiblade rotor keeps the first flap harmonic only and
// sums over 16 azimuth stations; the independent blade has every harmonic. The tolerances are about 1.5
// times the differences.
TEST_F(RotorForwardFlight, PeriodicFlappingAndHubLoadsAgreeWithAnIndependentCalculation) {
  //            b0     b1c    b1s  X     Y     Z      L     M     N
  expect_near(base_, ref_.at("base"), {0.005, 0.015, 0.0, 0.05, 0.02, 0.005, 0.12, 0.03, 0.01}, 0.03 * kDeg);
}

// Measured: b0 1.000, b1c 0.998, b1s 0.992, X 1.005, Y 1.040, Z 1.000, L 1.144, M 0.967, N 0.982.
TEST_F(RotorForwardFlight, CollectiveResponseAgreesWithAnIndependentCalculation) {
  // The disc tilts to port (beta_1s falls) and the side force and hub roll moment still grow to starboard.
  EXPECT_LT(per_theta_0_.at("beta_1s").get<double>(), 0.0);
  EXPECT_GT(per_theta_0_.at("Y").get<double>(), 0.0);
  EXPECT_GT(per_theta_0_.at("L").get<double>(), 0.0);
  expect_near(per_theta_0_, ref_.at("per_theta_0"), {0.01, 0.01, 0.02, 0.02, 0.07, 0.005, 0.22, 0.05, 0.03});
}

// Measured: b0 1.000, b1c 1.000, b1s 0.994, X 0.938, Y 1.118, Z 0.996, L 1.071, M 0.953, N 0.998.
TEST_F(RotorForwardFlight, HeaveResponseAgreesWithAnIndependentCalculation) {
  expect_near(per_w_, ref_.at("per_w"), {0.01, 0.02, 0.02, 0.10, 0.18, 0.01, 0.11, 0.07, 0.01});
}

// The yaw rate about the shaft, the hub's acceleration held (the linear model's partial derivative, whose body
// acceleration cancels the turn's; docs/validation.md): the blades spin at Omega + r against the air while
// the flapping keeps the hub's period. Measured: b0 0.999, b1c 1.015, b1s 0.985, X 0.962, Y 1.005, Z 1.000,
// L 0.998, M 1.021, N 1.004.
TEST_F(RotorForwardFlight, YawRateResponseAgreesWithAnIndependentCalculation) {
  //                                      b0     b1c    b1s    X     Y     Z      L      M      N
  expect_near(per_r_, ref_.at("per_r"), {0.002, 0.025, 0.025, 0.06, 0.01, 0.002, 0.004, 0.035, 0.006});
}

// With the independent blade's flapping held to its first harmonic, as the multiblade rotor's is, the
// flapping and the hub moments agree within 0.8 %: the differences above are the higher flap harmonics.
// Measured, base / per theta_0 / per w: flapping within 0.02 / 0.03 / 0.2 %, Z 1.001 / 1.000 / 0.996,
// L 0.999 / 0.997 / 1.002, M 1.001 / 1.002 / 0.993, N 0.998 / 0.993 / 0.997. The in-plane forces differ
// more, X 1.024 / 1.003 / 0.937 and Y 0.978 / 0.967 / 1.064: the section law beyond +-1.2 rad differs (the
// next test). Per r everything agrees within 0.4 % (flapping within 0.14 %, X 0.996).
TEST_F(RotorForwardFlight, WithFirstHarmonicFlappingTheMultibladeRotorMatchesClosely) {
  const json& first = ref_.at("first_harmonic");
  //                                               b0     b1c    b1s    X     Y     Z      L      M      N
  expect_near(base_, first.at("base"), {0.001, 0.001, 0.0, 0.04, 0.04, 0.003, 0.005, 0.005, 0.004}, 0.001 * kDeg);
  expect_near(per_theta_0_, first.at("per_theta_0"), {0.001, 0.001, 0.001, 0.01, 0.05, 0.003, 0.005, 0.005, 0.01});
  expect_near(per_w_, first.at("per_w"), {0.002, 0.004, 0.002, 0.10, 0.10, 0.006, 0.005, 0.01, 0.005});
  expect_near(per_r_, first.at("per_r"), {0.002, 0.002, 0.001, 0.006, 0.002, 0.001, 0.001, 0.002, 0.001});
}

// The in-plane forces are where the elements beyond the linear range weigh most: in and near the reverse-flow
// circle the reference keeps a thin aerofoil's linear lift at a small angle, Helix's airfoil blends beyond
// +-1.2 rad into its large-angle model. With the same section law on both sides, the linear lift at every
// angle with the angle wrapped to [-pi, pi) (the reference's "wrapped" treatment, Helix's airfoil with its
// linear range over +-pi), the in-plane forces agree as closely as the rest. Measured, base / per theta_0 /
// per w: X 1.0003 / 1.0005 / 0.995, Y 0.9996 / 0.970 / 1.029, Z 1.000 / 1.001 / 0.997, L, M, N within 0.5 %,
// flapping within 0.07 %; per r every output within 0.06 %. The derivatives' Y differs by 3 % because the wrapped law jumps at +-pi, where the
// sampled elements cross it (1 % with 64 segments and 64 stations).
TEST_F(RotorForwardFlight, WithTheSameSectionLawBeyondTheLinearRangeTheInPlaceForcesAgreeToo) {
  RotorParams r = helisim_puma_rotor(ref_.at("rotor"));
  r.blade.airfoil.alpha_min_rad = -std::numbers::pi;
  r.blade.airfoil.alpha_max_rad = std::numbers::pi;
  const Responses h = responses(r, ref_);
  const json& wrapped = ref_.at("first_harmonic_wrapped");
  const json& wb = wrapped.at("base");
  const json& w0 = wrapped.at("per_theta_0");
  const json& ww = wrapped.at("per_w");
  //                   b0     b1c    b1s    X      Y      Z      L      M      N
  expect_near(h.base, wb, {0.001, 0.001, 0.0, 0.001, 0.001, 0.001, 0.005, 0.005, 0.002}, 0.001 * kDeg);
  expect_near(h.per_theta_0, w0, {0.001, 0.001, 0.001, 0.002, 0.05, 0.003, 0.005, 0.005, 0.008});
  expect_near(h.per_w, ww, {0.002, 0.002, 0.002, 0.01, 0.05, 0.005, 0.005, 0.005, 0.003});
  expect_near(h.per_r, wrapped.at("per_r"), {0.001, 0.001, 0.001, 0.001, 0.001, 0.001, 0.001, 0.001, 0.001});
  // Against the thin-aerofoil reference the base state's in-plane forces differ by 2.4 and 2.2 % (checked:
  // more than 1.5 %): the section law, not the kinematics or the hub loads, is what separates them.
  const json& thin = ref_.at("first_harmonic").at("base");
  EXPECT_GT(std::abs(base_.at("X").get<double>() / thin.at("X").get<double>() - 1.0), 0.015);
  EXPECT_GT(std::abs(base_.at("Y").get<double>() / thin.at("Y").get<double>() - 1.0), 0.015);
}

}  // namespace
}  // namespace helix::model::test
