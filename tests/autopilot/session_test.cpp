// The autopilot as a process with the real fdm_node and a pilot (tests/node pilot_stub, strength 1) on loopback
// DDS domains 172 (real time) and 173 (realtime factor 2): the FDM follows the autopilot (higher strength) and holds the hover; SIGKILL of the autopilot
// hands control back to the pilot (SimStatus.controlling_source_id) within 1 s (liveliness lease 0.5 s).
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <thread>

#include "../support/child_process.hpp"
#include "helix/dds/dds.hpp"

namespace {

using namespace std::chrono_literals;
using helix::dds::Profile;
using helix::test::ChildProcess;

constexpr int kPilotSource = 1;
constexpr int kAutopilotSource = 100;
// Control returns to the pilot within 1 s of the autopilot's death (lease 0.5 s + status period 0.1 s).
constexpr auto kHandbackLimit = 1000ms;
// Hover hold through DDS for 10 s of sim time (same stated bound as the offline test, hover_hold_test.cpp).
constexpr double kHorizontalBound_m = 3.0;
constexpr double kAltitudeBound_m = 1.0;
// A jerk would be the whole pilot offset in one frame; the 2 s blend moves it by offset/200 per 10 ms frame.
constexpr double kMaxControlStepPerFrame = 0.005;
// Pilot's offset from the trim controls, pilot units (1 % of the cyclic travel).
constexpr double kPilotOffset = 0.01;

template <class T>
bool wait_for(helix::dds::Reader<T>& reader, const std::function<bool(const T&)>& pred,
              std::chrono::milliseconds timeout, T* found = nullptr) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  T samples[64];
  while (std::chrono::steady_clock::now() < end) {
    const int n = reader.take(samples, 64);
    for (int i = 0; i < n; ++i)
      if (pred(samples[i])) {
        if (found) *found = samples[i];
        return true;
      }
    std::this_thread::sleep_for(2ms);
  }
  return false;
}

}  // namespace

// One session on `domain`: fdm_node at `realtime_factor`, the pilot, the autopilot; takeover, hold, SIGKILL.
void run_session(int domain, const std::string& realtime_factor) {
  const std::string config = std::string(HELIX_SOURCE_DIR) + "/config/puma.xml";
  ChildProcess fdm({FDM_NODE_PATH, "--config", config, "--domain", std::to_string(domain), "--vehicle-id", "1",
                    "--trim-airspeed", "0kt", "--status-interval", "0.05s", "--realtime-factor", realtime_factor});
  helix::dds::Participant participant(domain);
  helix::dds::Reader<helix_TrimResult> trims(participant, Profile::Event);
  helix::dds::Reader<helix_SimStatus> status(participant, Profile::Event);
  // Every frame (lossless, 40 s of history) so that the takeover can be checked frame by frame.
  helix::dds::Reader<helix_VehicleState> states(participant, Profile::StreamLossless, {.period_s = 1.0, .depth = 4000});
  // The pilot holds the FDM's start trim controls, slightly off (so that the aircraft drifts until the autopilot
  // takes over and the hold loops have something to do).
  helix_TrimResult trim{};
  ASSERT_TRUE(wait_for<helix_TrimResult>(trims, [](const auto& t) { return t.converged; }, 120s, &trim)) << fdm.output();
  ChildProcess pilot({PILOT_STUB_PATH, std::to_string(domain), "1", std::to_string(kPilotSource), "1",
                      std::to_string(trim.collective + kPilotOffset), std::to_string(trim.lateral_cyclic),
                      std::to_string(trim.longitudinal_cyclic - kPilotOffset), std::to_string(trim.pedal + kPilotOffset)});
  ASSERT_TRUE(wait_for<helix_SimStatus>(status, [](const auto& s) { return s.controlling_source_id == kPilotSource; }, 30s))
      << fdm.output();
  helix_VehicleState drain_states[64];
  while (states.take(drain_states, 64) > 0) {
  }
  auto autopilot = std::make_unique<ChildProcess>(std::vector<std::string>{
      AUTOPILOT_PATH, "--config", config, "--domain", std::to_string(domain), "--source-id",
      std::to_string(kAutopilotSource), "--ownership-strength", "10", "--sweep", "0kt,10kt,20kt,40kt"});
  ASSERT_TRUE(wait_for<helix_SimStatus>(status, [](const auto& s) { return s.controlling_source_id == kAutopilotSource; },
                                        180s)) << autopilot->output();
  // No jerk at takeover: controls in effect change by little from frame to frame (pilot -> autopilot blend).
  // From the first state with the pilot's collective on: the drain above cannot take a state still on its way
  // (from before the pilot took control, with the trim controls), and the pilot's own takeover is a step of
  // kPilotOffset.
  const double pilot_collective = std::stod(std::to_string(trim.collective + kPilotOffset));
  double max_step = 0.0;
  helix_VehicleState prev{};
  bool have_prev = false;
  wait_for<helix_VehicleState>(states, [&](const helix_VehicleState& s) {
    if (!have_prev && std::abs(s.collective - pilot_collective) > 1e-9) return false;
    if (have_prev) {
      max_step = std::max({max_step, std::abs(s.collective - prev.collective),
                           std::abs(s.lateral_cyclic - prev.lateral_cyclic),
                           std::abs(s.longitudinal_cyclic - prev.longitudinal_cyclic), std::abs(s.pedal - prev.pedal)});
    }
    prev = s, have_prev = true;
    return false;
  }, 3000ms);
  std::printf("takeover: max control change per frame %.4f (pilot offset %.3f)\n", max_step, kPilotOffset);
  EXPECT_TRUE(have_prev) << "no VehicleState with the pilot's controls before the autopilot's";
  EXPECT_LT(max_step, kMaxControlStepPerFrame);
  // Hover hold through DDS: 10 s of sim time from the engagement state.
  helix_VehicleState first{}, v{};
  ASSERT_TRUE(wait_for<helix_VehicleState>(states, [](const auto&) { return true; }, 5s, &first));
  double max_h = 0.0, max_z = 0.0;
  const bool advanced = wait_for<helix_VehicleState>(states, [&](const helix_VehicleState& s) {
    max_h = std::max(max_h, std::hypot(s.x_n_m - first.x_n_m, s.y_e_m - first.y_e_m));
    max_z = std::max(max_z, std::abs(s.z_d_m - first.z_d_m));
    return s.sim_time_s - first.sim_time_s >= 10.0;
  }, 30s, &v);
  ASSERT_TRUE(advanced) << fdm.output();
  std::printf("realtime factor %s: DDS hover hold %.2f..%.2f s sim time: max horizontal %.3f m, max altitude %.3f m\n", realtime_factor.c_str(), first.sim_time_s,
              v.sim_time_s, max_h, max_z);
  EXPECT_LT(max_h, kHorizontalBound_m);
  EXPECT_LT(max_z, kAltitudeBound_m);
  // SIGKILL: the FDM must go back to the pilot (liveliness loss of the stronger writer).
  helix_SimStatus drain[64];
  while (status.take(drain, 64) > 0) {
  }
  autopilot->signal(SIGKILL);
  const auto t_kill = std::chrono::steady_clock::now();
  ASSERT_TRUE(wait_for<helix_SimStatus>(status, [](const auto& s) { return s.controlling_source_id == kPilotSource; }, 10s))
      << fdm.output();
  const auto handback = std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - t_kill);
  std::printf("hand-back to the pilot %lld ms after SIGKILL\n", static_cast<long long>(handback.count()));
  EXPECT_LT(handback, kHandbackLimit);
}

TEST(Session, RealTimeTakeoverHoverHoldAndSigkillHandBack) { run_session(172, "1"); }

// Twice real time: the autopilot's 50 Hz wall-clock loop sees 40 ms of sim time per update.
TEST(Session, TwiceRealTimeTakeoverHoverHoldAndSigkillHandBack) { run_session(173, "2"); }

// Bad input: a clear "file:line: gain[...]: message" and a non-zero exit, before any DDS traffic.
TEST(Node, RejectsABadGainsFile) {
  const std::string bad = testing::TempDir() + "session_bad_gains.xml";
  std::ofstream(bad) << "<autopilot>\n<gain name=\"roll_frequency\" unit=\"m/s\"> 3 </gain>\n</autopilot>\n";
  ChildProcess node({AUTOPILOT_PATH, "--config", std::string(HELIX_SOURCE_DIR) + "/config/puma.xml", "--gains", bad,
                     "--domain", "174"});
  EXPECT_EQ(node.wait_exit(60s), 2);
  EXPECT_NE(node.output().find(bad + ":2: gain[roll_frequency]:"), std::string::npos) << node.output();
}

TEST(Node, RejectsABadMode) {
  ChildProcess node({AUTOPILOT_PATH, "--config", "x.xml", "--mode", "loop-the-loop"});
  EXPECT_EQ(node.wait_exit(10s), 2);
  EXPECT_NE(node.output().find("--mode: 'loop-the-loop'"), std::string::npos) << node.output();
}
