// What the node lets in: PilotControls refused when non-finite or far outside the <metrics> ranges (last
// good controls kept, the writer still present), TrimCommand and SimControl checked field by field, random
// bytes in every PilotControls field never reaching the state, no non-finite sample ever published, a
// divergence Hold left by a Reset, and the trim worker that keeps re-trims off the frame loop.
#include "commands.hpp"
#include "helix/config/aircraft_config.hpp"
#include "helix/model/integrator.hpp"
#include "pilot_channel.hpp"
#include "puma_trim.hpp"
#include "sim_core.hpp"
#include "wire.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <thread>

namespace {

using namespace helix;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

using node_test::PumaTrim;
using node_test::puma;

// A double made of 8 random bytes (any bit pattern: NaNs, infinities, denormals, huge and tiny values).
double random_bits(std::mt19937_64& rng) {
  const std::uint64_t bits = rng();
  double d;
  std::memcpy(&d, &bits, sizeof d);
  return d;
}

TEST(NodeInput, NonFinitePilotControlsAreRefusedAndTheLastGoodKept) {
  const auto& ranges = puma().model.params.controls;
  node::PilotChannel ch(ranges);
  ch.set_trim_controls({0.5, 0.0, 0.0, 0.0});
  const model::PilotControls good{0.6, 0.1, -0.1, 0.2};
  ch.update(&good, 7, 1, 0);
  ASSERT_TRUE(ch.pilot_alive());
  for (const model::PilotControls bad : {model::PilotControls{kNaN, kNaN, kNaN, kNaN}, model::PilotControls{0.6, kInf, 0.0, 0.0},
                                         model::PilotControls{1e308, 0.0, 0.0, 0.0}, model::PilotControls{0.6, 0.0, 0.0, -kInf}}) {
    const model::PilotControls& in_effect = ch.update(&bad, 9, 1, 0);
    EXPECT_TRUE(ch.rejected_now());
    EXPECT_EQ(in_effect.collective, good.collective);
    EXPECT_EQ(in_effect.lateral_cyclic, good.lateral_cyclic);
    EXPECT_EQ(in_effect.pedal, good.pedal);
    EXPECT_TRUE(ch.pilot_alive()) << "a writer that keeps sending is present, whatever it sends";
    EXPECT_EQ(ch.controlling_source(), 7) << "a refused sample does not take control";
  }
  EXPECT_EQ(ch.rejected_samples(), 4u);
  // A non-finite sim time in the sample is refused too.
  ch.update(&good, 7, 1, 0, kNaN);
  EXPECT_TRUE(ch.rejected_now());
  // The writer stops: liveliness, not the refusals, says the pilot is lost.
  ch.update(nullptr, -1, 0, 0);
  EXPECT_FALSE(ch.pilot_alive());
  EXPECT_TRUE(ch.lost_now());
}

TEST(NodeInput, SlightlyOutOfRangeIsClippedFarOutOfRangeRefused) {
  const auto& ranges = puma().model.params.controls;
  node::PilotChannel ch(ranges);
  const double width = ranges.collective.max - ranges.collective.min;
  const model::PilotControls slightly{ranges.collective.max + 0.5 * node::PilotChannel::kRangeSlack * width, 0.0, 0.0, 0.0};
  EXPECT_EQ(ch.update(&slightly, 1, 1, 0).collective, ranges.collective.max);
  EXPECT_TRUE(ch.clipped_now());
  EXPECT_FALSE(ch.rejected_now());
  const model::PilotControls far{ranges.collective.max + 2.0 * node::PilotChannel::kRangeSlack * width, 0.0, 0.0, 0.0};
  EXPECT_EQ(ch.update(&far, 1, 1, 0).collective, ranges.collective.max);
  EXPECT_TRUE(ch.rejected_now());
}

// Property: whatever bytes arrive in the PilotControls fields, the state and every published sample stay
// finite. Each field is either 8 random bytes or a random value around its range (so that accepted and
// refused samples alternate); a divergence from wild but valid controls is left by a Reset, as a user would.
TEST(NodeInput, RandomBytesInEveryPilotControlsFieldKeepTheStateFinite) {
  const PumaTrim& p = puma();
  const auto& r = p.model.params.controls;
  node::PilotChannel ch(r);
  ch.set_trim_controls(p.trim.u.pilot);
  node::SimCore core(p.model, {}, node::SimTiming{0.01, 0.002, 5});
  core.set_trim(p.trim.x, p.trim.u);
  core.set_mode(node::SimMode::Advance);
  std::mt19937_64 rng(20240611);  // fixed seed: the same sequence every run
  std::uniform_real_distribution<double> unit(-0.2, 1.2);
  const auto field = [&](const model::Range& range) {
    return rng() % 2 == 0 ? random_bits(rng) : range.min + unit(rng) * (range.max - range.min);
  };
  node::VehicleSample published;
  int refused = 0, divergences = 0, frames = 0;
  for (int i = 0; i < 1500; ++i) {
    const model::PilotControls c{field(r.collective), field(r.lateral_cyclic), field(r.longitudinal_cyclic), field(r.pedal)};
    const double writer_time = rng() % 4 == 0 ? random_bits(rng) : 0.0;
    const model::PilotControls& in_effect = ch.update(&c, static_cast<int>(rng()), 1, 0, writer_time);
    refused += ch.rejected_now() ? 1 : 0;
    ASSERT_TRUE(std::isfinite(in_effect.collective) && std::isfinite(in_effect.lateral_cyclic) &&
                std::isfinite(in_effect.longitudinal_cyclic) && std::isfinite(in_effect.pedal));
    if (!core.step_frame(in_effect)) {
      ++divergences;
      core.reset_to_trim();
      core.set_mode(node::SimMode::Advance);
    }
    ASSERT_TRUE(model::all_finite(core.state())) << "frame " << i;
    core.sample(in_effect, published);
    ASSERT_TRUE(node::all_finite(published)) << "frame " << i;
    frames = static_cast<int>(core.frame());
  }
  std::printf("1500 random samples: %d refused, %d divergences left by a reset, %d frames advanced\n", refused,
              divergences, frames);
  EXPECT_GT(refused, 500);
  EXPECT_LT(refused, 1500);
}

// A sample whose outputs would be non-finite is not produced: the last good one stays.
TEST(NodeInput, NonFiniteOutputsAreNeverPublished) {
  const PumaTrim& p = puma();
  node::SimCore core(p.model, {}, node::SimTiming{0.01, 0.002, 5});
  core.set_trim(p.trim.x, p.trim.u);
  node::VehicleSample s;
  ASSERT_TRUE(core.sample(p.trim.u.pilot, s));
  const double power = s.power_W;
  EXPECT_FALSE(core.sample({kNaN, 0.0, 0.0, 0.0}, s));
  EXPECT_EQ(s.power_W, power);
  EXPECT_TRUE(node::all_finite(s));
}

// Full deflection diverges into a Hold; a Reset leaves it and the trim flies again.
TEST(NodeInput, DivergenceHoldIsLeftByAReset) {
  const PumaTrim& p = puma();
  node::SimCore core(p.model, {}, node::SimTiming{0.01, 0.002, 5});
  core.set_trim(p.trim.x, p.trim.u);
  core.set_mode(node::SimMode::Advance);
  const auto& r = p.model.params.controls;
  const model::PilotControls full{r.collective.max, r.lateral_cyclic.max, r.longitudinal_cyclic.max, r.pedal.max};
  bool diverged = false;
  for (int i = 0; i < 6000 && !diverged; ++i) diverged = !core.step_frame(full);
  ASSERT_TRUE(diverged) << "full deflection did not diverge within 60 s";
  ASSERT_EQ(core.mode(), node::SimMode::Hold);
  core.reset_to_trim();
  EXPECT_FALSE(core.has_error());
  core.set_mode(node::SimMode::Advance);
  const auto frame = core.frame();
  for (int i = 0; i < 100; ++i) ASSERT_TRUE(core.step_frame(p.trim.u.pilot)) << core.error();
  EXPECT_EQ(core.frame(), frame + 100);
}

helix_TrimCommand good_command() {
  helix_TrimCommand c{};
  c.vehicle_id = 1, c.request_id = 3, c.airspeed_mps = 30.0, c.altitude_m = 500.0;
  c.turn_radius_m = kInf, c.turn = helix_TURN_NONE, c.after = helix_AFTER_TRIM_RUN;
  return c;
}

TEST(NodeInput, TrimCommandFieldsAreChecked) {
  analysis::FlightCondition fc;
  char why[160];
  ASSERT_TRUE(node::from_wire(good_command(), fc, why, sizeof why)) << why;
  const auto refused = [&](auto change, const char* text) {
    helix_TrimCommand c = good_command();
    change(c);
    EXPECT_FALSE(node::from_wire(c, fc, why, sizeof why)) << text;
    EXPECT_NE(std::strstr(why, "TrimCommand 3"), nullptr) << why;
  };
  refused([](auto& c) { c.airspeed_mps = kNaN; }, "NaN airspeed");
  refused([](auto& c) { c.airspeed_mps = 1e308; }, "huge airspeed");
  refused([](auto& c) { c.altitude_m = kInf; }, "infinite altitude");
  refused([](auto& c) { c.altitude_m = -1e6; }, "altitude far below sea level");
  refused([](auto& c) { c.flight_path_angle_rad = kNaN; }, "NaN flight-path angle");
  refused([](auto& c) { c.track_angle_rad = 1e300; }, "huge track angle");
  refused([](auto& c) { c.turn_radius_m = -5.0; }, "negative turn radius");
  refused([](auto& c) { c.turn_radius_m = kNaN; }, "NaN turn radius");
  refused([](auto& c) { c.turn = static_cast<helix_TurnDirection>(7); }, "unknown turn");
  refused([](auto& c) { c.after = static_cast<helix_AfterTrim>(-1); }, "unknown after");
  // Random bytes: refused, or a finite condition inside the limits.
  std::mt19937_64 rng(7);
  for (int i = 0; i < 2000; ++i) {
    helix_TrimCommand c{};
    for (std::size_t b = 0; b < sizeof c; ++b) reinterpret_cast<unsigned char*>(&c)[b] = static_cast<unsigned char>(rng());
    if (!node::from_wire(c, fc, why, sizeof why)) continue;
    EXPECT_TRUE(std::isfinite(fc.airspeed_mps) && fc.airspeed_mps <= node::kMaxTrimAirspeed_mps);
    EXPECT_TRUE(std::isfinite(fc.altitude_m) && std::isfinite(fc.track_angle_rad) && fc.turn_radius_m > 0.0);
  }
}

TEST(NodeInput, SimControlStateIsChecked) {
  char why[160];
  for (auto state : {helix_SIM_HOLD_CURRENT, helix_SIM_ADVANCE, helix_SIM_RESET})
    EXPECT_TRUE(node::valid(helix_SimControl{1, 2, state, helix_SIM_ACTION_NONE, 0, 0.0}, why, sizeof why));
  EXPECT_FALSE(node::valid(helix_SimControl{1, 2, static_cast<helix_SimState>(5), helix_SIM_ACTION_NONE, 0, 0.0}, why, sizeof why));
  EXPECT_NE(std::strstr(why, "SimControl 2: requested state 5"), nullptr) << why;
}

// An action replaces the state change (its `requested` is not looked at); an unknown action or a seek to a
// non-finite time is refused.
TEST(NodeInput, SimControlActionIsChecked) {
  char why[200];
  for (auto action : {helix_SIM_SAVE_SNAPSHOT, helix_SIM_RESTORE_SNAPSHOT, helix_SIM_SEEK})
    EXPECT_TRUE(node::valid(helix_SimControl{1, 3, static_cast<helix_SimState>(9), action, 1, 2.0}, why, sizeof why));
  EXPECT_FALSE(node::valid(helix_SimControl{1, 4, helix_SIM_HOLD_CURRENT, static_cast<helix_SimAction>(7), 0, 0.0}, why, sizeof why));
  EXPECT_NE(std::strstr(why, "SimControl 4: action 7"), nullptr) << why;
  EXPECT_FALSE(node::valid(helix_SimControl{1, 5, helix_SIM_HOLD_CURRENT, helix_SIM_SEEK, 0, NAN}, why, sizeof why));
  EXPECT_NE(std::strstr(why, "seek time"), nullptr) << why;
}

// Requests handed over faster than trims run are coalesced: the newest one is the one answered last.
TEST(NodeInput, TrimWorkerCoalescesAndAnswersTheNewest) {
  const PumaTrim& p = puma();
  node::TrimWorker worker(p.model, node::TrimSite{}, 0.002, p.trim);
  int coalesced = 0;
  for (unsigned id = 1; id <= 3; ++id) {
    node::TrimRequest request{p.trim.condition, id, true};
    request.condition.airspeed_mps = 20.0 + id;
    for (bool accepted = false; !accepted;) coalesced += worker.submit(request, accepted) ? 1 : 0;
  }
  EXPECT_GE(coalesced, 1);
  EXPECT_TRUE(worker.busy());
  node::TrimOutcome outcome;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (outcome.request.request_id != 3 && std::chrono::steady_clock::now() < end) {
    if (!worker.take_result(outcome)) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_EQ(outcome.request.request_id, 3u);
  EXPECT_TRUE(outcome.result.converged) << outcome.result.message;
  EXPECT_NEAR(outcome.request.condition.airspeed_mps, 23.0, 0.0);
  EXPECT_FALSE(worker.busy());
}

TEST(NodeInput, LineLimiterCountsWhatItDoesNotSay) {
  node::LineLimiter limiter(std::chrono::milliseconds(100));
  std::uint64_t suppressed = 99;
  EXPECT_TRUE(limiter.allow(0, suppressed));
  EXPECT_EQ(suppressed, 0u);
  for (int i = 1; i <= 5; ++i) EXPECT_FALSE(limiter.allow(i * 1'000'000, suppressed));
  EXPECT_TRUE(limiter.allow(150'000'000, suppressed));
  EXPECT_EQ(suppressed, 5u);
}

}  // namespace
