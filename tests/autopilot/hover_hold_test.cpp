// Offline closed loop on the Puma (config/puma.xml, config/autopilot.xml): the controller flying the model
// through model::rk4_step at the fdm_node's default step (model::kDefaultStep_s), 50 Hz control, 30 s of sim
// time (faster than real time).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <memory>

#include "helix/analysis/report.hpp"
#include "helix/autopilot/closed_loop.hpp"
#include "helix/config/aircraft_config.hpp"

namespace ha = helix::autopilot;

namespace {

// Stated hover-hold bounds over 30 s. From a trimmed hover with a 1 m/s forward and 0.5 m/s lateral
// kick the loops pull the aircraft back. Measured (config/autopilot.xml): 1.96 m horizontal, 0.04 m altitude,
// 0.68 deg heading; the bounds leave 1.5x (horizontal), >10x (altitude: collective loop far from its limit) and 3x.
constexpr double kHorizontalBound_m = 3.0;
constexpr double kAltitudeBound_m = 0.5;
constexpr double kHeadingBound_rad = 2.0 * M_PI / 180.0;
constexpr double kDeg = M_PI / 180.0;

struct Fixture {
  helix::model::Model model;
  ha::Gains gains;
  ha::Plan plan;
};

// Loaded once for all tests: the trim sweep is the expensive part.
const Fixture& puma() {
  static const std::unique_ptr<Fixture> f = [] {
    const auto loaded = helix::config::load_aircraft(std::string(HELIX_SOURCE_DIR) + "/config/puma.xml");
    EXPECT_TRUE(loaded.config.has_value());
    auto fx = std::make_unique<Fixture>();
    fx->model = helix::model::make_model(loaded.config->params);
    fx->gains = ha::load_gains(std::string(HELIX_SOURCE_DIR) + "/config/autopilot.xml").gains;
    fx->plan = ha::make_plan(fx->model, {0.0, 5.0, 10.0, 20.0, 30.0}, 500.0, 3);
    return fx;
  }();
  return *f;
}

}  // namespace

TEST(HoverHold, KeepsPositionAndHeadingFor30Seconds) {
  const auto& f = puma();
  ha::Controller c(f.gains, f.plan, f.model.params.controls, {ha::Mode::HoverHold, 0.0, {}});
  ha::ClosedLoopOptions o;
  o.controls_before = f.plan.hover.u.pilot;
  o.initial_velocity_offset_B = {1.0, 0.5, 0.0};
  const auto r = ha::fly(f.model, f.plan.hover.x, c, o);
  std::printf("hover hold 30 s: max horizontal %.3f m (final %.3f m), altitude %.3f m, heading %.3f deg, "
              "attitude change %.3f deg\n", r.max_horizontal_error_m, r.final_horizontal_error_m,
              r.max_altitude_error_m, r.max_heading_error_rad / kDeg, r.max_attitude_rad / kDeg);
  ASSERT_TRUE(r.finite);
  EXPECT_LT(r.max_horizontal_error_m, kHorizontalBound_m);
  EXPECT_LT(r.max_altitude_error_m, kAltitudeBound_m);
  EXPECT_LT(r.max_heading_error_rad, kHeadingBound_rad);
}

// Handover from a pilot holding off-trim controls: the first command is the pilot's controls (no jump), the
// blend moves at most (ramp slope x period) per update, and the hover is still held.
TEST(HoverHold, HandoverStartsFromTheControlsInEffect) {
  const auto& f = puma();
  ha::Controller c(f.gains, f.plan, f.model.params.controls, {ha::Mode::HoverHold, 0.0, {}});
  ha::ClosedLoopOptions o;
  o.duration_s = 10.0;
  o.controls_before = f.plan.hover.u.pilot;
  o.controls_before.collective += 0.03;
  o.controls_before.longitudinal_cyclic -= 0.05;
  o.controls_before.pedal += 0.05;
  const auto r = ha::fly(f.model, f.plan.hover.x, c, o);
  ASSERT_TRUE(r.finite);
  EXPECT_DOUBLE_EQ(r.first_controls.collective, o.controls_before.collective);
  EXPECT_DOUBLE_EQ(r.first_controls.pedal, o.controls_before.pedal);
  // Bound on a step: the blend of two control histories each moving slowly; 0.02 pilot units (2 % of travel)
  // per 20 ms update is far below a visible jerk and far above rounding.
  EXPECT_LT(r.max_control_step, 0.02);
  std::printf("handover: max control step %.4f per update, max horizontal %.3f m\n", r.max_control_step,
              r.max_horizontal_error_m);
}

// Attitude hold keeps the engagement attitude and heading (no position loop).
TEST(AttitudeHold, KeepsAttitudeAndHeading) {
  const auto& f = puma();
  ha::Controller c(f.gains, f.plan, f.model.params.controls, {ha::Mode::Attitude, 0.0, {}});
  ha::ClosedLoopOptions o;
  o.duration_s = 10.0;
  o.controls_before = f.plan.hover.u.pilot;
  const auto r = ha::fly(f.model, f.plan.hover.x, c, o);
  ASSERT_TRUE(r.finite);
  EXPECT_LT(r.max_attitude_rad, 1.0 * kDeg);
  EXPECT_LT(r.max_heading_error_rad, kHeadingBound_rad);
}

// A `helix-analyze sweep --csv` table (written here with analysis::trim_csv_header/row) reads back as the trims
// it was written from; attitudes converted from degrees.
TEST(Schedule, ReadsTheSweepCsvOfHelixAnalyze) {
  const auto& f = puma();
  const std::string path = testing::TempDir() + "autopilot_sweep.csv";
  std::vector<helix::analysis::TrimResult> trims;
  {
    std::ofstream out(path);
    out.precision(17);
    const auto header = helix::analysis::trim_csv_header(f.model);
    for (size_t i = 0; i < header.size(); ++i) out << (i ? "," : "") << header[i];
    out << "\n";
    for (double v : {0.0, 10.0, 20.0}) {
      helix::analysis::FlightCondition fc;
      fc.airspeed_mps = v, fc.altitude_m = 500.0;
      trims.push_back(helix::analysis::trim(f.model, fc));
      const auto row = helix::analysis::trim_csv_row(f.model, trims.back());
      for (size_t i = 0; i < row.size(); ++i) out << (i ? "," : "") << row[i];
      out << "\n";
    }
  }
  const auto points = ha::read_trim_csv(path);
  ASSERT_EQ(points.size(), 3u);
  // 17 significant digits written: the values come back to rounding (degrees -> radians adds one rounding).
  constexpr double kCsvTol = 1e-14;
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(points[i].airspeed_mps, trims[i].condition.airspeed_mps, kCsvTol);
    EXPECT_NEAR(points[i].value[ha::kCollective], trims[i].u.pilot.collective, kCsvTol);
    EXPECT_NEAR(points[i].value[ha::kPedal], trims[i].u.pilot.pedal, kCsvTol);
    EXPECT_NEAR(points[i].value[ha::kTheta], trims[i].theta_rad, kCsvTol);
    EXPECT_NEAR(points[i].value[ha::kPhi], trims[i].phi_rad, kCsvTol);
  }
}
