// The node's frame body without DDS: allocation-free stepping, hold/advance/reset, divergence safety and
// the pilot channel's hold/recover logic (the periodic loop: tests/timing).
#include "helix/analysis/trim.hpp"
#include "helix/config/aircraft_config.hpp"
#include "helix/model/integrator.hpp"
#include "pilot_channel.hpp"
#include "puma_trim.hpp"
#include "sim_core.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "../support/allocation_counter.hpp"

namespace {

using namespace helix;

using node_test::PumaTrim;
using node_test::puma;

node::SimCore make_core(const PumaTrim& p) {
  node::SimCore core(p.model, {}, node::SimTiming{0.01, 0.002, 5});
  core.set_trim(p.trim.x, p.trim.u);
  return core;
}

// The frame body (5 RK4 steps and the output sample) allocates nothing once constructed.
TEST(NodeCore, FrameBodyAllocatesNothing) {
  const PumaTrim& p = puma();
  node::SimCore core = make_core(p);
  core.set_mode(node::SimMode::Advance);
  node::VehicleSample sample;
  core.step_frame(p.trim.u.pilot);  // warm-up
  const long before = helix::test::allocations();
  for (int i = 0; i < 100; ++i) {
    ASSERT_TRUE(core.step_frame(p.trim.u.pilot)) << core.error();
    core.sample(p.trim.u.pilot, sample);
  }
  EXPECT_EQ(helix::test::allocations() - before, 0);
  EXPECT_EQ(core.frame(), 101u);
}

// Hold freezes sim time and state; Advance moves both; Reset returns to the trim state.
TEST(NodeCore, HoldAdvanceReset) {
  const PumaTrim& p = puma();
  node::SimCore core = make_core(p);
  model::PilotControls pushed = p.trim.u.pilot;
  pushed.longitudinal_cyclic += 0.05;
  core.set_mode(node::SimMode::Hold);
  const model::StateVector x0 = core.state();
  for (int i = 0; i < 10; ++i) core.step_frame(pushed);
  EXPECT_EQ(core.frame(), 0u);
  EXPECT_EQ((core.state() - x0).norm(), 0.0);
  core.set_mode(node::SimMode::Advance);
  for (int i = 0; i < 50; ++i) core.step_frame(pushed);
  EXPECT_EQ(core.frame(), 50u);
  EXPECT_DOUBLE_EQ(core.sim_time_s(), 0.5);
  EXPECT_GT((core.state() - x0).norm(), 1e-3);
  core.reset_to_trim();
  EXPECT_EQ((core.state() - p.trim.x).norm(), 0.0);
}

// Extreme controls make the model diverge: the core holds the last good (finite) state and says why.
TEST(NodeCore, DivergenceEndsInHoldWithoutNaN) {
  const PumaTrim& p = puma();
  node::SimCore core = make_core(p);
  core.set_mode(node::SimMode::Advance);
  model::PilotControls extreme{1.0, 1.0, 1.0, 1.0};
  extreme.collective = 50.0;  // far outside the range: the node clips, the core must survive anyway
  extreme.longitudinal_cyclic = 40.0;
  bool failed = false;
  node::VehicleSample s;
  for (int i = 0; i < 3000 && !failed; ++i) {
    failed = !core.step_frame(extreme);
    core.sample(extreme, s);
    ASSERT_TRUE(std::isfinite(s.v_B.norm()) && std::isfinite(s.euler.norm()) && std::isfinite(s.power_W));
  }
  ASSERT_TRUE(failed) << "the model did not diverge with extreme controls";
  EXPECT_EQ(core.mode(), node::SimMode::Hold);
  EXPECT_TRUE(core.has_error());
  EXPECT_TRUE(model::all_finite(core.state()));
}

// The pilot channel: trim controls before any sample, clipping, hold on loss, recovery on return.
TEST(NodeCore, PilotChannelHoldsAndRecovers) {
  model::ControlRanges ranges{{0, 1}, {-1, 1}, {-1, 1}, {-1, 1}};
  node::PilotChannel ch(ranges);
  ch.set_trim_controls({0.5, 0.1, -0.1, 0.0});
  EXPECT_DOUBLE_EQ(ch.update(nullptr, -1, 0, 0).collective, 0.5);
  EXPECT_FALSE(ch.pilot_alive());
  model::PilotControls c{1.05, 0.2, -1.1, 0.3};  // beyond the ranges within the slack: clipped (far beyond: refused)
  const auto& in = ch.update(&c, 7, 1, 0);
  EXPECT_TRUE(ch.regained_now());
  EXPECT_TRUE(ch.clipped_now());
  EXPECT_DOUBLE_EQ(in.collective, 1.0);
  EXPECT_DOUBLE_EQ(in.longitudinal_cyclic, -1.0);
  EXPECT_EQ(ch.controlling_source(), 7);
  // Writer dies (liveliness): controls held, loss reported once.
  EXPECT_DOUBLE_EQ(ch.update(nullptr, -1, 0, 0).pedal, 0.3);
  EXPECT_TRUE(ch.lost_now());
  EXPECT_FALSE(ch.update(nullptr, -1, 0, 0).pedal != 0.3);
  EXPECT_FALSE(ch.lost_now());
  // Samples stop while the writer is still alive: lost when the DDS deadline is missed, back on a sample.
  model::PilotControls d{0.4, 0, 0, 0};
  ch.update(&d, 8, 1, 0);
  EXPECT_TRUE(ch.pilot_alive());
  for (int i = 0; i < 50; ++i) ch.update(nullptr, -1, 1, 0);  // frames faster than the pilot: still alive
  EXPECT_TRUE(ch.pilot_alive());
  ch.update(nullptr, -1, 1, 1);
  EXPECT_FALSE(ch.pilot_alive());
  EXPECT_TRUE(ch.lost_now());
  ch.update(&d, 8, 1, 1);
  EXPECT_TRUE(ch.regained_now());
}

}  // namespace
