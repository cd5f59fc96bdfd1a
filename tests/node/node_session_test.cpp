// fdm_node as a process on loopback DDS: publication rate and frame/sim-time stamps,
// Hold/Advance/Reset, a TrimCommand sent before the node starts, pilot loss and takeover, divergence.
// Each test has its own DDS domain (150..169) so that tests running in parallel never meet.
#include "session_support.hpp"

#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <thread>
#include <vector>

namespace {

using namespace std::chrono_literals;
using helix::dds::Participant;
using helix::dds::Profile;
using namespace helix::node_test;  // start_node, start_pilot (by text), wait_for
using helix::test::ChildProcess;

constexpr double kFramePeriod_s = 0.01;  // --rate 100Hz

std::unique_ptr<ChildProcess> start_pilot(int domain, int source, double collective, double longitudinal = 0.0) {
  return helix::node_test::start_pilot(domain, source, {std::to_string(collective), "0", std::to_string(longitudinal), "0"});
}

// VehicleState arrives at the commanded rate; frame counter strictly increasing; sim time = frame x period.
TEST(NodeSession, PublishesAtRateWithFrameStamps) {
  Participant p(150);
  helix::dds::Reader<helix_VehicleState> states(p, Profile::StreamLossless, {kFramePeriod_s, 2000, 0});
  // SCHED_FIFO where we may (CI runs as root): a loaded machine then still keeps the rate; without the
  // privilege the node warns and the tolerance below has to absorb the load.
  auto node = start_node(150, {"--duration", "3s", "--sched", "fifo", "--priority", "50"});
  std::vector<helix_VehicleState> got;
  std::vector<std::chrono::steady_clock::time_point> when;
  helix_VehicleState buf[256];
  const auto end = std::chrono::steady_clock::now() + 30s;
  while (node->wait_exit(0ms) < 0 && std::chrono::steady_clock::now() < end) {
    const int n = states.take(buf, 256);
    for (int i = 0; i < n; ++i) got.push_back(buf[i]), when.push_back(std::chrono::steady_clock::now());
    std::this_thread::sleep_for(2ms);
  }
  for (int n; (n = states.take(buf, 256)) > 0;) got.insert(got.end(), buf, buf + n);
  ASSERT_EQ(node->wait_exit(5s), 0) << node->output();
  ASSERT_GT(got.size(), 100u) << node->output();
  for (std::size_t i = 1; i < got.size(); ++i) {
    ASSERT_GT(got[i].frame, got[i - 1].frame) << "frame counter not strictly increasing at sample " << i;
    EXPECT_NEAR(got[i].sim_time_s, static_cast<double>(got[i].frame) * kFramePeriod_s, 1e-9);
  }
  // Rate over the middle of the run, from arrival times: a loaded machine stays well within 30 % of 100 Hz.
  constexpr double kRateTolerance = 0.30;
  const std::size_t a = got.size() / 5, b = when.size() - 1;
  const double span_s = std::chrono::duration<double>(when[b] - when[a]).count();
  const double rate = static_cast<double>(got[b].frame - got[a].frame) / span_s;
  EXPECT_NEAR(rate, 100.0, 100.0 * kRateTolerance);
  // The summary splits the frame's compute into its parts; their means add up to the mean compute, which
  // is at most the largest frame's.
  const std::string out = node->output();
  double commands = -1, pilot = -1, model = -1, sample = -1, publish = -1, max_compute = -1;
  const auto parts = out.find("compute per frame, mean:");
  const auto compute = out.find("fdm_node: compute p50");
  ASSERT_NE(parts, std::string::npos) << out;
  ASSERT_NE(compute, std::string::npos) << out;
  ASSERT_EQ(std::sscanf(out.c_str() + parts, "compute per frame, mean: commands %lf us, pilot input %lf us, model steps "
                        "and gear %lf us, sample %lf us, publish %lf us", &commands, &pilot, &model, &sample, &publish), 5) << out;
  ASSERT_EQ(std::sscanf(out.c_str() + compute, "fdm_node: compute p50 %*f us p99 %*f us max %lf us", &max_compute), 1) << out;
  for (double part : {commands, pilot, sample}) EXPECT_GE(part, 0.0) << out;
  EXPECT_GT(model, 0.0) << out;
  EXPECT_GT(publish, 0.0) << out;
  EXPECT_LE(commands + pilot + model + sample + publish, max_compute) << out;
}

// Hold freezes sim time and state, Advance resumes, Reset returns to the trim state (and holds).
TEST(NodeSession, HoldAdvanceReset) {
  Participant p(151);
  helix::dds::Reader<helix_VehicleState> states(p, Profile::Stream);
  helix::dds::Reader<helix_SimStatus> status(p, Profile::Event);
  helix::dds::Reader<helix_TrimResult> trims(p, Profile::Event);
  helix::dds::Writer<helix_SimControl> control(p, Profile::Event);
  auto node = start_node(151);
  helix_TrimResult trim{};
  ASSERT_TRUE(wait_for<helix_TrimResult>(trims, [](auto& t) { return t.request_id == 0 && t.converged; }, 30s, &trim))
      << node->output();
  ASSERT_TRUE(wait_for<helix_VehicleState>(states, [](auto& s) { return s.frame > 50; }, 10s)) << node->output();
  // Hold.
  control.write({1, 5, helix_SIM_HOLD_CURRENT, helix_SIM_ACTION_NONE, 0, 0.0});
  ASSERT_TRUE(wait_for<helix_SimStatus>(status, [](auto& s) { return s.last_request_id == 5 && s.state == helix_SIM_HOLD_CURRENT; }, 5s));
  helix_VehicleState held{};
  std::this_thread::sleep_for(100ms);
  ASSERT_TRUE(states.read_latest(held));
  std::this_thread::sleep_for(500ms);
  helix_VehicleState later{};
  ASSERT_TRUE(states.take_latest(later));
  EXPECT_EQ(later.frame, held.frame);
  EXPECT_EQ(later.sim_time_s, held.sim_time_s);
  EXPECT_EQ(later.u_mps, held.u_mps);
  EXPECT_EQ(later.theta_rad, held.theta_rad);
  // Advance.
  control.write({1, 6, helix_SIM_ADVANCE, helix_SIM_ACTION_NONE, 0, 0.0});
  ASSERT_TRUE(wait_for<helix_VehicleState>(states, [&](auto& s) { return s.frame > held.frame + 20; }, 5s));
  // Reset: back to the trim attitude and controls, holding.
  control.write({1, 7, helix_SIM_RESET, helix_SIM_ACTION_NONE, 0, 0.0});
  ASSERT_TRUE(wait_for<helix_SimStatus>(status, [](auto& s) { return s.last_request_id == 7; }, 5s));
  std::this_thread::sleep_for(100ms);
  helix_VehicleState reset{};
  ASSERT_TRUE(wait_for<helix_VehicleState>(states, [](auto&) { return true; }, 2s, &reset));
  EXPECT_NEAR(reset.theta_rad, trim.theta_rad, 1e-12);
  EXPECT_NEAR(reset.phi_rad, trim.phi_rad, 1e-12);
  EXPECT_NEAR(reset.beta_0_rad, trim.beta_0_rad, 1e-12);
  node->signal(SIGTERM);
  EXPECT_EQ(node->wait_exit(2s), 0) << "SIGTERM must end the node within a second or two\n" << node->output();
}

// A TrimCommand written before the node exists is executed once it is up, and answered (transient-local).
TEST(NodeSession, TrimCommandBeforeStartIsAnswered) {
  Participant p(152);
  helix::dds::Writer<helix_TrimCommand> command(p, Profile::Event);
  helix::dds::Reader<helix_TrimResult> trims(p, Profile::Event);
  helix::dds::Reader<helix_SimStatus> status(p, Profile::Event);
  helix_TrimCommand c{};
  c.vehicle_id = 1, c.request_id = 42, c.airspeed_mps = 20.0, c.altitude_m = 300.0;
  c.turn_radius_m = INFINITY, c.turn = helix_TURN_NONE, c.after = helix_AFTER_TRIM_HOLD;
  ASSERT_TRUE(command.write(c));
  auto node = start_node(152);
  helix_TrimResult answer{};
  ASSERT_TRUE(wait_for<helix_TrimResult>(trims, [](auto& t) { return t.request_id == 42; }, 30s, &answer)) << node->output();
  EXPECT_TRUE(answer.converged) << answer.message;
  EXPECT_TRUE(wait_for<helix_SimStatus>(status, [](auto& s) { return s.last_request_id == 42 && s.state == helix_SIM_HOLD_CURRENT; }, 5s));
}

// A pilot killed with SIGKILL: the node reports the loss and holds its controls; a new pilot takes over.
TEST(NodeSession, PilotLossHoldsControlsAndNewPilotTakesOver) {
  Participant p(153);
  helix::dds::Reader<helix_VehicleState> states(p, Profile::Stream);
  helix::dds::Reader<helix_SimStatus> status(p, Profile::Event);
  auto node = start_node(153);
  ASSERT_TRUE(node->wait_output("running at", 30s)) << node->output();
  auto first = start_pilot(153, 11, 0.61);
  ASSERT_TRUE(wait_for<helix_SimStatus>(status, [](auto& s) { return s.pilot_alive && s.controlling_source_id == 11; }, 10s))
      << node->output();
  ASSERT_TRUE(wait_for<helix_VehicleState>(states, [](auto& s) { return std::abs(s.collective - 0.61) < 1e-9; }, 5s));
  first->signal(SIGKILL);
  const auto killed = std::chrono::steady_clock::now();
  ASSERT_TRUE(wait_for<helix_SimStatus>(status, [](auto& s) { return !s.pilot_alive; }, 5s));
  const double noticed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - killed).count();
  // Liveliness lease 0.5 s + status period 0.1 s + scheduling on a loaded machine.
  constexpr double kLossNoticeBound_s = 1.5;
  EXPECT_LT(noticed_s, kLossNoticeBound_s);
  std::this_thread::sleep_for(200ms);
  helix_VehicleState held{};
  ASSERT_TRUE(wait_for<helix_VehicleState>(states, [](auto&) { return true; }, 2s, &held));
  EXPECT_NEAR(held.collective, 0.61, 1e-9) << "controls are held after the pilot is lost";
  auto second = start_pilot(153, 12, 0.55);
  ASSERT_TRUE(wait_for<helix_SimStatus>(status, [](auto& s) { return s.pilot_alive && s.controlling_source_id == 12; }, 10s));
  EXPECT_TRUE(wait_for<helix_VehicleState>(states, [](auto& s) { return std::abs(s.collective - 0.55) < 1e-9; }, 5s));
}

// Full-range controls make the Puma model diverge (flapping beyond the rigid-blade model's range): the node
// holds with an error in SimStatus and no sample ever carries a NaN.
TEST(NodeSession, DivergenceEndsInHoldWithoutNaN) {
  Participant p(154);
  helix::dds::Reader<helix_VehicleState> states(p, Profile::StreamLossless, {kFramePeriod_s, 2000, 0});
  helix::dds::Reader<helix_SimStatus> status(p, Profile::Event);
  auto node = start_node(154, {"--realtime-factor", "0.5", "--duration", "60s"});
  ASSERT_TRUE(node->wait_output("running at", 30s)) << node->output();
  auto pilot = start_pilot(154, 21, 1.0, 1.0);
  helix_SimStatus held{};
  const bool hold = wait_for<helix_SimStatus>(
      status, [](auto& s) { return s.state == helix_SIM_HOLD_CURRENT && std::string(s.last_error).find("diverged") != std::string::npos; },
      40s, &held);
  ASSERT_TRUE(hold) << node->output();
  helix_VehicleState buf[256];
  int checked = 0;
  for (int n; (n = states.take(buf, 256)) > 0;) {
    for (int i = 0; i < n; ++i, ++checked) {
      const auto& s = buf[i];
      for (double v : {s.u_mps, s.v_mps, s.w_mps, s.p_radps, s.q_radps, s.r_radps, s.phi_rad, s.theta_rad, s.psi_rad,
                       s.beta_0_rad, s.beta_1c_rad, s.beta_1s_rad, s.lambda_0, s.power_w, s.ax_mps2, s.airspeed_mps}) {
        ASSERT_TRUE(std::isfinite(v)) << "sample frame " << s.frame;
      }
    }
  }
  EXPECT_GT(checked, 0);
}

}  // namespace
