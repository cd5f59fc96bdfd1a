// flightgear_bridge: VehicleState (DDS) -> FlightGear native FDM packets (FGNetFDM v24, UDP), docs/sdk.md.
#include <boost/program_options.hpp>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <optional>
#include <string>

#include "helix/common/options.hpp"
#include "helix/common/units.hpp"
#include "helix/dds/dds.hpp"
#include "helix/flightgear/packet.hpp"
#include "helix/flightgear/udp_sender.hpp"
#include "helix/sdk/vehicle_state.hpp"
#include "helix/sdk/periodic.hpp"
#include "helix/sdk/qos.hpp"

namespace po = boost::program_options;
using helix::units::Kind;
namespace options = helix::options;

namespace {

// Ranges of this bridge's own options (the shared ones are in helix/common/options.hpp).
constexpr options::Range kPacketRate{Kind::Frequency, 1.0, 1000.0};
// Latitude strictly inside the poles (the NED origin's east axis is undefined at a pole).
constexpr options::Range kLatitude{Kind::Angle, -89.9 * M_PI / 180.0, 89.9 * M_PI / 180.0};
// Ground altitude of the origin: the Dead Sea shore (-430 m) to above any airfield.
constexpr options::Range kOriginAltitude{Kind::Length, -1000.0, 10000.0};
constexpr options::IntRange kPort{1, 65535};
constexpr options::IntRange kDomainOrDefault{-1, 232};

// The default pad: runway 02 of Keflavik (BIKF), inside the scenery Debian's FlightGear 2020.3 data ships
// (Iceland and Hawaii); the elevation is that scenery's terrain there (fgelev).
constexpr const char* kPadLatitude = "63.9650deg";
constexpr const char* kPadLongitude = "-22.6054deg";
constexpr const char* kPadElevation = "34.6m";

struct Options {
  std::string host;
  uint16_t port = 5500;
  double rate_hz = 60.0;
  helix::flightgear::GeodeticOrigin origin;
  int vehicle_id = 1;
  int domain = -1;
  double duration_s = 0.0;
};

// Command line -> Options; nullopt after --help. Throws po::error / std::invalid_argument naming the option.
std::optional<Options> parse_options(int argc, char** argv) {
  po::options_description d(
      "flightgear_bridge: sends the VehicleState of one vehicle to FlightGear as native FDM packets\n"
      "(FGNetFDM v24, UDP). Run FlightGear with launch/fgfs-helix (or: fgfs --fdm=external\n"
      "--native-fdm=socket,in,60,,5500,udp --aircraft=Helix --fg-aircraft=<repo>/flightgear_bridge/aircraft)\n\n"
      "usage: flightgear_bridge [options]\n\noptions");
  d.add_options()("help,h", "this text")
      ("host", po::value<std::string>()->default_value("127.0.0.1"), "FlightGear host (IPv4 address or name)")
      ("port", po::value<int>()->default_value(5500), "FlightGear native-fdm UDP port, 1..65535")
      ("rate", po::value<std::string>()->default_value("60Hz"), "packet rate, 1 Hz to 1 kHz")
      ("origin-lat", po::value<std::string>()->default_value(kPadLatitude),
       "geodetic latitude of the NED origin (the pad), -89.9deg to 89.9deg")
      ("origin-lon", po::value<std::string>()->default_value(kPadLongitude), "longitude of the NED origin, -180deg to 180deg")
      ("origin-alt", po::value<std::string>()->default_value(kPadElevation),
       "elevation of the NED origin above sea level (the FDM's ground, altitude 0, is drawn there), -1 km to 10 km")
      ("vehicle-id", po::value<int>()->default_value(1), "vehicle id (DDS key) to show, 0..2^31-1")
      ("domain", po::value<int>()->default_value(-1), "DDS domain id, 0..232 (-1: Cyclone's default)")
      ("duration", po::value<std::string>()->default_value("0s"), "stop after this wall time, 1 ms to 1e6 s (0s: until SIGINT)");
  po::variables_map vm;
  po::store(po::parse_command_line(argc, argv, d), vm);
  if (vm.count("help")) {
    std::cout << d << "\n";
    return std::nullopt;
  }
  po::notify(vm);
  Options o;
  o.host = vm["host"].as<std::string>();
  auto q = [&](const char* name, const options::Range& range) {
    return options::quantity(name, vm[name].as<std::string>(), range);
  };
  o.port = static_cast<uint16_t>(options::integer("port", vm["port"].as<int>(), kPort));
  o.rate_hz = q("rate", kPacketRate);
  o.origin.latitude_rad = q("origin-lat", kLatitude);
  o.origin.longitude_rad = q("origin-lon", options::kHalfTurnAngle);
  o.origin.altitude_m = q("origin-alt", kOriginAltitude);
  o.vehicle_id = static_cast<int>(options::integer("vehicle-id", vm["vehicle-id"].as<int>(), options::kWireId));
  o.domain = static_cast<int>(options::integer("domain", vm["domain"].as<int>(), kDomainOrDefault));
  o.duration_s = q("duration", options::kRunDuration);
  return o;
}

// The send loop: every period, the newest state (or the last one again) as one network-order packet.
int run(const Options& o) {
  namespace hd = helix::dds;
  hd::Participant participant(o.domain < 0 ? DDS_DOMAIN_DEFAULT : static_cast<dds_domainid_t>(o.domain));
  hd::ShutdownSignal shutdown(participant);
  hd::Reader<helix_VehicleState> states(participant, hd::Profile::Stream, helix::sdk::lenient_stream_reader());
  helix::flightgear::UdpSender sender(o.host, o.port);
  std::printf("flightgear_bridge: vehicle %d -> %s at %g Hz (FGNetFDM v%u, %zu bytes)\n", o.vehicle_id,
              sender.destination().c_str(), o.rate_hz, helix::flightgear::kNetFdmVersion,
              sizeof(helix::flightgear::NetFdm));
  std::fflush(stdout);
  helix::sdk::PeriodicLoop loop(helix::sdk::period_from_rate_hz(o.rate_hz));
  const auto end_iteration = static_cast<uint64_t>(std::llround(o.duration_s * o.rate_hz));
  helix_VehicleState state{};
  bool have_state = false;
  uint64_t sent = 0, failed = 0;
  // Only the vehicle's one VehicleState writer is followed; a second one is said once.
  helix::sdk::StateSource state_source;
  bool foreign_said = false;
  while (!shutdown.requested() && (end_iteration == 0 || loop.iterations() < end_iteration)) {
    loop.wait_next();
    if (state_source.foreign_samples() > 0 && !foreign_said) {
      std::fprintf(stderr, "flightgear_bridge: a second VehicleState writer publishes vehicle %d: its samples are ignored\n", o.vehicle_id);
      foreign_said = true;
    }
    if (helix::sdk::take_newest_state(states, o.vehicle_id, state, &state_source)) have_state = true;
    if (!have_state) continue;
    const auto packet = helix::flightgear::to_network_order(
        helix::flightgear::make_packet(state, o.origin, static_cast<uint32_t>(std::time(nullptr))));
    (sender.send(&packet, sizeof(packet)) ? sent : failed)++;
  }
  std::printf("flightgear_bridge: %llu packets sent, %llu failed; %s\n", static_cast<unsigned long long>(sent),
              static_cast<unsigned long long>(failed), loop.summary().c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // A line at a time: the launcher and a log file see each event when it happens, not at exit.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  helix::dds::ShutdownSignal::block_signals();
  try {
    const auto options = parse_options(argc, argv);
    if (!options) return 0;
    return run(*options);
  } catch (const po::error& e) {
    std::cerr << "flightgear_bridge: " << e.what() << " (see --help)\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "flightgear_bridge: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "flightgear_bridge: " << e.what() << "\n";
    return 1;
  }
}
