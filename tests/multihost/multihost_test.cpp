// A session across three "hosts" (network namespaces) joined by veth pairs through a router namespace, with
// 5 % loss and 20 ms delay on every path, using config/cyclonedds-lan.xml (unicast peers, no multicast):
// fdm_node on host A, the pilot on host B, the logger, a second (stronger) controls writer and this test
// process (the operator) on host C. Measured and checked: no TrimCommand, SimControl or TrimResult is
// lost; the VehicleState loss rate and latency, best effort and reliable; the ownership hand-back from the
// stronger writer on C to the pilot on B; the pilot's loss (liveliness) when B's link is cut, and its
// return. Impairment: tc netem where the kernel has it, else tests/multihost/link_emulator on a TUN device
// in the router (this project's VMs have no netem). Skipped only where `ip netns` cannot be used.
#include "../support/child_process.hpp"
#include "helix/dds/dds.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <regex>
#include <string>
#include <thread>
#include <vector>

namespace {

using namespace std::chrono_literals;
using helix::dds::Profile;
using helix::test::ChildProcess;
using Clock = std::chrono::steady_clock;

constexpr int kDomain = 215;
constexpr int kPilotSource = 51, kAutopilotSource = 52;
constexpr int kDelayMs = 20;
constexpr double kLoss = 0.05;

// Runs a shell command; its exit code.
int sh(const std::string& command) { return std::system((command + " >/dev/null 2>&1").c_str()); }

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// The three hosts and the router, torn down in the destructor (deleting a namespace deletes its links).
struct Network {
  std::string prefix = "rs-mh" + std::to_string(::getpid());
  std::vector<std::string> made;
  bool netem = false;
  std::unique_ptr<ChildProcess> emulator;

  std::string ns(char host) const { return prefix + "-" + host; }
  std::string address(char host) const { return "10.77." + std::to_string(host - 'a' + 1) + ".2"; }

  // Namespaces a killed earlier run left behind (rs-mh<pid>-x of a process that no longer exists).
  static void remove_stale() {
    std::FILE* list = ::popen("ip netns list 2>/dev/null", "r");
    if (list == nullptr) return;
    char line[256];
    const std::regex name(R"(^(rs-mh(\d+)-[rabc])\b)");
    std::vector<std::string> stale;
    while (std::fgets(line, sizeof line, list) != nullptr) {
      std::cmatch m;
      if (std::regex_search(line, m, name) && !std::filesystem::exists("/proc/" + m[2].str())) stale.push_back(m[1].str());
    }
    ::pclose(list);
    for (const std::string& n : stale) sh("ip netns del " + n);
  }

  // False (with the reason) when network namespaces cannot be used here.
  bool build(std::string& why) {
    remove_stale();
    for (char h : {'r', 'a', 'b', 'c'}) {
      if (sh("ip netns add " + ns(h)) != 0) {
        why = "ip netns add " + ns(h) + " failed (needs root and iproute2)";
        return false;
      }
      made.push_back(ns(h));
      if (sh("ip -n " + ns(h) + " link set lo up") != 0) return why = "lo up in " + ns(h), false;
    }
    const std::string r = ns('r');
    for (char h : {'a', 'b', 'c'}) {
      const std::string i = std::to_string(h - 'a' + 1);
      const std::string link = std::string("r-") + h;
      const std::string cmds[] = {
          "ip -n " + r + " link add " + link + " type veth peer name eth0-" + h,
          "ip -n " + r + " link set eth0-" + h + " netns " + ns(h),
          "ip -n " + ns(h) + " link set eth0-" + h + " name eth0",
          "ip -n " + ns(h) + " addr add " + address(h) + "/24 dev eth0",
          "ip -n " + ns(h) + " link set eth0 up",
          "ip -n " + ns(h) + " route add default via 10.77." + i + ".1",
          "ip -n " + r + " addr add 10.77." + i + ".1/24 dev " + link,
          "ip -n " + r + " link set " + link + " up"};
      for (const std::string& c : cmds)
        if (sh(c) != 0) return why = "failed: " + c, false;
    }
    if (sh("ip netns exec " + r + " sysctl -w net.ipv4.ip_forward=1") != 0) return why = "ip_forward", false;
    // Loss and delay: tc netem on the router's three egress links, where the kernel has it.
    netem = sh("ip netns exec " + r + " tc qdisc add dev r-a root netem delay " + std::to_string(kDelayMs) + "ms loss " +
               std::to_string(kLoss * 100) + "%") == 0;
    if (netem) {
      for (const char* link : {"r-b", "r-c"})
        if (sh("ip netns exec " + r + " tc qdisc add dev " + link + " root netem delay " + std::to_string(kDelayMs) +
               "ms loss " + std::to_string(kLoss * 100) + "%") != 0)
          return why = "tc netem on " + std::string(link), false;
      return true;
    }
    // Otherwise every packet from a host is routed through the emulator's TUN device and back.
    const std::string cmds[] = {
        "ip -n " + r + " tuntap add dev emu0 mode tun", "ip -n " + r + " link set emu0 up",
        "ip -n " + r + " route add default dev emu0 table 100", "ip -n " + r + " rule add iif r-a lookup 100",
        "ip -n " + r + " rule add iif r-b lookup 100", "ip -n " + r + " rule add iif r-c lookup 100",
        "ip netns exec " + r + " sysctl -w net.ipv4.conf.all.rp_filter=0",
        "ip netns exec " + r + " sysctl -w net.ipv4.conf.emu0.rp_filter=0"};
    for (const std::string& c : cmds)
      if (sh(c) != 0) return why = "failed: " + c, false;
    emulator = std::make_unique<ChildProcess>(std::vector<std::string>{
        "/usr/bin/env", "ip", "netns", "exec", r, LINK_EMULATOR_PATH, "emu0", std::to_string(kDelayMs), std::to_string(kLoss), "1"});
    return emulator->wait_output("link_emulator: emu0", 10s) || (why = "link_emulator did not start: " + emulator->output(), false);
  }

  ~Network() {
    if (emulator) {
      emulator->signal(SIGTERM);
      emulator->wait_exit(5s);
      std::printf("%s", emulator->output().c_str());
    }
    for (const std::string& n : made) sh("ip netns del " + n);
  }

  // The environment of a process on `host`: the LAN configuration with its address and the three peers.
  std::vector<std::string> env(char host) const {
    return {"CYCLONEDDS_URI=file://" HELIX_SOURCE_DIR "/config/cyclonedds-lan.xml", "HELIX_DDS_ADDRESS=" + address(host),
            "HELIX_DDS_PEER_1=" + address('a'), "HELIX_DDS_PEER_2=" + address('b'), "HELIX_DDS_PEER_3=" + address('c')};
  }

  // A child process on `host` (ip netns exec passes the environment on).
  std::unique_ptr<ChildProcess> run(char host, const std::vector<std::string>& argv) const {
    std::vector<std::string> a{"/usr/bin/env", "ip", "netns", "exec", ns(host)};
    a.insert(a.end(), argv.begin(), argv.end());
    return std::make_unique<ChildProcess>(a, env(host));
  }

  // Moves this process (its calling thread, and every thread it starts later) onto `host`.
  bool enter(char host) const {
    const int fd = ::open(("/var/run/netns/" + ns(host)).c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return false;
    const bool ok = ::setns(fd, CLONE_NEWNET) == 0;
    ::close(fd);
    for (const std::string& e : env(host)) {
      const auto eq = e.find('=');
      setenv(e.substr(0, eq).c_str(), e.substr(eq + 1).c_str(), 1);
    }
    return ok;
  }
};

template <class T>
bool wait_for(helix::dds::Reader<T>& reader, const std::function<bool(const T&)>& pred, std::chrono::milliseconds timeout) {
  const auto end = Clock::now() + timeout;
  T samples[64];
  while (Clock::now() < end) {
    const int n = reader.take(samples, 64);
    for (int i = 0; i < n; ++i)
      if (pred(samples[i])) return true;
    std::this_thread::sleep_for(2ms);
  }
  return false;
}

// "<mode>: frames F of span S, loss L %, latency p50 A ms ..." of a state_probe: F, S, L, A.
bool probe_figures(const std::string& output, double& frames, double& span, double& loss, double& p50_ms) {
  std::smatch m;
  if (!std::regex_search(output, m, std::regex(R"(frames (\d+) of span (\d+), loss (-?[0-9.]+) %, latency p50 ([0-9.]+) ms)")))
    return false;
  frames = std::stod(m[1]), span = std::stod(m[2]), loss = std::stod(m[3]), p50_ms = std::stod(m[4]);
  return true;
}

TEST(MultiHost, SessionOverALossySlowNetwork) {
  Network net;
  std::string why;
  if (!net.build(why)) GTEST_SKIP() << "skipped: network namespaces are unavailable here: " << why;
  std::printf("network: 3 hosts + router (%s), %d ms delay and %.0f %% loss on every path\n",
              net.netem ? "tc netem" : "link_emulator on a TUN device: this kernel has no netem", kDelayMs, 100 * kLoss);
  const std::string logs = std::filesystem::temp_directory_path() / (net.prefix + "-logs");
  auto fdm = net.run('a', {FDM_NODE_PATH, "--config", HELIX_SOURCE_DIR "/config/puma.xml", "--domain", std::to_string(kDomain),
                           "--rate", "100Hz", "--integration-step", "2ms", "--trim-airspeed", "30m/s",
                           "--status-interval", "0.1s", "--sched", "fifo", "--priority", "40"});
  auto pilot = net.run('b', {PILOT_STUB_PATH, std::to_string(kDomain), "1", std::to_string(kPilotSource), "1", "0.61", "0", "0", "0"});
  auto logger = net.run('c', {LOGGER_NODE_PATH, "--output-dir", logs, "--domain", std::to_string(kDomain), "--rate", "100Hz"});
  ASSERT_TRUE(net.enter('c'));
  helix::dds::Participant p(kDomain);
  helix::dds::Reader<helix_SimStatus> status(p, Profile::Event);
  helix::dds::Reader<helix_TrimResult> trims(p, Profile::Event);
  helix::dds::Writer<helix_SimControl> control(p, Profile::Event);
  helix::dds::Writer<helix_TrimCommand> command(p, Profile::Event);
  const auto t0 = Clock::now();
  ASSERT_TRUE(wait_for<helix_SimStatus>(status, [](auto& s) { return s.pilot_alive && s.controlling_source_id == kPilotSource; }, 60s))
      << fdm->output() << pilot->output();
  std::printf("discovery: the pilot on B flies the FDM on A, seen from C after %.2f s\n", seconds_since(t0));

  // Commands: each one answered before the next (events are last-value-wins); none may be lost.
  int sim_controls_answered = 0, trims_answered = 0;
  double worst_ack_s = 0.0;
  for (unsigned id = 1; id <= 10; ++id) {
    const auto t = Clock::now();
    control.write({1, id, id % 2 == 1 ? helix_SIM_HOLD_CURRENT : helix_SIM_ADVANCE, helix_SIM_ACTION_NONE, 0, 0.0});
    if (wait_for<helix_SimStatus>(status, [&](auto& s) { return s.last_request_id == id; }, 10s)) ++sim_controls_answered;
    worst_ack_s = std::max(worst_ack_s, seconds_since(t));
  }
  double worst_trim_s = 0.0;
  for (unsigned id = 11; id <= 15; ++id) {
    helix_TrimCommand c{};
    c.vehicle_id = 1, c.request_id = id, c.airspeed_mps = 20.0 + id, c.altitude_m = 500.0;
    c.turn_radius_m = INFINITY, c.turn = helix_TURN_NONE, c.after = helix_AFTER_TRIM_RUN;
    const auto t = Clock::now();
    command.write(c);
    if (wait_for<helix_TrimResult>(trims, [&](auto& r) { return r.request_id == id && r.converged; }, 30s)) ++trims_answered;
    worst_trim_s = std::max(worst_trim_s, seconds_since(t));
  }
  std::printf("commands: %d/10 SimControls acknowledged (slowest %.3f s), %d/5 TrimCommands answered by a TrimResult "
              "(slowest %.3f s)\n", sim_controls_answered, worst_ack_s, trims_answered, worst_trim_s);
  EXPECT_EQ(sim_controls_answered, 10);
  EXPECT_EQ(trims_answered, 5);

  // States for 10 s, each reader in a process of its own: best effort on B (the loss shows), reliable on C
  // (retransmitted, later).
  auto best_effort = net.run('b', {STATE_PROBE_PATH, std::to_string(kDomain), "10", "best-effort"});
  auto reliable = net.run('c', {STATE_PROBE_PATH, std::to_string(kDomain), "10", "reliable"});
  ASSERT_EQ(best_effort->wait_exit(60s), 0) << best_effort->output();
  ASSERT_EQ(reliable->wait_exit(60s), 0) << reliable->output();
  std::printf("VehicleState over 10 s, %s", best_effort->output().substr(best_effort->output().find("best-effort:")).c_str());
  std::printf("VehicleState over 10 s, %s", reliable->output().substr(reliable->output().find("reliable:")).c_str());
  double frames = 0, span = 0, loss = 0, p50_ms = 0;
  ASSERT_TRUE(probe_figures(best_effort->output(), frames, span, loss, p50_ms)) << best_effort->output();
  EXPECT_GT(loss, 0.0) << "no loss seen: the impairment is not on the path";
  EXPECT_GT(p50_ms, 0.9 * kDelayMs) << "no delay seen: the impairment is not on the path";
  ASSERT_TRUE(probe_figures(reliable->output(), frames, span, loss, p50_ms)) << reliable->output();
  EXPECT_EQ(frames, span) << "the reliable reader lost frames";

  // Ownership hand-back across hosts: a stronger writer on C takes over; killed, control returns to B.
  auto autopilot = net.run('c', {PILOT_STUB_PATH, std::to_string(kDomain), "1", std::to_string(kAutopilotSource), "10",
                                 "0.55", "0", "0", "0"});
  ASSERT_TRUE(wait_for<helix_SimStatus>(status, [](auto& s) { return s.controlling_source_id == kAutopilotSource; }, 30s))
      << autopilot->output();
  autopilot->signal(SIGKILL);
  const auto killed = Clock::now();
  ASSERT_TRUE(wait_for<helix_SimStatus>(status, [](auto& s) { return s.pilot_alive && s.controlling_source_id == kPilotSource; }, 30s));
  const double handback_s = seconds_since(killed);

  // Liveliness across a cut link: B's link down, the pilot is lost; up again, it is back.
  ASSERT_EQ(sh("ip -n " + net.ns('r') + " link set r-b down"), 0);
  const auto cut = Clock::now();
  ASSERT_TRUE(wait_for<helix_SimStatus>(status, [](auto& s) { return !s.pilot_alive; }, 30s));
  const double lost_s = seconds_since(cut);
  ASSERT_EQ(sh("ip -n " + net.ns('r') + " link set r-b up"), 0);
  const auto restored = Clock::now();
  ASSERT_TRUE(wait_for<helix_SimStatus>(status, [](auto& s) { return s.pilot_alive && s.controlling_source_id == kPilotSource; }, 60s));
  const double back_s = seconds_since(restored);
  std::printf("ownership: the writer on C killed, control back to the pilot on B after %.2f s\n", handback_s);
  std::printf("liveliness: B's link cut, pilot lost after %.2f s; link restored, pilot back after %.2f s\n", lost_s, back_s);

  // The logger on C read reliably over the same network: its gaps are the losses of the whole run.
  fdm->signal(SIGTERM);
  EXPECT_EQ(fdm->wait_exit(20s), 0) << fdm->output();
  logger->signal(SIGTERM);
  ASSERT_EQ(logger->wait_exit(20s), 0) << logger->output();
  std::smatch m;
  const std::string log = logger->output();
  ASSERT_TRUE(std::regex_search(log, m, std::regex(R"(VehicleState frames: received (\d+), gaps (\d+) \((\d+) missing\))"))) << log;
  std::printf("logger on C: %s\n", m[0].str().c_str());
  std::filesystem::remove_all(logs);
}

}  // namespace
