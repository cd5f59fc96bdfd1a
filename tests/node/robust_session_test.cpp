// fdm_node when data goes bad, one test per defect: NaN controls must not freeze it, inf/1e308 controls are
// refused rather than clipped to full deflection, a divergence Hold is left by a Reset and by a re-trim, a
// second VehicleState writer is reported, and a flood of TrimCommands and SimControls does not stall the
// frame loop. Each test has its own DDS domain (200..209).
#include "session_support.hpp"

#include <gtest/gtest.h>

#include <signal.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <string>
#include <thread>
#include <vector>

namespace {

using namespace std::chrono_literals;
using helix::dds::Participant;
using helix::dds::Profile;
using namespace helix::node_test;  // start_node, start_pilot, wait_for

// Every double of a VehicleState (the fields from x_n_m to power_w are contiguous doubles).
bool all_finite(const helix_VehicleState& s) {
  const double* first = &s.x_n_m;
  for (const double* p = first; p != &s.power_w + 1; ++p)
    if (!std::isfinite(*p)) return false;
  return std::isfinite(s.sim_time_s);
}

// Takes every VehicleState the lossless reader holds; false (with the frame) at the first non-finite one.
::testing::AssertionResult states_finite(helix::dds::Reader<helix_VehicleState>& states, int& checked) {
  helix_VehicleState buf[256];
  for (int n; (n = states.take(buf, 256)) > 0;)
    for (int i = 0; i < n; ++i, ++checked)
      if (!all_finite(buf[i])) return ::testing::AssertionFailure() << "non-finite VehicleState at frame " << buf[i].frame;
  return ::testing::AssertionSuccess();
}

bool has_error(const helix_SimStatus& s, const char* text) { return std::string(s.last_error).find(text) != std::string::npos; }

// NaN controls (what pilot_input_node --initial-controls nan,nan,nan,nan publishes) must not freeze the sim or
// reach the wire: refused at the door, the sim advances on the last good (trim) controls, the pilot is
// present while it writes and lost when it dies.
TEST(RobustSession, NanControlsAreRefusedAndTheSimKeepsAdvancing) {
  Participant p(200);
  helix::dds::Reader<helix_VehicleState> states(p, Profile::StreamLossless, {0.01, 2000, 0});
  helix::dds::Reader<helix_SimStatus> status(p, Profile::Event);
  auto node = start_node(200);
  ASSERT_TRUE(node->wait_output("running at", 30s)) << node->output();
  auto pilot = start_pilot(200, 31, {"nan", "nan", "nan", "nan"});
  helix_SimStatus s{};
  ASSERT_TRUE(wait_for<helix_SimStatus>(status, [](auto& st) { return st.inputs.rejected_pilot_controls > 100; }, 20s, &s))
      << node->output();
  EXPECT_EQ(s.state, helix_SIM_ADVANCE) << s.last_error;
  EXPECT_TRUE(s.pilot_alive) << "a live writer of refused samples is still a present pilot";
  EXPECT_TRUE(has_error(s, "PilotControls from source 31 refused")) << s.last_error;
  const auto frame_then = s.frame;
  ASSERT_TRUE(wait_for<helix_SimStatus>(status, [&](auto& st) { return st.frame > frame_then + 100; }, 10s))
      << "the sim must keep advancing\n" << node->output();
  pilot->signal(SIGKILL);
  ASSERT_TRUE(wait_for<helix_SimStatus>(status, [](auto& st) { return !st.pilot_alive; }, 10s));
  int checked = 0;
  EXPECT_TRUE(states_finite(states, checked));
  EXPECT_GT(checked, 100);
  node->signal(SIGTERM);
  ASSERT_EQ(node->wait_exit(10s), 0) << node->output();
  // Reported once (stderr), counted in SimStatus and the summary.
  const std::string out = node->output();
  const std::string line = "PilotControls from source 31 refused";
  EXPECT_EQ(out.find(line), out.rfind(line)) << out;
  EXPECT_NE(out.find("refused at reception: "), std::string::npos) << out;
}

// inf and 1e308 are refused, not clipped to full deflection (which would diverge and latch the Hold).
TEST(RobustSession, InfiniteAndHugeControlsAreRefusedNotClipped) {
  Participant p(201);
  helix::dds::Reader<helix_SimStatus> status(p, Profile::Event);
  auto node = start_node(201, {"--realtime-factor", "2"});
  ASSERT_TRUE(node->wait_output("running at", 30s)) << node->output();
  auto pilot = start_pilot(201, 32, {"inf", "1e308", "-inf", "-1e308"});
  helix_SimStatus s{};
  // 20 s of sim time with those samples arriving: refused, no divergence.
  ASSERT_TRUE(wait_for<helix_SimStatus>(status, [](auto& st) { return st.sim_time_s > 20.0; }, 60s, &s)) << node->output();
  EXPECT_EQ(s.state, helix_SIM_ADVANCE) << s.last_error;
  EXPECT_GT(s.inputs.rejected_pilot_controls, 100u);
  EXPECT_FALSE(has_error(s, "diverged")) << s.last_error;
}

// Full (valid) deflection from a rogue writer diverges into a Hold. A Reset leaves it (and Advance flies
// again), and so does a re-trim with AFTER_TRIM_RUN: nothing stays latched.
TEST(RobustSession, DivergenceHoldIsLeftByResetAndByRetrim) {
  Participant p(202);
  helix::dds::Reader<helix_SimStatus> status(p, Profile::Event);
  helix::dds::Reader<helix_TrimResult> trims(p, Profile::Event);
  helix::dds::Writer<helix_SimControl> control(p, Profile::Event);
  helix::dds::Writer<helix_TrimCommand> command(p, Profile::Event);
  auto node = start_node(202, {"--realtime-factor", "2"});
  ASSERT_TRUE(node->wait_output("running at", 30s)) << node->output();
  const auto diverge = [&](int source) {
    auto rogue = start_pilot(202, source, {"1", "1", "1", "1"});
    const bool held = wait_for<helix_SimStatus>(
        status, [](auto& st) { return st.state == helix_SIM_HOLD_CURRENT && has_error(st, "diverged"); }, 90s);
    rogue->signal(SIGKILL);
    return held;
  };
  ASSERT_TRUE(diverge(41)) << node->output();
  // Reset: back to the trim, holding, error cleared; Advance flies on.
  control.write({1, 11, helix_SIM_RESET, helix_SIM_ACTION_NONE, 0, 0.0});
  ASSERT_TRUE(wait_for<helix_SimStatus>(status, [](auto& st) { return st.last_request_id == 11 && st.last_error[0] == '\0'; }, 10s));
  control.write({1, 12, helix_SIM_ADVANCE, helix_SIM_ACTION_NONE, 0, 0.0});
  helix_SimStatus s{};
  ASSERT_TRUE(wait_for<helix_SimStatus>(status, [](auto& st) { return st.last_request_id == 12 && st.state == helix_SIM_ADVANCE; }, 10s, &s));
  const auto frame = s.frame;
  EXPECT_TRUE(wait_for<helix_SimStatus>(status, [&](auto& st) { return st.frame > frame + 100 && st.state == helix_SIM_ADVANCE; }, 20s));
  // Diverge again, then a re-trim that runs after it.
  ASSERT_TRUE(diverge(42)) << node->output();
  helix_TrimCommand c{};
  c.vehicle_id = 1, c.request_id = 13, c.airspeed_mps = 25.0, c.altitude_m = 500.0;
  c.turn_radius_m = INFINITY, c.turn = helix_TURN_NONE, c.after = helix_AFTER_TRIM_RUN;
  command.write(c);
  helix_TrimResult r{};
  ASSERT_TRUE(wait_for<helix_TrimResult>(trims, [](auto& t) { return t.request_id == 13; }, 60s, &r)) << node->output();
  EXPECT_TRUE(r.converged) << r.message;
  ASSERT_TRUE(wait_for<helix_SimStatus>(status, [](auto& st) { return st.state == helix_SIM_ADVANCE && st.last_error[0] == '\0'; }, 10s, &s));
  const auto after_trim = s.frame;
  EXPECT_TRUE(wait_for<helix_SimStatus>(status, [&](auto& st) { return st.frame > after_trim + 100; }, 20s));
}

// A second writer of VehicleState with the session's vehicle id is detected by the FDM and reported.
TEST(RobustSession, SecondVehicleStateWriterIsReported) {
  Participant p(203);
  helix::dds::Reader<helix_SimStatus> status(p, Profile::Event);
  helix::dds::Writer<helix_VehicleState> rogue(p, Profile::Stream, {0.01, 0, 0});
  auto node = start_node(203);
  ASSERT_TRUE(node->wait_output("running at", 30s)) << node->output();
  helix_VehicleState fake{};
  fake.vehicle_id = 1;
  fake.altitude_m = -12345.0;
  fake.u_mps = NAN;
  for (int i = 0; i < 200; ++i) {
    fake.frame = static_cast<unsigned long long>(i);
    rogue.write(fake);
    std::this_thread::sleep_for(5ms);
  }
  helix_SimStatus s{};
  ASSERT_TRUE(wait_for<helix_SimStatus>(status, [](auto& st) { return st.inputs.foreign_state_samples > 50; }, 10s, &s))
      << node->output();
  EXPECT_TRUE(has_error(s, "a second VehicleState writer publishes this vehicle id")) << s.last_error;
}

// Counts VehicleStates (one per frame, held or not) and the newest frame number, on a thread.
struct FrameCounter {
  Participant& p;
  helix::dds::Reader<helix_VehicleState> states{p, Profile::StreamLossless, {0.01, 2000, 0}};
  std::atomic<long> samples{0};
  std::atomic<unsigned long long> frame{0};
  std::atomic<bool> stop{false};
  std::thread thread{[this] {
    helix_VehicleState buf[256];
    while (!stop) {
      const int n = states.take(buf, 256);
      for (int i = 0; i < n; ++i) frame = std::max<unsigned long long>(frame, buf[i].frame);
      samples += n > 0 ? n : 0;
      std::this_thread::sleep_for(2ms);
    }
  }};
  explicit FrameCounter(Participant& participant) : p(participant) {}
  ~FrameCounter() {
    stop = true;
    thread.join();
  }
  // Published samples and frames advanced per wall second over `span`, while `during` runs every 1 ms.
  std::pair<double, double> rates(std::chrono::milliseconds span, const std::function<void(int)>& during) {
    const long s0 = samples;
    const auto f0 = frame.load();
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; std::chrono::steady_clock::now() - t0 < span; ++i) {
      if (during) during(i);
      std::this_thread::sleep_for(1ms);
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return {static_cast<double>(samples - s0) / wall, static_cast<double>(frame - f0) / wall};
  }
};

// 1 kHz TrimCommands must not stretch sim time against wall time unseen (re-trims inside the loop, left out
// of the statistics, would): they are coalesced and run beside the loop, so the frames keep their period. SimControl toggles at 1 kHz do not stall it either. Rates are compared as ratios
// within one run (the machine is shared).
TEST(RobustSession, CommandFloodDoesNotStallTheFrames) {
  Participant p(204);
  helix::dds::Reader<helix_SimStatus> status(p, Profile::Event);
  helix::dds::Reader<helix_TrimResult> trims(p, Profile::Event);
  helix::dds::Writer<helix_TrimCommand> command(p, Profile::Event);
  helix::dds::Writer<helix_SimControl> control(p, Profile::Event);
  FrameCounter counter(p);
  auto node = start_node(204, {"--sched", "fifo", "--priority", "50"});
  ASSERT_TRUE(node->wait_output("running at", 30s)) << node->output();
  std::this_thread::sleep_for(1s);
  const auto quiet = counter.rates(3s, nullptr);
  helix_TrimCommand c{};
  c.vehicle_id = 1, c.altitude_m = 500.0, c.turn_radius_m = INFINITY, c.turn = helix_TURN_NONE, c.after = helix_AFTER_TRIM_RUN;
  unsigned last_id = 0;
  const auto trim_flood = counter.rates(3s, [&](int i) {
    c.request_id = last_id = 100 + static_cast<unsigned>(i);
    c.airspeed_mps = 30.0 + (i % 2);
    command.write(c);
  });
  const auto toggle_flood = counter.rates(3s, [&](int i) {
    control.write({1, 100000u + static_cast<unsigned>(i), i % 2 == 0 ? helix_SIM_HOLD_CURRENT : helix_SIM_ADVANCE, helix_SIM_ACTION_NONE, 0, 0.0});
  });
  control.write({1, 200000u, helix_SIM_ADVANCE, helix_SIM_ACTION_NONE, 0, 0.0});
  std::printf("VehicleState per wall second: quiet %.1f (frames %.1f), TrimCommand flood %.1f (frames %.1f), "
              "SimControl flood %.1f\n", quiet.first, quiet.second, trim_flood.first, trim_flood.second, toggle_flood.first);
  // The frame loop keeps its period within the noise of a shared machine (the failure was a 25 % stall of
  // sim time; 10 % is well above the run-to-run noise of the quiet rate).
  constexpr double kKeptPeriod = 0.9;
  EXPECT_GT(trim_flood.first, kKeptPeriod * quiet.first);
  EXPECT_GT(trim_flood.second, kKeptPeriod * quiet.second) << "sim time fell behind wall time during the flood";
  EXPECT_GT(toggle_flood.first, kKeptPeriod * quiet.first);
  // The newest TrimCommand is answered; most of the others were coalesced and counted.
  EXPECT_TRUE(wait_for<helix_TrimResult>(trims, [&](auto& t) { return t.request_id == last_id; }, 30s)) << node->output();
  helix_SimStatus s{};
  ASSERT_TRUE(wait_for<helix_SimStatus>(status, [](auto& st) { return st.last_request_id == 200000u; }, 10s, &s));
  EXPECT_GT(s.inputs.coalesced_trim_commands, 100u);
  // The time spent on commands is part of each frame's compute time (and of its overrun check).
  EXPECT_GT(s.inputs.command_max_s, 0.0);
  EXPECT_LE(s.inputs.command_max_s, s.compute_max_s);
  node->signal(SIGTERM);
  ASSERT_EQ(node->wait_exit(10s), 0) << node->output();
}

}  // namespace
