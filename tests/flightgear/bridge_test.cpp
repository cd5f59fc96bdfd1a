// The flightgear_bridge process end to end: this test publishes a VehicleState on DDS domain 171, listens on
// a loopback UDP port, and decodes the FGNetFDM packets the bridge sends there.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <string>

#include "../support/child_process.hpp"
#include "helix/dds/dds.hpp"
#include "helix/flightgear/geodetic.hpp"
#include "helix/flightgear/net_fdm.hpp"

namespace hf = helix::flightgear;
using helix::test::ChildProcess;
using namespace std::chrono_literals;

namespace {
constexpr int kDomain = 171;
constexpr int kVehicle = 7;
constexpr double kDeg = M_PI / 180.0;
// Floats on the wire: 24-bit mantissa (relative 6e-8); 1e-6 relative with a small absolute floor.
constexpr double kFloatTol = 1e-5;
// Doubles on the wire are exact copies: only the test's own arithmetic differs (last bits).
constexpr double kDoubleTol_rad = 1e-12;

// A UDP socket bound to 127.0.0.1 on a free port.
struct Listener {
  int fd = socket(AF_INET, SOCK_DGRAM, 0);
  int port = 0;
  Listener() {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof(a));
    socklen_t len = sizeof(a);
    getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
    port = ntohs(a.sin_port);
  }
  ~Listener() { close(fd); }
  // One datagram within the timeout; its size, or -1.
  int receive(void* buf, std::size_t size, int timeout_ms) {
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, timeout_ms) != 1) return -1;
    return static_cast<int>(recv(fd, buf, size, 0));
  }
};

helix_VehicleState sample_state() {
  helix_VehicleState s{};
  s.vehicle_id = kVehicle;
  s.frame = 1;
  s.x_n_m = 1200.0, s.y_e_m = -800.0, s.z_d_m = -150.0;
  s.phi_rad = 0.1, s.theta_rad = -0.05, s.psi_rad = 2.0;
  s.u_mps = 30.0, s.v_mps = 1.0, s.w_mps = 2.0;
  s.p_radps = 0.01, s.q_radps = 0.02, s.r_radps = 0.03;
  s.airspeed_mps = 30.1;
  s.height_agl_m = 148.5;
  s.rotor_speed_radps = 28.3;
  return s;
}
}  // namespace

TEST(Bridge, ListenerDecodesTheStateItWasSent) {
  Listener listener;
  ASSERT_GT(listener.port, 0);
  ChildProcess bridge({BRIDGE_PATH, "--domain", std::to_string(kDomain), "--vehicle-id", std::to_string(kVehicle),
                       "--port", std::to_string(listener.port), "--rate", "50Hz", "--origin-lat", "52deg",
                       "--origin-lon", "4.37deg", "--origin-alt", "10m"});
  helix::dds::Participant participant(kDomain);
  helix::dds::Writer<helix_VehicleState> writer(participant, helix::dds::Profile::Stream, {.period_s = 0.01});
  ASSERT_TRUE(writer.wait_for_readers(1, 10s)) << bridge.output();
  helix_VehicleState s = sample_state();
  // Another vehicle's state on the same topic must be ignored.
  helix_VehicleState other = s;
  other.vehicle_id = kVehicle + 1, other.x_n_m = -5000.0;

  // Publish for a while (100 Hz) and keep the last packet received.
  hf::NetFdm wire{};
  int packets = 0;
  const auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - t0 < 2s) {
    ++s.frame, ++other.frame;
    writer.write(s);
    writer.write(other);
    hf::NetFdm buf{};
    while (listener.receive(&buf, sizeof(buf), 0) == static_cast<int>(sizeof(buf))) wire = buf, ++packets;
    usleep(10000);
  }
  ASSERT_GT(packets, 0) << bridge.output();
  const hf::NetFdm p = hf::from_network_order(wire);
  EXPECT_EQ(p.version, 24u);
  // Position: the flat-earth conversion about the origin given on the command line.
  const auto g = hf::ned_to_geodetic({52.0 * kDeg, 4.37 * kDeg, 10.0}, s.x_n_m, s.y_e_m, s.z_d_m);
  EXPECT_NEAR(p.latitude, g.latitude_rad, kDoubleTol_rad);
  EXPECT_NEAR(p.longitude, g.longitude_rad, kDoubleTol_rad);
  EXPECT_NEAR(p.altitude, 160.0, 1e-9);
  EXPECT_NEAR(p.phi, 0.1, kFloatTol);
  EXPECT_NEAR(p.theta, -0.05, kFloatTol);
  EXPECT_NEAR(p.psi, 2.0, kFloatTol);
  // Body velocity relative to the air (no wind), ft/s.
  EXPECT_NEAR(p.v_wind_body_north, 30.0 / 0.3048, 30.0 / 0.3048 * kFloatTol);
  EXPECT_NEAR(p.v_wind_body_east, 1.0 / 0.3048, kFloatTol * 10);
  EXPECT_NEAR(p.v_wind_body_down, 2.0 / 0.3048, kFloatTol * 10);
  // Speed is frame-independent: |v_NED| = |v_B|.
  const double v_ned = std::sqrt(p.v_north * p.v_north + p.v_east * p.v_east + p.v_down * p.v_down);
  EXPECT_NEAR(v_ned, std::sqrt(905.0) / 0.3048, 1e-3);
  EXPECT_NEAR(p.vcas, 30.1 * 3600.0 / 1852.0, 1e-3);
  // Height above the FDM's ground, and the main rotor's speed as the engine rpm the Helix model spins with.
  EXPECT_NEAR(p.agl, 148.5, 148.5 * kFloatTol);
  EXPECT_EQ(p.num_engines, 1u);
  EXPECT_NEAR(p.rpm[0], 28.3 * 60.0 / (2.0 * M_PI), 270.0 * kFloatTol);
  std::printf("received %d packets in 2 s at --rate 50Hz\n", packets);
  bridge.signal(SIGINT);
  EXPECT_EQ(bridge.wait_exit(5s), 0) << bridge.output();
}

// Bad command-line input: a clear message naming the option and a non-zero exit.
TEST(Bridge, RejectsBadOptions) {
  ChildProcess bad_rate({BRIDGE_PATH, "--rate", "60"});
  EXPECT_NE(bad_rate.wait_exit(5s), 0);
  EXPECT_NE(bad_rate.output().find("rate"), std::string::npos) << bad_rate.output();
  ChildProcess bad_lat({BRIDGE_PATH, "--origin-lat", "95deg"});
  EXPECT_NE(bad_lat.wait_exit(5s), 0);
  EXPECT_NE(bad_lat.output().find("origin-lat"), std::string::npos) << bad_lat.output();
}
