// The node's core on the ground and with its engines (no DDS): standing on the pad, touchdown and lift-off
// events, a crash holds with its reason (also without landing gear: the CG below the terrain), the
// AircraftCommand actions, and the frame body allocates nothing with all of it.
#include "aircraft_commands.hpp"
#include "helix/analysis/ground_start.hpp"
#include "helix/analysis/trim.hpp"
#include "helix/config/aircraft_config.hpp"
#include "helix/model/rigid_body.hpp"
#include "sim_core.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

#include "../support/allocation_counter.hpp"

namespace {

using namespace helix;

const model::Model& puma() {
  static const model::Model m = [] {
    const auto loaded = config::load_aircraft(std::string(HELIX_SOURCE_DIR) + "/config/puma.xml");
    if (!loaded.config) throw std::runtime_error("config/puma.xml does not load");
    return model::make_model(loaded.config->params);
  }();
  return m;
}

node::SimCore core_at(const model::Model& m, const model::StateVector& x, const model::Inputs& u) {
  node::SimCore core(m, {}, node::SimTiming{0.01, 0.01, 1});
  core.set_trim(x, u);
  core.set_mode(node::SimMode::Advance);
  return core;
}

// A hover trim at 500 m moved to `height` m of the gear above the ground, sinking at `sink` m/s.
struct Approach {
  model::StateVector x;
  model::Inputs u;
};
Approach approach(double height, double sink) {
  const model::Model& m = puma();
  analysis::FlightCondition fc;
  fc.altitude_m = 500.0;
  const analysis::TrimResult t = analysis::trim(m, fc);
  EXPECT_TRUE(t.converged) << t.message;
  Approach a{t.x, t.u};
  double gear = -INFINITY;
  for (const model::ContactParams& c : m.params.ground.contacts) gear = std::max(gear, c.p_B.z() - m.params.mass.cg_B.z());
  a.x[model::StateLayout::kPosition + 2] = -(gear + height);
  const model::Mat3 R = model::rotation_from_quaternion(a.x.segment<4>(model::StateLayout::kQuaternion));
  a.x.segment<3>(model::StateLayout::kVelocity) += R.transpose() * model::Vec3(0.0, 0.0, sink);
  return a;
}

TEST(NodeGround, StandsOnThePadWithoutEventsAndAllocatesNothing) {
  const model::Model& m = puma();
  const analysis::TrimResult g = analysis::ground_trim(m, {});
  ASSERT_TRUE(g.converged) << g.message;
  node::SimCore core = core_at(m, g.x, g.u);
  EXPECT_TRUE(core.on_ground());
  EXPECT_EQ(core.systems().brake, 1.0);
  node::VehicleSample s;
  core.step_frame(g.u.pilot);
  const long before = helix::test::allocations();
  for (int i = 0; i < 200; ++i) {
    ASSERT_TRUE(core.step_frame(g.u.pilot)) << core.error();
    EXPECT_EQ(core.ground_event(), node::GroundEvent::None);
    core.sample(g.u.pilot, s);
  }
  EXPECT_EQ(helix::test::allocations() - before, 0);
  EXPECT_TRUE(s.on_ground);
  EXPECT_EQ(core.touchdowns(), 0u);
  EXPECT_NEAR(s.rotor_speed_radps, 28.3, 1e-6);
  EXPECT_NEAR(s.height_agl_m, g.condition.altitude_m, 1e-6);
}

// Sinking at 1 m/s onto the gear, the collective a little below the hover's: a touchdown, said with its
// time (a bounce is a lift-off and another touchdown); the crash limits are not reached; it ends on the gear.
TEST(NodeGround, TouchdownIsAnEvent) {
  const Approach a = approach(0.3, 1.0);
  node::SimCore core = core_at(puma(), a.x, a.u);
  EXPECT_FALSE(core.on_ground());
  model::PilotControls down = a.u.pilot;
  down.collective -= 0.1;
  int touchdowns = 0;
  for (int i = 0; i < 300; ++i) {
    ASSERT_TRUE(core.step_frame(down)) << core.error();
    if (core.ground_event() == node::GroundEvent::Touchdown) {
      ++touchdowns;
      EXPECT_GT(core.ground_event_time_s(), 0.1);  // 0.3 m at 1 m/s, accelerating down
    }
  }
  EXPECT_GE(touchdowns, 1);
  EXPECT_EQ(core.touchdowns(), static_cast<std::uint64_t>(touchdowns));
  EXPECT_TRUE(core.on_ground());
  // Lift-off with more collective: an event too.
  model::PilotControls up = a.u.pilot;
  up.collective += 0.1;
  bool lift_off = false;
  for (int i = 0; i < 300 && !lift_off; ++i) {
    ASSERT_TRUE(core.step_frame(up)) << core.error();
    lift_off = core.ground_event() == node::GroundEvent::LiftOff;
  }
  EXPECT_TRUE(lift_off);
  EXPECT_FALSE(core.on_ground());
}

// A snapshot of the aircraft on its gear, restored into a core that flies, is on the ground at once: no
// touchdown (nor, restoring a flying state, a lift-off) is reported for the jump.
TEST(NodeGround, RestoringAStateOnTheGearIsNoEvent) {
  const Approach a = approach(0.3, 1.0);
  node::SimCore core = core_at(puma(), a.x, a.u);
  model::PilotControls down = a.u.pilot;
  down.collective -= 0.1;
  for (int i = 0; i < 300; ++i) ASSERT_TRUE(core.step_frame(down)) << core.error();
  ASSERT_TRUE(core.on_ground());
  const model::StateVector on_gear = core.state();
  node::SimCore flying = core_at(puma(), a.x, a.u);
  ASSERT_FALSE(flying.on_ground());
  flying.restore(on_gear, 300, flying.systems());
  EXPECT_TRUE(flying.on_ground());
  ASSERT_TRUE(flying.step_frame(down)) << flying.error();
  EXPECT_EQ(flying.ground_event(), node::GroundEvent::None);
  EXPECT_EQ(flying.touchdowns(), 0u);
  core.restore(a.x, 0, core.systems());
  EXPECT_FALSE(core.on_ground());
  ASSERT_TRUE(core.step_frame(a.u.pilot)) << core.error();
  EXPECT_NE(core.ground_event(), node::GroundEvent::LiftOff);
}

// A touchdown at 5 m/s (limit 3 m/s) is a crash: Hold, the reason, the state where it hit.
TEST(NodeGround, AHardTouchdownCrashesAndHolds) {
  const Approach a = approach(0.2, 5.0);
  node::SimCore core = core_at(puma(), a.x, a.u);
  bool held = false;
  for (int i = 0; i < 50 && !held; ++i) held = !core.step_frame(a.u.pilot);
  ASSERT_TRUE(held);
  EXPECT_EQ(core.mode(), node::SimMode::Hold);
  EXPECT_EQ(core.ground_event(), node::GroundEvent::Crash);
  EXPECT_NE(std::strstr(core.error(), "crash at t="), nullptr) << core.error();
  EXPECT_NE(std::strstr(core.error(), "exceeds the sink-rate limit 3.00 m/s"), nullptr) << core.error();
  // Reset: back at the start state, no error.
  core.reset_to_trim();
  EXPECT_FALSE(core.has_error());
}

// Without landing gear the CG below the terrain is the crash.
TEST(NodeGround, WithoutGearBelowTheTerrainIsACrash) {
  model::Params p = puma().params;
  p.ground.contacts.clear();
  const model::Model m = model::make_model(p);
  analysis::FlightCondition fc;
  fc.altitude_m = 500.0;
  const analysis::TrimResult t = analysis::trim(m, fc);
  ASSERT_TRUE(t.converged) << t.message;
  model::StateVector x = t.x;
  x[model::StateLayout::kPosition + 2] = -0.05;  // CG 5 cm above the ground
  x[model::StateLayout::kVelocity + 2] = 2.0;
  node::SimCore core = core_at(m, x, t.u);
  bool held = false;
  for (int i = 0; i < 20 && !held; ++i) held = !core.step_frame(t.u.pilot);
  ASSERT_TRUE(held);
  EXPECT_NE(std::strstr(core.error(), "below the terrain (no landing gear to stand on)"), nullptr) << core.error();
}

// AircraftCommand: engine failure and restart, throttle, governor, brake; out-of-range requests refused.
TEST(NodeGround, AircraftCommandsActOnTheSystems) {
  const model::Model& m = puma();
  analysis::FlightCondition fc;
  fc.altitude_m = 500.0;
  const analysis::TrimResult t = analysis::trim(m, fc);
  node::SimCore core = core_at(m, t.x, t.u);
  char text[160];
  helix_AircraftCommand c{};
  c.request_id = 7;
  c.action = helix_ACTION_ENGINE_FAILURE;
  c.engine = 2;
  ASSERT_TRUE(node::apply_aircraft_command(core, c, text, sizeof text)) << text;
  EXPECT_STREQ(text, "AircraftCommand 7: engine 2 failed");
  EXPECT_EQ(core.engines_running(), 1);
  c.engine = 0;
  ASSERT_TRUE(node::apply_aircraft_command(core, c, text, sizeof text));
  EXPECT_EQ(core.engines_running(), 0);
  // With both engines out the rotor runs down.
  for (int i = 0; i < 100; ++i) core.step_frame(t.u.pilot);
  EXPECT_LT(core.state()[m.layout.rotor_speed], 0.9 * 28.3);
  c.action = helix_ACTION_ENGINE_RESTART;
  ASSERT_TRUE(node::apply_aircraft_command(core, c, text, sizeof text));
  EXPECT_EQ(core.engines_running(), 2);
  c.engine = 3;
  EXPECT_FALSE(node::apply_aircraft_command(core, c, text, sizeof text));
  EXPECT_STREQ(text, "AircraftCommand 7: engine 3: the configuration has 2 engines");
  // An action no enumerator names (a peer may send any 32-bit value): refused, read through its integer.
  const std::int32_t unknown = 99;
  std::memcpy(&c.action, &unknown, sizeof unknown);
  c.engine = 1;
  EXPECT_FALSE(node::apply_aircraft_command(core, c, text, sizeof text));
  EXPECT_STREQ(text, "AircraftCommand 7: unknown action 99");
  c.action = helix_ACTION_THROTTLE;
  c.value = 1.5;
  EXPECT_FALSE(node::apply_aircraft_command(core, c, text, sizeof text));
  c.value = 0.4;
  ASSERT_TRUE(node::apply_aircraft_command(core, c, text, sizeof text));
  EXPECT_EQ(core.systems().engines[0].throttle, 0.4);
  c.action = helix_ACTION_GOVERNOR_OFF;
  ASSERT_TRUE(node::apply_aircraft_command(core, c, text, sizeof text));
  EXPECT_FALSE(core.systems().governor_on);
  c.action = helix_ACTION_BRAKE;
  c.value = 1.0;
  ASSERT_TRUE(node::apply_aircraft_command(core, c, text, sizeof text));
  EXPECT_EQ(core.systems().brake, 1.0);
  // A reset restores the trim's systems.
  core.reset_to_trim();
  EXPECT_TRUE(core.systems().governor_on);
  EXPECT_EQ(core.systems().brake, 0.0);
}

// Without the rotor speed degree of freedom the engines have no state: engine and governor commands are
// refused (they would act on nothing), the brake still applies.
TEST(NodeGround, EngineCommandsRefusedWithoutRotorSpeedState) {
  model::Params p = puma().params;
  p.drive_train.rotor_speed_dof = false;
  const model::Model m = model::make_model(p);
  analysis::FlightCondition fc;
  fc.altitude_m = 500.0;
  const analysis::TrimResult t = analysis::trim(m, fc);
  ASSERT_TRUE(t.converged) << t.message;
  node::SimCore core = core_at(m, t.x, t.u);
  char text[160];
  helix_AircraftCommand c{};
  c.request_id = 3;
  c.action = helix_ACTION_ENGINE_FAILURE;
  c.engine = 1;
  EXPECT_FALSE(node::apply_aircraft_command(core, c, text, sizeof text));
  EXPECT_STREQ(text, "AircraftCommand 3: engine 1: the configuration has no engines with the rotor speed degree of freedom");
  c.action = helix_ACTION_GOVERNOR_OFF;
  EXPECT_FALSE(node::apply_aircraft_command(core, c, text, sizeof text));
  EXPECT_TRUE(core.systems().governor_on);
  c.action = helix_ACTION_BRAKE;
  c.value = 0.5;
  EXPECT_TRUE(node::apply_aircraft_command(core, c, text, sizeof text));
}

}  // namespace
