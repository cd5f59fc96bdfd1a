// Induced-power factor and ground effect on the main rotor's inflow, through the rotor trim: the steady
// uniform inflow in hover is kappa k_G times momentum theory's sqrt(C_T / 2) at the thrust the rotor makes
// (rotor_wake.hpp, model.cpp's scaled inflow), so the induced power T v_i drops by k_G in ground effect
// (Cheeseman & Bennett's closed form at constant thrust).
#include "puma_fixture.hpp"

#include "helix/analysis/trim.hpp"
#include "helix/model/rotor_wake.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace helix::analysis {
namespace {

using testing::config_model;

// The factor k_G itself: its closed form evaluated by the model with the hub height from the state (rounding).
constexpr double kFactorTolerance = 1e-9;
// lambda_0 against sqrt(C_T / 2) with C_T from the hub's vertical force: the blade-element forcing and the
// hub force differ by the cosine of the coning and the in-plane terms (~0.1 %); 5e-3 covers it.
constexpr double kMomentumTolerance = 5e-3;
// Ratios of two such trims, where those terms nearly cancel.
constexpr double kRatioTolerance = 2e-3;

struct HoverRotor {
  double lambda_0 = 0.0;  // steady uniform inflow
  double ct = 0.0;        // its forcing: the blade elements' thrust coefficient
  double k_ground = 1.0;
};

// Rotor trim of the Helisim Puma with uniform inflow, at rest at sea level (the CG at altitude 0) above flat
// ground placed so that the hub is `hub_height_m` above it, collective 0.55.
HoverRotor hover_rotor(double hub_height_m, double kappa, bool ground_effect) {
  model::Params p = config_model("validation/puma_helisim.xml").params;
  p.rotors[0].inflow = {model::InflowKind::Uniform, 0, 1, 1};
  p.rotors[0].azimuth_stations = 0;
  p.rotors[0].induced_power_factor = kappa;
  p.rotors[0].ground_effect = ground_effect ? model::GroundEffectModel::CheesemanBennett : model::GroundEffectModel::None;
  const model::Model m = model::make_model(p);
  const double hub_above_cg = -(p.rotors[0].hub.p_BF_B - p.mass.cg_B).z();
  model::Environment env;
  env.ground_elevation_m = hub_above_cg - hub_height_m;
  model::StateVector x = model::make_state(m, model::Vec3::Zero(), 0.0, 0.0, 0.0, model::Vec3::Zero());
  model::Inputs u;
  u.pilot.collective = 0.55;
  TrimOptions options;
  options.env = env;
  const DerivativeFunction f = model_derivatives(m, env);
  trim_rotor_states(m, f, x, u, options);
  model::Outputs o;
  model::EvalOptions steady;
  steady.rotor_body_acceleration_coupling = false;
  model::derivatives(m, x, u, env, 0.0, &o, steady);
  HoverRotor h;
  h.lambda_0 = x[m.layout.rotors[0].inflow];
  h.k_ground = o.rotors[0].ground_effect_factor;
  // Sea-level density (ISA at the CG's altitude 0, as the model evaluates it), disc area and tip speed.
  h.ct = o.rotors[0].thrust_N / (1.225 * std::numbers::pi * 7.5 * 7.5 * std::pow(27.0 * 7.5, 2));
  return h;
}

TEST(InducedPower, TheFactorScalesMomentumTheorysHoverInflow) {
  const HoverRotor ideal = hover_rotor(1000.0, 1.0, false), real = hover_rotor(1000.0, 1.15, false);
  // lambda = kappa sqrt(C_T / 2), the thrust coefficient taken from the hub force (blade weight share).
  EXPECT_NEAR(ideal.lambda_0 / std::sqrt(ideal.ct / 2.0), 1.0, kMomentumTolerance);
  EXPECT_NEAR(real.lambda_0 / std::sqrt(real.ct / 2.0), 1.15, 1.15 * kMomentumTolerance);
  EXPECT_NEAR(real.lambda_0 / std::sqrt(real.ct) / (ideal.lambda_0 / std::sqrt(ideal.ct)), 1.15, kRatioTolerance);
}

TEST(GroundEffect, HoverInducedPowerAtHalfAndOneRadiusFollowsCheesemanBennett) {
  const double R = 7.5;
  const HoverRotor oge = hover_rotor(1000.0, 1.0, true);
  EXPECT_NEAR(oge.k_ground, 1.0, 1e-5);  // 1000 m: (R / 4z)^2 = 3.5e-6
  for (double z_over_R : {0.5, 1.0}) {
    const HoverRotor ige = hover_rotor(z_over_R * R, 1.0, true);
    const double k = 1.0 - std::pow(1.0 / (4.0 * z_over_R), 2);  // hover: mu = 0
    EXPECT_NEAR(ige.k_ground, k, kFactorTolerance) << z_over_R;
    // Induced velocity per momentum velocity at the thrust made: k_G (the same blade-weight share cancels).
    const double ratio = (ige.lambda_0 / std::sqrt(ige.ct)) / (oge.lambda_0 / std::sqrt(oge.ct));
    EXPECT_NEAR(ratio, k, kRatioTolerance) << z_over_R;
    // At the same collective the rotor in ground effect makes more thrust (less inflow, more angle of attack).
    EXPECT_GT(ige.ct, oge.ct) << z_over_R;
  }
}

}  // namespace
}  // namespace helix::analysis
