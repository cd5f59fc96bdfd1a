// DDS Security with Cyclone's plugins (config/security/): a session whose participants hold the test PKI's
// identities works (the pilot flies the FDM, the operator reads the states and commands a hold), while a
// participant without credentials can neither write controls nor read states, and an authenticated identity
// without the permission (the logger's) cannot even create a PilotControls writer. Domain 210.
#include "../support/child_process.hpp"
#include "helix/dds/dds.hpp"

#include <gtest/gtest.h>

#include <signal.h>
#include <stdlib.h>

#include <chrono>
#include <functional>
#include <string>
#include <thread>

namespace {

using namespace std::chrono_literals;
using helix::test::ChildProcess;
constexpr int kDomain = 210;
const std::string kLocal = "file://" HELIX_SOURCE_DIR "/config/cyclonedds-local.xml";

// CYCLONEDDS_URI for an identity of the test PKI (network settings first, then the identity's security).
std::string uri_of(const std::string& identity) { return kLocal + ",file://" TEST_PKI_DIR "/" + identity + ".xml"; }

std::unique_ptr<ChildProcess> spawn_as(const std::string& uri, const std::vector<std::string>& argv) {
  return std::make_unique<ChildProcess>(argv, std::vector<std::string>{"CYCLONEDDS_URI=" + uri});
}

template <class T>
bool wait_for(helix::dds::Reader<T>& reader, const std::function<bool(const T&)>& pred, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  T samples[64];
  while (std::chrono::steady_clock::now() < end) {
    const int n = reader.take(samples, 64);
    for (int i = 0; i < n; ++i)
      if (pred(samples[i])) return true;
    std::this_thread::sleep_for(5ms);
  }
  return false;
}

TEST(Security, CredentialedSessionWorksAndAnIntruderCanNeitherWriteNorRead) {
  // This process is the operator (it must be set before its first participant of the domain exists).
  setenv("CYCLONEDDS_URI", uri_of("operator").c_str(), 1);
  auto fdm = spawn_as(uri_of("fdm"), {FDM_NODE_PATH, "--config", HELIX_SOURCE_DIR "/config/puma.xml", "--domain",
                                      std::to_string(kDomain), "--rate", "100Hz", "--integration-step", "2ms",
                                      "--trim-airspeed", "30m/s", "--status-interval", "0.1s"});
  ASSERT_TRUE(fdm->wait_output("running at", 60s)) << fdm->output();
  auto pilot = spawn_as(uri_of("pilot"), {PILOT_STUB_PATH, std::to_string(kDomain), "1", "21", "1", "0.6", "0", "0", "0"});
  helix::dds::Participant operator_participant(kDomain);
  helix::dds::Reader<helix_VehicleState> states(operator_participant, helix::dds::Profile::Stream, {1.0, 0, 0});
  helix::dds::Reader<helix_SimStatus> status(operator_participant, helix::dds::Profile::Event);
  helix::dds::Writer<helix_SimControl> control(operator_participant, helix::dds::Profile::Event);
  // The credentialed pilot flies: its collective is in the states the operator reads.
  ASSERT_TRUE(wait_for<helix_VehicleState>(states, [](auto& s) { return std::abs(s.collective - 0.6) < 1e-9; }, 60s))
      << fdm->output() << pilot->output();
  ASSERT_TRUE(wait_for<helix_SimStatus>(status, [](auto& s) { return s.pilot_alive && s.controlling_source_id == 21; }, 20s));

  // No credentials (the plain loopback configuration): nothing matches, nothing is read.
  auto writer = spawn_as(kLocal, {INTRUDER_PATH, "write-controls", std::to_string(kDomain), "5"});
  auto reader = spawn_as(kLocal, {INTRUDER_PATH, "read-states", std::to_string(kDomain), "5"});
  // While the intruder writes with strength 100, the pilot keeps control.
  EXPECT_FALSE(wait_for<helix_SimStatus>(status, [](auto& s) { return s.controlling_source_id == 666; }, 5s));
  ASSERT_EQ(writer->wait_exit(30s), 0) << writer->output();
  ASSERT_EQ(reader->wait_exit(30s), 0) << reader->output();
  EXPECT_NE(writer->output().find("matched readers 0"), std::string::npos) << writer->output();
  EXPECT_NE(reader->output().find("states received 0 (matched writers 0)"), std::string::npos) << reader->output();

  // An authenticated identity without the permission to write PilotControls is refused locally.
  auto logger_identity = spawn_as(uri_of("logger"), {INTRUDER_PATH, "write-controls", std::to_string(kDomain), "1"});
  EXPECT_EQ(logger_identity->wait_exit(30s), 3) << logger_identity->output();
  EXPECT_NE(logger_identity->output().find("refused: dds_create_writer"), std::string::npos) << logger_identity->output();

  // The operator commands a hold; the FDM answers.
  control.write({1, 7, helix_SIM_HOLD_CURRENT, helix_SIM_ACTION_NONE, 0, 0.0});
  EXPECT_TRUE(wait_for<helix_SimStatus>(status, [](auto& s) { return s.last_request_id == 7 && s.state == helix_SIM_HOLD_CURRENT; }, 20s));
  fdm->signal(SIGTERM);
  EXPECT_EQ(fdm->wait_exit(20s), 0) << fdm->output();
}

}  // namespace
