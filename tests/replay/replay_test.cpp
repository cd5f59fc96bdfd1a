// helix-replay end to end: a headless session (helix-launch, the real nodes, the logger's default set) is
// recorded while this test captures what the FDM and the pilot published; helix-replay then republishes the
// run under another vehicle id, and every replayed sample must be bit for bit the live one of the same frame
// (or PilotControls sample), in order, and every recorded row must come out once. The recording itself is
// checked against the live capture too (read_recording). Domain 43 is this test's own.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

#include "../support/child_process.hpp"
#include "helix/dds/dds.hpp"
#include "helix/logger/fields.hpp"
#include "helix/replay/recording.hpp"

namespace hd = helix::dds;
using helix::test::ChildProcess;
using namespace std::chrono_literals;

namespace {

constexpr int kDomain = 43;
constexpr int kReplayVehicle = 9;

// Everything a lossless reader of vehicle `vehicle` gets until `done` says stop.
struct Capture {
  std::map<unsigned long long, helix_VehicleState> states;                        // by frame
  std::map<std::pair<long, unsigned long long>, helix_PilotControls> controls;  // by (source, sample)
  std::vector<unsigned long long> state_order;
};

void drain(hd::Reader<helix_VehicleState>& states, hd::Reader<helix_PilotControls>& controls, int vehicle, Capture& c) {
  helix_VehicleState s[64];
  for (int n; (n = states.take(s, 64)) > 0;)
    for (int i = 0; i < n; ++i)
      if (s[i].vehicle_id == vehicle) c.states[s[i].frame] = s[i], c.state_order.push_back(s[i].frame);
  helix_PilotControls p[64];
  for (int n; (n = controls.take(p, 64)) > 0;)
    for (int i = 0; i < n; ++i)
      if (p[i].vehicle_id == vehicle) c.controls[{p[i].source_id, p[i].sample}] = p[i];
}

// Runs `child` to its end while capturing vehicle `vehicle`.
Capture capture_while(ChildProcess& child, hd::Reader<helix_VehicleState>& states, hd::Reader<helix_PilotControls>& controls,
                      int vehicle, std::chrono::seconds timeout, int& exit_code) {
  Capture c;
  const auto end = std::chrono::steady_clock::now() + timeout;
  exit_code = -1;
  while (std::chrono::steady_clock::now() < end) {
    drain(states, controls, vehicle, c);
    exit_code = child.wait_exit(10ms);
    if (exit_code != -1) break;
  }
  std::this_thread::sleep_for(200ms);
  drain(states, controls, vehicle, c);
  return c;
}

// Every field but the vehicle id, byte for byte. The struct's padding (after vehicle_id and after on_ground)
// holds no value: a received sample's padding is whatever its buffer held (not zero under AddressSanitizer).
static_assert(sizeof(helix_VehicleState) - offsetof(helix_VehicleState, on_ground) <= alignof(helix_VehicleState),
              "on_ground is VehicleState's last field: same_bytes compares the fields before it and it");
bool same_bytes(const helix_VehicleState& a, const helix_VehicleState& b) {
  const std::size_t from = offsetof(helix_VehicleState, frame), to = offsetof(helix_VehicleState, on_ground);
  const char* pa = reinterpret_cast<const char*>(&a);
  const char* pb = reinterpret_cast<const char*>(&b);
  return std::memcmp(pa + from, pb + from, to - from) == 0 && a.on_ground == b.on_ground;
}
bool same_bytes(helix_PilotControls a, helix_PilotControls b) {
  a.vehicle_id = b.vehicle_id = 0;
  return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(Replay, RepublishesTheRecordedSamplesBitForBit) {
  char dir_template[] = "/tmp/helix_replay_XXXXXX";
  const std::string work = ::mkdtemp(dir_template);
  hd::Participant participant(kDomain);
  hd::Reader<helix_VehicleState> states(participant, hd::Profile::StreamLossless, {0.01, 20000, 0});
  hd::Reader<helix_PilotControls> controls(participant, hd::Profile::StreamLossless, {0.1, 20000, 0});

  // The live session: 3 s of the scripted pilot's doublet (headless.launch.xml).
  ChildProcess session({LAUNCH_PATH, std::string(HELIX_SOURCE_DIR) + "/launch/headless.launch.xml", "duration:=3s",
                        "output_dir:=" + work + "/runs", "domain:=" + std::to_string(kDomain)});
  int code = 0;
  const Capture live = capture_while(session, states, controls, 1, 120s, code);
  ASSERT_EQ(code, 0) << session.output();
  ASSERT_GT(live.states.size(), 200u);
  ASSERT_GT(live.controls.size(), 50u);

  // The recording holds what was published, bit for bit.
  const std::string run = work + "/runs/latest";
  const helix::replay::Recording rec = helix::replay::read_recording(run);
  ASSERT_GT(rec.states.size(), 200u);
  EXPECT_NEAR(rec.frame_period_s, 0.01, 1e-12);  // a difference of two sim times
  std::size_t recorded_and_live = 0;
  for (const helix_VehicleState& s : rec.states) {
    const auto it = live.states.find(s.frame);
    if (it == live.states.end()) continue;  // a frame this test's reader missed at the start
    ++recorded_and_live;
    EXPECT_TRUE(same_bytes(s, it->second)) << "recorded frame " << s.frame << " differs from the published one";
  }
  EXPECT_GT(recorded_and_live, rec.states.size() * 9 / 10);

  // The replay, 4 times faster, under another vehicle id.
  ChildProcess replay({REPLAY_PATH, run, "--speed", "4", "--vehicle-id", std::to_string(kReplayVehicle), "--domain",
                       std::to_string(kDomain)});
  const Capture replayed = capture_while(replay, states, controls, kReplayVehicle, 60s, code);
  ASSERT_EQ(code, 0) << replay.output();
  EXPECT_EQ(replayed.states.size(), rec.states.size()) << replay.output();
  EXPECT_EQ(replayed.controls.size(), rec.controls.size()) << replay.output();
  for (const helix_VehicleState& s : rec.states) {
    const auto it = replayed.states.find(s.frame);
    ASSERT_NE(it, replayed.states.end()) << "frame " << s.frame << " not replayed";
    EXPECT_EQ(it->second.vehicle_id, kReplayVehicle);
    EXPECT_TRUE(same_bytes(s, it->second)) << "replayed frame " << s.frame << " differs from the recorded row";
    const auto published = live.states.find(s.frame);
    if (published != live.states.end()) {
      EXPECT_TRUE(same_bytes(published->second, it->second)) << s.frame;
    }
  }
  for (const helix_PilotControls& p : rec.controls) {
    const auto it = replayed.controls.find({p.source_id, p.sample});
    ASSERT_NE(it, replayed.controls.end()) << "PilotControls sample " << p.sample << " not replayed";
    EXPECT_TRUE(same_bytes(p, it->second)) << p.sample;
  }
  // In the recorded order (frame counters increasing as the FDM published them).
  for (std::size_t i = 1; i < replayed.state_order.size(); ++i) ASSERT_LT(replayed.state_order[i - 1], replayed.state_order[i]);

  // SimControl: HOLD_CURRENT pauses (the current frame is repeated, as a holding FDM does), SIM_SEEK jumps,
  // ADVANCE resumes; SimStatus says which.
  ChildProcess looping({REPLAY_PATH, run, "--loop", "--vehicle-id", std::to_string(kReplayVehicle + 1), "--domain",
                        std::to_string(kDomain)});
  hd::Writer<helix_SimControl> control(participant, hd::Profile::Event);
  hd::Reader<helix_SimStatus> status(participant, hd::Profile::Event);
  const int v = kReplayVehicle + 1;
  const auto newest = [&](std::chrono::milliseconds span) {
    Capture c;
    const auto end = std::chrono::steady_clock::now() + span;
    while (std::chrono::steady_clock::now() < end) drain(states, controls, v, c), std::this_thread::sleep_for(10ms);
    return c;
  };
  const auto status_is = [&](helix_SimState state) {
    helix_SimStatus st[8];
    for (int i = 0; i < 300; ++i, std::this_thread::sleep_for(10ms)) {
      const int n = status.take(st, 8);
      for (int k = 0; k < n; ++k)
        if (st[k].vehicle_id == v && st[k].state == state) return true;
    }
    return false;
  };
  ASSERT_FALSE(newest(500ms).states.empty()) << looping.output();
  control.write({v, 1, helix_SIM_HOLD_CURRENT, helix_SIM_ACTION_NONE, 0, 0.0});
  ASSERT_TRUE(status_is(helix_SIM_HOLD_CURRENT)) << looping.output();
  newest(200ms);
  const Capture held = newest(500ms);
  EXPECT_EQ(held.states.size(), 1u) << "holding: one frame, repeated";
  control.write({v, 2, helix_SIM_HOLD_CURRENT, helix_SIM_SEEK, 0, 1.0});
  newest(300ms);
  const Capture sought = newest(300ms);
  ASSERT_EQ(sought.states.size(), 1u);
  EXPECT_NEAR(sought.states.begin()->second.sim_time_s, 1.0, 0.011) << looping.output();
  // A seek beyond the end shows the recording's last frame (it stayed on the frame it had before).
  double last_s = -INFINITY;
  for (const auto& st : helix::replay::read_recording(run).states) last_s = std::max(last_s, st.sim_time_s);
  control.write({v, 4, helix_SIM_HOLD_CURRENT, helix_SIM_SEEK, 0, 1e6});
  newest(300ms);
  const Capture beyond = newest(300ms);
  ASSERT_EQ(beyond.states.size(), 1u) << looping.output();
  EXPECT_EQ(beyond.states.begin()->second.sim_time_s, last_s) << looping.output();
  control.write({v, 3, helix_SIM_ADVANCE, helix_SIM_ACTION_NONE, 0, 0.0});
  ASSERT_TRUE(status_is(helix_SIM_ADVANCE)) << looping.output();
  EXPECT_GT(newest(500ms).states.size(), 20u);
  looping.signal(SIGINT);
  EXPECT_EQ(looping.wait_exit(10s), 0) << looping.output();
  std::system(("rm -rf " + work).c_str());
}

// A record without a column is refused with the file and the column.
TEST(Replay, AnIncompleteRecordIsRefused) {
  char dir_template[] = "/tmp/helix_replay_bad_XXXXXX";
  const std::string dir = ::mkdtemp(dir_template);
  std::system(("printf '1 sim_time_s [s]\\n2 frame [-]\\n' > " + dir + "/vehicle_state_full.csv.columns && printf '0, 1\\n' > " +
               dir + "/vehicle_state_full.csv").c_str());
  try {
    helix::replay::read_recording(dir);
    FAIL() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("vehicle_state_full.csv.columns: column 'vehicle_id' is missing"), std::string::npos) << e.what();
  }
  EXPECT_THROW(helix::replay::read_recording(dir + "/nothing"), std::runtime_error);
  std::system(("rm -rf " + dir).c_str());
}

// A value that is not a finite, normal number (NaN, infinity, a denormal, an overflow) is refused with its
// file, line and column: it would be published to every node of the session (and a NaN sim time breaks
// the timeline's order). So is a row with one value too many.
TEST(Replay, AValueThatIsNotAFiniteNormalNumberIsRefused) {
  char dir_template[] = "/tmp/helix_replay_nan_XXXXXX";
  const std::string dir = ::mkdtemp(dir_template);
  const auto fields = helix::logger::fields_of(helix::logger::Topic::VehicleState);
  {
    std::ofstream columns(dir + "/vehicle_state_full.csv.columns");
    for (std::size_t i = 0; i < fields.size(); ++i) columns << i + 1 << " " << fields[i].name << "\n";
  }
  const std::string third = std::string(fields[2].name);
  const auto row = [&](const std::string& third_value, const std::string& tail) {
    std::string r;
    for (std::size_t i = 0; i < fields.size(); ++i) r += (i > 0 ? ", " : "") + (i == 2 ? third_value : std::string("1"));
    return r + tail + "\n";
  };
  for (const auto& [value, tail, message] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"nan", "", "column 3 (" + third + "): 'nan' is not a number (NaN)"},
           {"-inf", "", "column 3 (" + third + "): '-inf' is not finite"},
           {"1e-310", "", "column 3 (" + third + "): '1e-310' is"},
           {"1e999", "", "column 3 (" + third + "): '1e999' is beyond the range of a double"},
           {"1", ", 1", "more than " + std::to_string(fields.size()) + " values"}}) {
    {
      std::ofstream csv(dir + "/vehicle_state_full.csv");
      csv << row("1", "") << row(value, tail);
    }
    try {
      helix::replay::read_recording(dir);
      ADD_FAILURE() << value << tail << ": accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("vehicle_state_full.csv:2: " + message), std::string::npos) << e.what();
    }
  }
  std::system(("rm -rf " + dir).c_str());
}

}  // namespace
