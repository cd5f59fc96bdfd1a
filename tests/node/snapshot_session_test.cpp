// Snapshots through the running fdm_node (domain 46): a SimControl saves one (SimStatus.snapshots says where),
// another restores it and the node holds at the saved frame with the saved state; fdm_node
// --initial-snapshot then reproduces the original run's next 10 s frame by frame.
#include "session_support.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

namespace helix::node_test {
namespace {

using namespace std::chrono_literals;
constexpr int kDomain = 46;
// The agreement required of restored runs; with the same binary and a bit-exact state they agree exactly.
constexpr double kReproduceTol = 1e-9;

struct Peer {
  dds::Participant participant{kDomain};
  dds::Writer<helix_SimControl> control{participant, dds::Profile::Event};
  dds::Reader<helix_SimStatus> status{participant, dds::Profile::Event};
  dds::Reader<helix_VehicleState> states{participant, dds::Profile::StreamLossless, {0.01, 20000, 0}};
  std::map<unsigned long long, helix_VehicleState> seen;  // every frame received, by frame counter

  void drain() {
    helix_VehicleState s[64];
    for (int n; (n = states.take(s, 64)) > 0;)
      for (int i = 0; i < n; ++i) seen.emplace(s[i].frame, s[i]);
  }
  void send(unsigned id, helix_SimAction action, unsigned number = 0) {
    helix_SimControl c{};
    c.vehicle_id = 1, c.request_id = id, c.requested = helix_SIM_ADVANCE, c.action = action, c.snapshot_number = number;
    ASSERT_TRUE(control.write(c));
  }
  // Waits for a SimStatus that satisfies `pred`, draining the states meanwhile.
  bool wait_status(const std::function<bool(const helix_SimStatus&)>& pred, std::chrono::milliseconds timeout,
                   helix_SimStatus* found = nullptr) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      drain();
      helix_SimStatus s[8];
      const int n = status.take(s, 8);
      for (int i = 0; i < n; ++i)
        if (s[i].vehicle_id == 1 && pred(s[i])) {
          if (found) *found = s[i];
          return true;
        }
      std::this_thread::sleep_for(5ms);
    }
    return false;
  }
};

std::string temp_dir() {
  char t[] = "/tmp/helix_snapshot_session_XXXXXX";
  return ::mkdtemp(t);
}

bool same_state(const helix_VehicleState& a, const helix_VehicleState& b, double tol) {
  const double d[] = {a.x_n_m - b.x_n_m, a.y_e_m - b.y_e_m, a.z_d_m - b.z_d_m, a.phi_rad - b.phi_rad,
                      a.theta_rad - b.theta_rad, a.psi_rad - b.psi_rad, a.u_mps - b.u_mps, a.v_mps - b.v_mps,
                      a.w_mps - b.w_mps, a.p_radps - b.p_radps, a.q_radps - b.q_radps, a.r_radps - b.r_radps,
                      a.beta_0_rad - b.beta_0_rad, a.beta_1c_rad - b.beta_1c_rad, a.beta_1s_rad - b.beta_1s_rad,
                      a.lambda_0 - b.lambda_0, a.lambda_0_tail - b.lambda_0_tail, a.sim_time_s - b.sim_time_s};
  for (double v : d)
    if (!(std::abs(v) <= tol)) return false;
  return true;
}

TEST(SnapshotSession, SaveRestoreAndStartFromASnapshot) {
  const std::string dir = temp_dir();
  Peer peer;
  // Run A, ten times real time: save a snapshot after 1 s of sim time, run 10 s beyond it.
  auto node = start_node(kDomain, {"--snapshot-dir", dir, "--realtime-factor", "10"});
  ASSERT_TRUE(peer.wait_status([](const helix_SimStatus& s) { return s.frame > 100; }, 60s)) << node->output();
  peer.send(1, helix_SIM_SAVE_SNAPSHOT);
  helix_SimStatus st{};
  ASSERT_TRUE(peer.wait_status([](const helix_SimStatus& s) { return s.snapshots.saved == 1; }, 20s, &st)) << node->output();
  const std::string path = st.snapshots.last_path;
  EXPECT_EQ(path, dir + "/001.json");
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  for (const char* name : {"\"x_n\"", "\"q_w\"", "\"beta_1s_dot[main]\"", "\"lambda_1s[main]\"", "\"lambda_0T[tail]\""})
    EXPECT_NE(text.str().find(name), std::string::npos) << name << " not in " << path;
  const std::size_t at = text.str().find("\"frame\": ");
  ASSERT_NE(at, std::string::npos);
  const unsigned long long frame = std::strtoull(text.str().c_str() + at + 9, nullptr, 10);
  ASSERT_TRUE(peer.wait_status([frame](const helix_SimStatus& s) { return s.frame > frame + 1000; }, 60s)) << node->output();
  peer.drain();
  ASSERT_TRUE(peer.seen.count(frame)) << "the saved frame was not received";
  const std::map<unsigned long long, helix_VehicleState> run_a = peer.seen;
  const helix_VehicleState saved = run_a.at(frame);

  // Restore it: the node holds at the saved frame with the saved state.
  peer.send(2, helix_SIM_RESTORE_SNAPSHOT, 1);
  ASSERT_TRUE(peer.wait_status([](const helix_SimStatus& s) { return s.snapshots.last_restored == 1 && s.state == helix_SIM_HOLD_CURRENT; },
                               20s, &st)) << node->output();
  EXPECT_EQ(st.frame, frame);
  peer.seen.clear();
  std::this_thread::sleep_for(100ms);
  peer.drain();
  ASSERT_TRUE(peer.seen.count(frame)) << node->output();
  EXPECT_TRUE(same_state(peer.seen.at(frame), saved, 0.0));
  // A snapshot that is not there: refused, said, counted.
  peer.send(3, helix_SIM_RESTORE_SNAPSHOT, 9);
  ASSERT_TRUE(peer.wait_status([](const helix_SimStatus& s) { return s.snapshots.failed == 1; }, 20s, &st)) << node->output();
  EXPECT_NE(std::string(st.last_error).find("009.json"), std::string::npos) << st.last_error;
  node->signal(SIGINT);
  EXPECT_EQ(node->wait_exit(20s), 0);
  // Each outcome is said, though it follows its command's line within the command lines' interval.
  EXPECT_NE(node->output().find("snapshot 1 saved to " + path), std::string::npos) << node->output();
  EXPECT_NE(node->output().find("snapshot 1 restored from " + path), std::string::npos) << node->output();
  std::this_thread::sleep_for(200ms);
  peer.drain();
  peer.seen.clear();

  // Run B starts from the snapshot file and must repeat run A's next 10 s (1000 frames) frame by frame.
  auto b = start_node(kDomain, {"--initial-snapshot", path, "--realtime-factor", "10", "--duration", "10s"});
  const auto end = std::chrono::steady_clock::now() + 90s;
  while (b->wait_exit(10ms) == -1 && std::chrono::steady_clock::now() < end) peer.drain();
  std::this_thread::sleep_for(200ms);
  peer.drain();
  EXPECT_NE(b->output().find("starting from snapshot " + path), std::string::npos) << b->output();
  int compared = 0;
  for (unsigned long long f = frame + 1; f <= frame + 1000; ++f) {
    if (!run_a.count(f) || !peer.seen.count(f)) continue;  // a sample a reader missed
    ++compared;
    ASSERT_TRUE(same_state(peer.seen.at(f), run_a.at(f), kReproduceTol)) << "frame " << f;
  }
  EXPECT_GT(compared, 900);
  std::system(("rm -rf " + dir).c_str());
}

}  // namespace
}  // namespace helix::node_test
