// helix-replay: republishes a recorded run (VehicleState and PilotControls, with their recorded sim times
// and frame counters) as the live nodes did, at real time or N times faster; holds, resumes and seeks on
// SimControl (HOLD_CURRENT pauses, ADVANCE resumes, RESET goes back to the start and holds, SIM_SEEK jumps);
// SimStatus says where it is. Visuals, loggers and attached nodes follow it as they follow a live session.
#include <boost/program_options.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>

#include "helix/common/options.hpp"
#include "helix/common/units.hpp"
#include "helix/dds/dds.hpp"
#include "helix/replay/recording.hpp"
#include "helix/sdk/periodic.hpp"
#include "helix/sdk/qos.hpp"
#include "helix/sdk/wire_enum.hpp"

namespace po = boost::program_options;
namespace options = helix::options;
using helix::units::Kind;

namespace {

struct Options {
  std::string run_dir;
  double speed = 1.0;
  bool loop = false;
  bool hold_at_end = false;  // at the end, hold (repeat the last frame) until stopped, instead of exiting
  double duration_s = 0.0;  // replayed sim time; 0: the whole recording (each loop)
  int vehicle_id = -1;      // -1: as recorded
  int domain = -1;
};

// Ranges of this program's own options (the shared ones are in helix/common/options.hpp).
constexpr options::Range kSpeed{Kind::Dimensionless, 0.01, 1000.0};     // as fdm_node's --realtime-factor
constexpr options::IntRange kVehicleIdOrRecorded{-1, 2147483647};      // -1: as recorded
constexpr options::IntRange kDomainOrDefault{-1, 232};                 // -1: Cyclone's default domain

// Fastest loop of the replay: above this, one wake-up publishes several frames.
constexpr double kMinLoopPeriod_s = 0.001;
constexpr std::int64_t kStatusInterval_ns = 1'000'000'000;
// Longest wait for a matched VehicleState (and PilotControls) reader before the replay starts.
constexpr std::chrono::milliseconds kReaderWait{5000};

std::optional<Options> parse_options(int argc, char** argv) {
  po::options_description d(
      "helix-replay: republishes a recorded run (runs/<stamp>: vehicle_state_full.csv, pilot_controls_full.csv)\n"
      "as VehicleState and PilotControls with their recorded sim times and frame counters, at real time or\n"
      "--speed times faster. SimControl: HOLD_CURRENT pauses, ADVANCE resumes, RESET goes back to the start\n"
      "(holding), SIM_SEEK jumps to seek_time_s. Run it instead of fdm_node and pilot_input_node.\n\n"
      "usage: helix-replay RUN_DIR [options]\n\noptions");
  d.add_options()("help,h", "this text")
      ("run-dir", po::value<std::string>(), "the run directory (also the first positional argument)")
      ("speed", po::value<double>()->default_value(1.0), "sim seconds per wall second, 0.01 to 1000")
      ("loop", po::bool_switch(), "start again from the beginning at the end")
      ("hold-at-end", po::bool_switch(), "at the end (of the recording or --duration) hold on the last frame until "
                                          "stopped or commanded (SimControl), instead of exiting")
      ("duration", po::value<std::string>()->default_value("0s"),
       "stop after this much replayed sim time, 1 ms to 1e6 s (0s: the recording, once or --loop forever)")
      ("vehicle-id", po::value<int>()->default_value(-1),
       "publish the recording under this vehicle id, 0..2^31-1 (-1: as recorded)")
      ("domain", po::value<int>()->default_value(-1), "DDS domain id, 0..232 (-1: Cyclone's default)");
  po::positional_options_description positional;
  positional.add("run-dir", 1);
  po::variables_map vm;
  po::store(po::command_line_parser(argc, argv).options(d).positional(positional).run(), vm);
  if (vm.count("help")) {
    std::cout << d << "\n";
    return std::nullopt;
  }
  po::notify(vm);
  Options o;
  if (!vm.count("run-dir")) throw std::invalid_argument("RUN_DIR: missing (the run directory to replay)");
  o.run_dir = vm["run-dir"].as<std::string>();
  o.speed = options::number("speed", vm["speed"].as<double>(), kSpeed);
  o.loop = vm["loop"].as<bool>();
  o.hold_at_end = vm["hold-at-end"].as<bool>();
  // Replayed sim time, in the range of a run's length.
  o.duration_s = options::quantity("duration", vm["duration"].as<std::string>(), options::kRunDuration);
  o.vehicle_id = static_cast<int>(options::integer("vehicle-id", vm["vehicle-id"].as<int>(), kVehicleIdOrRecorded));
  o.domain = static_cast<int>(options::integer("domain", vm["domain"].as<int>(), kDomainOrDefault));
  return o;
}

struct Io {
  helix::dds::Participant participant;
  helix::dds::Writer<helix_VehicleState> states;
  helix::dds::Writer<helix_PilotControls> controls;
  helix::dds::Writer<helix_SimStatus> status;
  helix::dds::Reader<helix_SimControl> commands;
  Io(int domain, double period_s)
      : participant(domain < 0 ? DDS_DOMAIN_DEFAULT : static_cast<dds_domainid_t>(domain)),
        // As the FDM's writer: 5 s of history, so that a logger that stalls gets every frame again.
        states(participant, helix::dds::Profile::Stream, {period_s, static_cast<int>(std::lround(5.0 / period_s)), 0}),
        controls(participant, helix::dds::Profile::Stream, helix::sdk::controls_writer(period_s, helix::sdk::kPilotOwnershipStrength)),
        status(participant, helix::dds::Profile::Event),
        commands(participant, helix::dds::Profile::Event) {}
};

// Where the replay is and what it published last.
struct Cursor {
  std::size_t next = 0;       // next event to publish
  double clock_s = 0.0;       // replay sim time
  double replayed_s = 0.0;    // sim time replayed in total (over loops), for --duration
  bool paused = false;
  bool ended = false;
  unsigned last_request = 0;
  helix_VehicleState last_state{};
  helix_PilotControls last_controls{};
  bool have_state = false, have_controls = false;
  unsigned long long published = 0;
};

void publish_status(Io& io, const Cursor& c, int vehicle_id, const std::string& note) {
  helix_SimStatus s{};
  s.vehicle_id = vehicle_id;
  s.state = c.paused ? helix_SIM_HOLD_CURRENT : helix_SIM_ADVANCE;
  s.last_request_id = c.last_request;
  s.sim_time_s = c.have_state ? c.last_state.sim_time_s : 0.0;
  s.frame = c.have_state ? c.last_state.frame : 0;
  s.pilot_alive = c.have_controls;
  s.controlling_source_id = c.have_controls ? c.last_controls.source_id : -1;
  std::snprintf(s.last_error, sizeof s.last_error, "%s", note.c_str());
  io.status.write(s);
}

// Moves the cursor to the first event at or after `t` (the replay clock follows).
void seek_to(Cursor& c, const std::vector<helix::replay::Event>& events, double t) {
  c.next = helix::replay::seek(events, t);
  c.clock_s = c.next < events.size() ? events[c.next].sim_time_s : t;
  c.ended = false;
}

// SimControl of the replayed vehicle; true when one was handled.
// After a seek: the frame at the new position is the one shown (and repeated while holding).
void show_position(Io& io, Cursor& c, const helix::replay::Recording& r, const std::vector<helix::replay::Event>& events,
                   int vehicle_id) {
  for (std::size_t i = c.next; i < events.size(); ++i) {
    if (events[i].kind != helix::replay::Event::Kind::State) continue;
    c.last_state = r.states[events[i].index];
    c.last_state.vehicle_id = vehicle_id;
    c.have_state = true;
    io.states.write(c.last_state);
    return;
  }
}

bool handle_commands(Io& io, Cursor& c, const helix::replay::Recording& r, const std::vector<helix::replay::Event>& events,
                     int vehicle_id) {
  helix_SimControl command{};
  bool handled = false;
  while (io.commands.take(&command, 1) == 1) {
    if (command.vehicle_id != vehicle_id) continue;
    handled = true;
    c.last_request = command.request_id;
    // The enum fields through their integers (a peer may send any value: sdk/wire_enum.hpp).
    const std::int32_t action = helix::sdk::wire_value(command.action), requested = helix::sdk::wire_value(command.requested);
    if (action == helix_SIM_SEEK && std::isfinite(command.seek_time_s)) {
      // Beyond the recording's end: its last frame (there is nothing later to show).
      const double end_s = events.empty() ? command.seek_time_s : events.back().sim_time_s;
      const bool beyond = command.seek_time_s > end_s;
      seek_to(c, events, beyond ? end_s : command.seek_time_s);
      show_position(io, c, r, events, vehicle_id);
      std::printf("helix-replay: SimControl %u: seek to %.3f s%s\n", command.request_id, c.clock_s,
                  beyond ? " (the recording's end: the request was beyond it)" : "");
    } else if (action == helix_SIM_SAVE_SNAPSHOT || action == helix_SIM_RESTORE_SNAPSHOT) {
      std::fprintf(stderr, "helix-replay: SimControl %u: snapshots are the FDM's (ignored by a replay)\n", command.request_id);
    } else if (action != helix_SIM_ACTION_NONE) {
      std::fprintf(stderr, "helix-replay: SimControl %u refused: action %d is not SIM_SEEK with a finite time, "
                   "SIM_SAVE_SNAPSHOT, SIM_RESTORE_SNAPSHOT or SIM_ACTION_NONE\n", command.request_id, static_cast<int>(action));
    } else if (requested == helix_SIM_HOLD_CURRENT) {
      c.paused = true;
      std::printf("helix-replay: SimControl %u: hold at %.3f s\n", command.request_id, c.clock_s);
    } else if (requested == helix_SIM_ADVANCE) {
      c.paused = false;
      std::printf("helix-replay: SimControl %u: advance from %.3f s\n", command.request_id, c.clock_s);
    } else if (requested == helix_SIM_RESET) {
      seek_to(c, events, -INFINITY);
      show_position(io, c, r, events, vehicle_id);
      c.paused = true;
      std::printf("helix-replay: SimControl %u: back to the start (hold)\n", command.request_id);
    } else {
      std::fprintf(stderr, "helix-replay: SimControl %u refused: requested state %d is not HOLD_CURRENT, ADVANCE or RESET\n",
                   command.request_id, static_cast<int>(requested));
    }
    std::fflush(stdout);
  }
  return handled;
}

// Publishes every event up to the replay clock, in order; at the end of the recording loops or ends.
void publish_due(Io& io, Cursor& c, const helix::replay::Recording& r, const std::vector<helix::replay::Event>& events,
                 const Options& o, int vehicle_id) {
  while (c.next < events.size() && events[c.next].sim_time_s <= c.clock_s) {
    const helix::replay::Event& e = events[c.next++];
    if (e.kind == helix::replay::Event::Kind::State) {
      c.last_state = r.states[e.index];
      c.last_state.vehicle_id = vehicle_id;
      io.states.write(c.last_state);
      c.have_state = true;
    } else {
      c.last_controls = r.controls[e.index];
      c.last_controls.vehicle_id = vehicle_id;
      io.controls.write(c.last_controls);
      c.have_controls = true;
    }
    ++c.published;
  }
  if (c.next < events.size()) return;
  if (o.loop) seek_to(c, events, -INFINITY);
  else c.ended = true;
}

// The end of the recording or of --duration: exit, or hold on the last frame (--hold-at-end).
void reach_end(Cursor& c, const Options& o) {
  if (!o.hold_at_end || c.paused) return;
  c.ended = false;
  c.paused = true;
  std::printf("helix-replay: end of the replay at %.3f s (frame %llu): holding\n", c.clock_s,
              static_cast<unsigned long long>(c.have_state ? c.last_state.frame : 0));
  std::fflush(stdout);
}

int run(const Options& o) {
  const helix::replay::Recording r = helix::replay::read_recording(o.run_dir);
  const std::vector<helix::replay::Event> events = helix::replay::timeline(r);
  const int vehicle_id = o.vehicle_id >= 0 ? o.vehicle_id : r.states.front().vehicle_id;
  Io io(o.domain, r.frame_period_s);
  helix::dds::ShutdownSignal shutdown(io.participant);
  const double loop_period_s = std::max(r.frame_period_s / o.speed, kMinLoopPeriod_s);
  const double clock_step_s = loop_period_s * o.speed;
  std::printf("helix-replay: %s: %zu VehicleStates (frames %llu..%llu, %.3f..%.3f s), %zu PilotControls; vehicle %d at x%g%s\n",
              o.run_dir.c_str(), r.states.size(), static_cast<unsigned long long>(r.states.front().frame),
              static_cast<unsigned long long>(r.states.back().frame), r.states.front().sim_time_s, r.states.back().sim_time_s,
              r.controls.size(), vehicle_id, o.speed, o.loop ? ", looping" : "");
  if (r.controls.empty()) {
    std::fprintf(stderr, "helix-replay: warning: %s/pilot_controls_full.csv is missing or empty: no PilotControls are "
                 "replayed (the logger's default set writes it)\n", o.run_dir.c_str());
  }
  std::fflush(stdout);
  // Samples written before a reader matches never reach it (volatile streams, as live): wait a little for
  // the session's readers (a logger, a visual), then start whether or not one came.
  if (!io.states.wait_for_readers(1, kReaderWait) || (!r.controls.empty() && !io.controls.wait_for_readers(1, kReaderWait)))
    std::printf("helix-replay: no reader yet after %lld s: replaying anyway\n", static_cast<long long>(kReaderWait.count() / 1000));
  Cursor c;
  seek_to(c, events, -INFINITY);
  helix::sdk::PeriodicLoop loop(std::chrono::nanoseconds(std::llround(loop_period_s * 1e9)));
  std::int64_t last_status = 0, last_repeat = 0;
  const auto repeat_ns = static_cast<std::int64_t>(r.frame_period_s * 1e9);
  while (!shutdown.requested() && !c.ended) {
    loop.wait_next();
    const bool command = handle_commands(io, c, r, events, vehicle_id);
    const std::int64_t now = helix::sdk::monotonic_now_ns();
    if (!c.paused) {
      const double step = o.duration_s > 0.0 ? std::min(clock_step_s, o.duration_s - c.replayed_s) : clock_step_s;
      c.clock_s += step;
      c.replayed_s += step;
      publish_due(io, c, r, events, o, vehicle_id);
      if (o.duration_s > 0.0 && c.replayed_s >= o.duration_s) c.ended = true;
      if (c.ended) reach_end(c, o);
    } else if (now - last_repeat >= repeat_ns) {
      // Holding, as the FDM does: the current frame again every frame period (stream deadlines stay met).
      if (c.have_state) io.states.write(c.last_state);
      if (c.have_controls) io.controls.write(c.last_controls);
      last_repeat = now;
    }
    if (command || now - last_status >= kStatusInterval_ns) {
      publish_status(io, c, vehicle_id, "replay of " + o.run_dir);
      last_status = now;
    }
  }
  publish_status(io, c, vehicle_id, "replay of " + o.run_dir + " ended");
  std::printf("helix-replay: %llu samples published, replayed %.3f s of sim time; %s\n", c.published, c.replayed_s,
              loop.summary().c_str());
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
    std::cerr << "helix-replay: " << e.what() << " (see --help)\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "helix-replay: " << e.what() << " (see --help)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "helix-replay: " << e.what() << "\n";
    return 1;
  }
}
