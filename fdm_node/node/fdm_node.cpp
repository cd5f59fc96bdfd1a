// fdm_node: the process at the centre of a desktop session (DUECA's model module). Init phase (parse,
// load, trim, create DDS entities, allocate), then mlockall and the scheduler, then the absolute-time
// frame loop. Inputs are checked at the door (pilot_channel.hpp, wire.hpp); re-trims run on a worker
// thread beside the loop (commands.hpp) and every microsecond spent on commands is in the frame statistics.
#include "aircraft_commands.hpp"
#include "commands.hpp"
#include "frame_log.hpp"
#include "helix/config/aircraft_config.hpp"
#include "helix/dds/dds.hpp"
#include "helix/sdk/periodic.hpp"
#include "helix/sdk/qos.hpp"
#include "node_options.hpp"
#include "pilot_channel.hpp"
#include "realtime.hpp"
#include "sim_core.hpp"
#include "snapshot_worker.hpp"
#include "wire.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <optional>
#include <string>

namespace helix::node {
namespace {

using dds::Profile;

constexpr double kPilotPeriodBound_s = 0.1;
// Least wall time between two SimStatus samples sent to answer a command (besides the periodic ones).
constexpr std::int64_t kMinStatusGap_ns = 50'000'000;
// Command log lines (SimControl, rejections) at most this often; the others are counted.
constexpr std::chrono::milliseconds kCommandLogInterval{200};
// VehicleState history of the writer check: a rogue writer at 10 x our rate fits into one frame's take.
constexpr int kStateCheckDepth = 100;
// Its deadline period: it must match a second writer of any rate (requested deadline >= any offered one).
constexpr double kAnyWriterPeriod_s = 100.0;

// DDS entities of the node, created in the init phase.
struct Io {
  dds::Participant participant;
  dds::Writer<helix_VehicleState> state;
  dds::Writer<helix_TrimResult> trim_result;
  dds::Writer<helix_SimStatus> status;
  dds::Reader<helix_PilotControls> pilot;
  dds::Reader<helix_TrimCommand> trim_command;
  dds::Reader<helix_SimControl> sim_control;
  dds::Reader<helix_AircraftCommand> aircraft_command;
  dds::Reader<helix_VehicleState> state_check;  // our own samples and those of any second writer
  dds_instance_handle_t own_state_writer = 0;
  Io(int domain, double period_s)
      : participant(domain < 0 ? DDS_DOMAIN_DEFAULT : static_cast<dds_domainid_t>(domain)),
        // 5 s of history: a logger that stalls that long (slow disk) still gets every frame retransmitted.
        state(participant, Profile::Stream, {period_s, static_cast<int>(std::lround(5.0 / period_s)), 0}),
        trim_result(participant, Profile::Event),
        status(participant, Profile::Event),
        // Lenient period for the pilot reader: deadline 5 x 0.1 s, so that any pilot writing at 10 Hz or
        // faster matches (a reader deadline shorter than the writer's does not match) and a stop is noticed.
        pilot(participant, Profile::Stream, {kPilotPeriodBound_s, 0, 0}),
        trim_command(participant, Profile::Event),
        sim_control(participant, Profile::Event),
        aircraft_command(participant, Profile::Event, sdk::aircraft_command_qos()),
        state_check(participant, Profile::Stream, {kAnyWriterPeriod_s, kStateCheckDepth, 0}) {
    const dds_return_t rc = dds_get_instance_handle(state.handle(), &own_state_writer);
    if (rc != DDS_RETCODE_OK) dds::throw_error("dds_get_instance_handle(VehicleState writer)", rc);
  }
};

// Foreign VehicleState writers already reported (each once).
struct ForeignWriters {
  std::array<dds_instance_handle_t, 8> seen{};
  std::size_t next = 0;
  // True the first time `h` is seen.
  bool first_time(dds_instance_handle_t h) noexcept {
    for (dds_instance_handle_t s : seen)
      if (s == h) return false;
    seen[next++ % seen.size()] = h;
    return true;
  }
};

// Where a frame's compute goes: the sums over the run (the summary prints their means). A frame after a sleep
// finds the caches cold on a shared machine, so each part costs several times its hot-loop benchmark.
struct FrameParts {
  std::int64_t commands_ns = 0, pilot_ns = 0, model_ns = 0, sample_ns = 0, publish_ns = 0;
  std::uint64_t frames = 0;
};

struct Loop {
  const NodeOptions& opt;
  const model::Model& model;
  Io& io;
  SimCore sim;
  PilotChannel pilot;
  sdk::PeriodicLoop clock;  // wall time per frame: frame period / realtime factor; 0 as fast as possible
  FrameLog log;
  TrimWorker& trims;
  unsigned last_request = 0;
  std::int64_t last_status_ns = 0;
  bool status_due = false;                  // a command was handled: answer with a SimStatus soon
  std::optional<TrimRequest> unsent_trim;   // the worker's lock was busy: hand it over next frame
  TrimOutcome outcome;                      // the last trim taken from the worker
  helix_InputHealth health{};
  double command_max_s = 0.0;               // this status window
  LineLimiter command_log{kCommandLogInterval};
  LineLimiter result_log{kCommandLogInterval};  // snapshot outcomes: not swallowed by their command's line
  ForeignWriters foreign;
  std::array<char, 160> last_error{};
  SnapshotWorker* snapshots = nullptr;
  std::optional<SnapshotJob> unsent_snapshot;  // the worker was busy: hand it over next frame
  helix_SnapshotStatus snapshot_status{};
  model::PilotControls controls_in_effect;     // of the last frame (what a snapshot saves)
  helix_GroundEvent last_ground_event = helix_GROUND_NONE;
  double last_ground_event_time_s = 0.0;
  FrameParts parts;
};

// Sets the node's error text (SimStatus.last_error) and prints it once.
// Copies text into dst[size], cut to fit, always terminated.
void copy_bounded(char* dst, std::size_t size, const char* text) noexcept {
  std::size_t n = 0;
  for (; n + 1 < size && text[n] != '\0'; ++n) dst[n] = text[n];
  dst[n] = '\0';
}

void report_error(Loop& L, const char* text) {
  copy_bounded(L.last_error.data(), L.last_error.size(), text);
  std::fprintf(stderr, "fdm_node: %s\n", text);
}

void publish_status(Loop& L, const sdk::TimingSummary& w) {
  helix_SimStatus s{};
  s.vehicle_id = L.opt.vehicle_id;
  s.state = L.sim.mode() == SimMode::Advance ? helix_SIM_ADVANCE : helix_SIM_HOLD_CURRENT;
  s.last_request_id = L.last_request;
  s.sim_time_s = L.sim.sim_time_s();
  s.frame = L.sim.frame();
  s.overruns = L.clock.overruns();
  s.skipped_sim_time_s = static_cast<double>(L.clock.skipped_periods()) / L.opt.rate_hz;
  s.compute_p50_s = w.compute_p50_s, s.compute_p99_s = w.compute_p99_s, s.compute_max_s = w.compute_max_s;
  s.wake_p50_s = w.wake_p50_s, s.wake_p99_s = w.wake_p99_s, s.wake_max_s = w.wake_max_s;
  s.pilot_alive = L.pilot.pilot_alive();
  s.controlling_source_id = L.pilot.pilot_alive() ? L.pilot.controlling_source() : -1;
  copy_text(s.last_error, L.last_error.data());
  s.ground.on_ground = L.sim.on_ground();
  s.ground.touchdowns = L.sim.touchdowns();
  s.ground.liftoffs = L.sim.liftoffs();
  s.ground.last_event = L.last_ground_event;
  s.ground.last_event_time_s = L.last_ground_event_time_s;
  s.systems.engines_running = static_cast<uint32_t>(L.sim.engines_running());
  s.systems.governor_on = L.sim.systems().governor_on;
  s.systems.brake = L.sim.systems().brake;
  s.inputs = L.health;
  s.inputs.rejected_pilot_controls = L.pilot.rejected_samples();
  s.inputs.command_max_s = L.command_max_s;
  s.inputs.trim_in_progress = L.trims.busy();
  s.snapshots = L.snapshot_status;
  L.io.status.write(s);
}

// A refused command's answer: a TrimResult that did not converge, with the reason.
void answer_refused_trim(Loop& L, unsigned request_id, const char* why) {
  helix_TrimResult answer{};
  answer.vehicle_id = L.opt.vehicle_id, answer.request_id = request_id, answer.converged = false;
  copy_text(answer.message, why);
  L.io.trim_result.write(answer);
}

// A finished re-trim from the worker: answered; when good, it becomes the reset point and the state jumps to
// it at this frame boundary (allocation-free: fixed-size state, buffers swapped with the worker).
void apply_trim(Loop& L) {
  if (!L.trims.take_result(L.outcome)) return;
  analysis::TrimResult& r = L.outcome.result;
  const unsigned id = L.outcome.request.request_id;
  // A trim is a state too: never a non-finite one into the simulation.
  if (r.converged && !(model::all_finite(r.x) && std::isfinite(r.u.pilot.collective) && std::isfinite(r.u.pilot.lateral_cyclic) &&
                       std::isfinite(r.u.pilot.longitudinal_cyclic) && std::isfinite(r.u.pilot.pedal))) {
    r.converged = false;
    r.message = "the trim has a non-finite state or control";
  }
  L.io.trim_result.write(to_wire(r, L.model, L.opt.vehicle_id, id));
  L.status_due = true;
  if (!r.converged) {
    char text[sizeof(L.last_error)];
    std::snprintf(text, sizeof text, "trim request %u %s; keeping the previous trim", id,
                  L.outcome.step_ok ? "did not converge" : "was refused: the RK4 step is unstable about it");
    report_error(L, text);
    return;
  }
  L.sim.set_trim(r.x, r.u);
  L.pilot.set_trim_controls(r.u.pilot);
  L.sim.set_mode(L.outcome.request.advance_after ? SimMode::Advance : SimMode::Hold);
  L.last_error[0] = '\0';  // a divergence or a failed trim before it is over
}

// Prints a command line, at most once per kCommandLogInterval (a flood is counted, not printed).
void log_line(LineLimiter& limiter, const char* what, const char* text) {
  std::uint64_t suppressed = 0;
  if (!limiter.allow(sdk::monotonic_now_ns(), suppressed)) return;
  if (suppressed > 0) std::printf("fdm_node: %s (and %llu %s not shown)\n", text, static_cast<unsigned long long>(suppressed), what);
  else std::printf("fdm_node: %s\n", text);
}
void log_command(Loop& L, const char* text) { log_line(L.command_log, "command lines", text); }
// A command's outcome (a snapshot saved or restored by the worker) has a limiter of its own, so that it is
// said even when it follows its command within the interval.
void log_result(Loop& L, const char* text) { log_line(L.result_log, "result lines", text); }

// A snapshot request: saved from this frame's state, or a restore read by the worker and applied when it is
// done (handle_snapshot_result). A request while one waits for the worker replaces it (counted as failed).
void handle_snapshot_request(Loop& L, const helix_SimControl& control) {
  char text[160];
  if (control.action == helix_SIM_SEEK) {
    ++L.snapshot_status.failed;
    std::snprintf(text, sizeof text, "SimControl %u: SIM_SEEK is for a replay (helix-replay); the FDM does not seek", control.request_id);
    report_error(L, text);
    return;
  }
  SnapshotJob job;
  if (control.action == helix_SIM_SAVE_SNAPSHOT) {
    job.kind = SnapshotJob::Kind::Save;
    job.snapshot.frame = L.sim.frame();
    job.snapshot.sim_time_s = L.sim.sim_time_s();
    job.snapshot.frame_period_s = L.sim.frame_period_s();
    job.snapshot.x = L.sim.state();
    job.snapshot.controls = L.controls_in_effect;
    job.snapshot.systems = L.sim.systems();
  } else {
    job.kind = SnapshotJob::Kind::Restore;
    job.number = control.snapshot_number;
  }
  if (L.unsent_snapshot) ++L.snapshot_status.failed;
  L.unsent_snapshot = job;
  std::snprintf(text, sizeof text, "SimControl %u: %s", control.request_id,
                control.action == helix_SIM_SAVE_SNAPSHOT ? "save a snapshot" : "restore a snapshot");
  log_command(L, text);
}

// A finished snapshot job: said, counted in SimStatus.snapshots; a restored state is applied at this frame
// boundary and the simulation holds. Then the next waiting job is handed over.
void handle_snapshot_result(Loop& L) {
  SnapshotResult r;
  if (L.snapshots->take_result(r)) {
    char text[sizeof r.path + sizeof r.error + 80];
    L.status_due = true;
    std::snprintf(L.snapshot_status.last_path, sizeof L.snapshot_status.last_path, "%s", r.path.data());
    if (r.kind == SnapshotResult::Kind::Restored) {
      const double period = L.sim.frame_period_s();
      const auto frame = static_cast<std::uint64_t>(std::llround(r.snapshot.sim_time_s / period));
      if (std::abs(static_cast<double>(frame) * period - r.snapshot.sim_time_s) > 1e-9 * std::max(1.0, r.snapshot.sim_time_s)) {
        r.kind = SnapshotResult::Kind::Failed;
        char why[sizeof r.path + 100];
        std::snprintf(why, sizeof why, "%s: sim time %.9g s is not a whole number of this node's %g s frames", r.path.data(),
                      r.snapshot.sim_time_s, period);
        copy_bounded(r.error.data(), r.error.size(), why);
      } else {
        L.sim.restore(r.snapshot.x, frame, r.snapshot.systems);
        L.pilot.set_trim_controls(r.snapshot.controls);
        L.sim.set_mode(SimMode::Hold);
        L.snapshot_status.last_restored = r.number;
        L.last_error[0] = '\0';
        std::snprintf(text, sizeof text, "snapshot %u restored from %s (sim time %.3f s): holding", r.number, r.path.data(),
                      r.snapshot.sim_time_s);
        log_result(L, text);
      }
    }
    if (r.kind == SnapshotResult::Kind::Saved) {
      ++L.snapshot_status.saved;
      std::snprintf(text, sizeof text, "snapshot %u saved to %s", r.number, r.path.data());
      log_result(L, text);
    }
    if (r.kind == SnapshotResult::Kind::Failed) {
      ++L.snapshot_status.failed;
      std::snprintf(text, sizeof text, "snapshot %s failed: %s", r.job == SnapshotJob::Kind::Save ? "save" : "restore", r.error.data());
      report_error(L, text);
    }
  }
  if (L.unsent_snapshot && L.snapshots->submit(*L.unsent_snapshot)) L.unsent_snapshot.reset();
}

// SimControl: the newest per vehicle (the reader keeps one per instance), checked, applied at once.
void handle_sim_control(Loop& L) {
  helix_SimControl control{};
  char text[160];
  while (L.io.sim_control.take(&control, 1) == 1) {
    if (control.vehicle_id != L.opt.vehicle_id) continue;
    L.last_request = control.request_id;
    L.status_due = true;
    if (!valid(control, text, sizeof text)) {
      if (++L.health.rejected_sim_controls == 1) report_error(L, text);
      continue;
    }
    if (control.action != helix_SIM_ACTION_NONE) {
      handle_snapshot_request(L, control);
      continue;
    }
    if (control.requested == helix_SIM_ADVANCE) L.sim.set_mode(SimMode::Advance), L.last_error[0] = '\0';
    if (control.requested == helix_SIM_HOLD_CURRENT) L.sim.set_mode(SimMode::Hold);
    if (control.requested == helix_SIM_RESET) L.sim.reset_to_trim(), L.sim.set_mode(SimMode::Hold), L.last_error[0] = '\0';
    std::snprintf(text, sizeof text, "SimControl %u: %s", control.request_id,
                  control.requested == helix_SIM_ADVANCE ? "advance" : control.requested == helix_SIM_RESET ? "reset to trim (hold)" : "hold");
    log_command(L, text);
  }
}

// AircraftCommand (engine failure and restart, governor, throttle, brake): checked and applied at once.
void handle_aircraft_command(Loop& L) {
  helix_AircraftCommand aircraft{};
  while (L.io.aircraft_command.take(&aircraft, 1) == 1) {
    if (aircraft.vehicle_id != L.opt.vehicle_id) continue;
    L.last_request = aircraft.request_id;
    L.status_due = true;
    char text[160];
    if (apply_aircraft_command(L.sim, aircraft, text, sizeof text)) log_command(L, text);
    else report_error(L, text);
  }
}

// TrimCommand: checked at the door (refused ones answered at once), then handed to the worker.
void handle_trim_command(Loop& L) {
  helix_TrimCommand command{};
  while (L.io.trim_command.take(&command, 1) == 1) {
    if (command.vehicle_id != L.opt.vehicle_id) continue;
    L.last_request = command.request_id;
    L.status_due = true;
    TrimRequest request;
    char why[160];
    if (!from_wire(command, request.condition, why, sizeof why)) {
      if (++L.health.rejected_trim_commands == 1) report_error(L, why);
      answer_refused_trim(L, command.request_id, why);
      continue;
    }
    request.request_id = command.request_id;
    request.advance_after = command.after == helix_AFTER_TRIM_RUN;
    if (L.unsent_trim) ++L.health.coalesced_trim_commands;
    L.unsent_trim = request;
  }
  if (!L.unsent_trim) return;
  bool accepted = false;
  if (L.trims.submit(*L.unsent_trim, accepted)) ++L.health.coalesced_trim_commands;
  if (accepted) L.unsent_trim.reset();
}

// Commands of this frame: a finished re-trim and snapshot, then SimControl, AircraftCommand, TrimCommand.
void handle_commands(Loop& L) {
  apply_trim(L);
  handle_snapshot_result(L);
  handle_sim_control(L);
  handle_aircraft_command(L);
  handle_trim_command(L);
}

// VehicleStates of our vehicle from a writer that is not this node: counted, each writer reported once.
void check_state_writers(Loop& L) {
  if (L.io.state_check.matched_writers() <= 1) {
    helix_VehicleState own;
    (void)L.io.state_check.take_latest(own);  // only ours: keep the reader's cache empty
    return;
  }
  helix_VehicleState batch[16];
  dds_instance_handle_t writers[16];
  for (int n = 16; n == 16;) {
    n = L.io.state_check.take(batch, writers, 16);
    for (int i = 0; i < n; ++i) {
      if (batch[i].vehicle_id != L.opt.vehicle_id || writers[i] == L.io.own_state_writer) continue;
      ++L.health.foreign_state_samples;
      if (L.foreign.first_time(writers[i]))
        report_error(L, "a second VehicleState writer publishes this vehicle id: its samples are not this node's "
                        "(the session's nodes keep to the first writer)");
    }
  }
}

// Controls in effect this frame from the latest PilotControls sample and the liveliness of the pilots.
const model::PilotControls& read_pilot(Loop& L) {
  helix_PilotControls incoming{}, sample{};
  bool fresh = false;
  while (L.io.pilot.take(&incoming, 1) == 1) {
    if (incoming.vehicle_id != L.opt.vehicle_id) continue;
    sample = incoming;
    fresh = true;
  }
  const model::PilotControls c = from_wire(sample);
  const auto alive = L.io.pilot.liveliness().alive_count;
  const int missed = L.io.pilot.deadline_missed_total();
  const model::PilotControls& in_effect =
      L.pilot.update(fresh ? &c : nullptr, sample.source_id, alive, missed, sample.sim_time_s);
  if (L.pilot.rejected_now() && L.pilot.rejected_samples() == 1) {
    char text[sizeof(L.last_error)];
    std::snprintf(text, sizeof text, "PilotControls from source %d refused (%.3g %.3g %.3g %.3g: non-finite or beyond "
                  "<metrics>); last good kept, counted", sample.source_id, sample.collective, sample.lateral_cyclic,
                  sample.longitudinal_cyclic, sample.pedal);
    report_error(L, text);
  }
  if (L.pilot.lost_now()) report_error(L, "pilot lost (no live PilotControls writer or samples stopped): holding the last controls");
  if (L.pilot.regained_now()) {
    if (L.pilot.controlling_source() < 0) std::printf("fdm_node: a pilot is present, but none of its samples was accepted yet: holding the trim controls\n");
    else std::printf("fdm_node: pilot (source %d) in control\n", L.pilot.controlling_source());
    if (std::strncmp(L.last_error.data(), "pilot lost", 10) == 0) L.last_error[0] = '\0';
  }
  if (L.pilot.source_changed_now()) std::printf("fdm_node: control handed to source %d\n", L.pilot.controlling_source());
  if (L.pilot.clipped_now() && L.pilot.clipped_samples() == 1) report_error(L, "pilot controls outside the <metrics> ranges: clipped (reported once)");
  return in_effect;
}

// A touchdown, lift-off or crash of this frame: said, and published in a SimStatus at once.
void report_ground_event(Loop& L) {
  const GroundEvent e = L.sim.ground_event();
  if (e == GroundEvent::None) return;
  L.last_ground_event = e == GroundEvent::Touchdown ? helix_GROUND_TOUCHDOWN
                        : e == GroundEvent::LiftOff ? helix_GROUND_LIFTOFF : helix_GROUND_CRASH;
  L.last_ground_event_time_s = L.sim.ground_event_time_s();
  if (e != GroundEvent::Crash) {
    std::printf("fdm_node: %s at t=%.2f s\n", e == GroundEvent::Touchdown ? "touchdown" : "lift-off", L.last_ground_event_time_s);
  }
  publish_status(L, L.clock.stats().window());
}

// One frame body after the commands: pilot, integrate, publish. A sample with a non-finite field is never
// published: the last good one goes out again, the node holds and says why (once per hold).
void frame_body(Loop& L, VehicleSample& sample) {
  const std::int64_t t_pilot = sdk::monotonic_now_ns();
  const model::PilotControls& controls = read_pilot(L);
  L.controls_in_effect = controls;
  const std::int64_t t_model = sdk::monotonic_now_ns();
  if (!L.sim.step_frame(controls)) report_error(L, L.sim.error());
  report_ground_event(L);
  const std::int64_t t_sample = sdk::monotonic_now_ns();
  const bool sampled = L.sim.sample(controls, sample);
  const std::int64_t t_publish = sdk::monotonic_now_ns();
  if (!sampled) {
    ++L.health.withheld_states;
    if (L.sim.mode() == SimMode::Advance) {
      L.sim.set_mode(SimMode::Hold);
      report_error(L, "non-finite output (loads or accelerations): holding; the last good VehicleState is republished");
    }
  }
  L.io.state.write(to_wire(sample, L.opt.vehicle_id));
  check_state_writers(L);
  FrameParts& p = L.parts;
  p.pilot_ns += t_model - t_pilot, p.model_ns += t_sample - t_model, p.sample_ns += t_publish - t_sample;
  p.publish_ns += sdk::monotonic_now_ns() - t_publish;
  ++p.frames;
}

// The absolute-time loop: wait, commands and frame body, statistics, overrun resynchronization, status at
// 1 Hz (and soon after a command).
void run_loop(Loop& L, const dds::ShutdownSignal& shutdown) {
  VehicleSample sample;
  const std::uint64_t max_frames = L.opt.duration_s > 0.0 ? static_cast<std::uint64_t>(std::llround(L.opt.duration_s * L.opt.rate_hz)) : 0;
  std::int64_t now = sdk::monotonic_now_ns();
  L.clock.restart(now);
  L.last_status_ns = now;
  const auto status_ns = static_cast<std::int64_t>(L.opt.status_interval_s * 1e9);
  for (std::uint64_t loop_frame = 0; !shutdown.requested() && (max_frames == 0 || loop_frame < max_frames); ++loop_frame) {
    L.clock.wait_next();
    // Commands are part of the frame: the loop's compute time runs from the wake-up to end_frame(), so their
    // time is in the frame statistics and can overrun it.
    const std::int64_t t_commands = sdk::monotonic_now_ns();
    handle_commands(L);
    const std::int64_t commands_ns = sdk::monotonic_now_ns() - t_commands;
    L.parts.commands_ns += commands_ns;
    L.command_max_s = std::max(L.command_max_s, 1e-9 * static_cast<double>(commands_ns));
    frame_body(L, sample);
    now = sdk::monotonic_now_ns();
    const sdk::FrameTiming f = L.clock.end_frame(now);
    L.log.record(L.sim.frame(), L.sim.sim_time_s(), f.wake_late_s, f.compute_s, f.overrun);
    const bool periodic = now - L.last_status_ns >= status_ns;
    if (periodic || (L.status_due && now - L.last_status_ns >= kMinStatusGap_ns)) {
      publish_status(L, L.clock.stats().window());
      if (periodic) L.clock.stats().reset_window(), L.command_max_s = 0.0;
      L.last_status_ns = now;
      L.status_due = false;
    }
  }
}

void print_summary(const Loop& L) {
  const sdk::TimingSummary t = L.clock.stats().total();
  std::printf("fdm_node: %llu frames, sim time %.3f s, overruns %llu (skipped sim time %.3f s)\n"
              "fdm_node: compute p50 %.1f us p99 %.1f us max %.1f us; wake-up lateness p50 %.1f us p99 %.1f us max %.1f us\n",
              static_cast<unsigned long long>(t.frames), L.sim.sim_time_s(), static_cast<unsigned long long>(L.clock.overruns()),
              static_cast<double>(L.clock.skipped_periods()) / L.opt.rate_hz, 1e6 * t.compute_p50_s, 1e6 * t.compute_p99_s,
              1e6 * t.compute_max_s, 1e6 * t.wake_p50_s, 1e6 * t.wake_p99_s, 1e6 * t.wake_max_s);
  const FrameParts& p = L.parts;
  const double per_frame_us = p.frames > 0 ? 1e-3 / static_cast<double>(p.frames) : 0.0;
  std::printf("fdm_node: compute per frame, mean: commands %.1f us, pilot input %.1f us, model steps and gear %.1f us, "
              "sample %.1f us, publish %.1f us\n",
              per_frame_us * static_cast<double>(p.commands_ns), per_frame_us * static_cast<double>(p.pilot_ns),
              per_frame_us * static_cast<double>(p.model_ns), per_frame_us * static_cast<double>(p.sample_ns),
              per_frame_us * static_cast<double>(p.publish_ns));
  const helix_InputHealth& h = L.health;
  std::printf("fdm_node: refused at reception: %llu PilotControls, %llu TrimCommands, %llu SimControls; %llu TrimCommands "
              "coalesced; %llu VehicleStates from a second writer; %llu frames withheld (non-finite)\n",
              static_cast<unsigned long long>(L.pilot.rejected_samples()), static_cast<unsigned long long>(h.rejected_trim_commands),
              static_cast<unsigned long long>(h.rejected_sim_controls), static_cast<unsigned long long>(h.coalesced_trim_commands),
              static_cast<unsigned long long>(h.foreign_state_samples), static_cast<unsigned long long>(h.withheld_states));
}

// --initial-snapshot, read and checked before the start trim (a bad file is a usage error, found at once): the
// snapshot and its frame at this node's frame period, or nullopt after saying why.
std::optional<std::pair<Snapshot, std::uint64_t>> read_initial_snapshot(const model::Model& model, const std::string& path,
                                                                        double period) {
  try {
    Snapshot s = read_snapshot(model, path);
    const auto frame = static_cast<std::uint64_t>(std::llround(s.sim_time_s / period));
    if (std::abs(static_cast<double>(frame) * period - s.sim_time_s) > 1e-9 * std::max(1.0, s.sim_time_s)) {
      std::fprintf(stderr, "fdm_node: --initial-snapshot: %s: sim time %.9g s is not a whole number of %g s frames\n",
                   path.c_str(), s.sim_time_s, period);
      return std::nullopt;
    }
    return std::make_pair(std::move(s), frame);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fdm_node: --initial-snapshot: %s\n", e.what());
    return std::nullopt;
  }
}

// The snapshot's state, controls and sim time are the start and the reset point.
void start_from_snapshot(Loop& L, const std::string& path, const Snapshot& s, std::uint64_t frame) {
  L.sim.set_trim(s.x, s.systems);  // systems.pilot holds the snapshot's controls
  L.sim.restore(s.x, frame, s.systems);
  L.pilot.set_trim_controls(s.controls);
  L.controls_in_effect = s.controls;
  std::printf("fdm_node: starting from snapshot %s (sim time %.3f s, frame %llu)\n", path.c_str(), s.sim_time_s,
              static_cast<unsigned long long>(frame));
}

int run(const NodeOptions& options) {
  // Init phase: load and validate the aircraft.
  const config::LoadResult loaded = config::load_aircraft(options.config, options.inflow);
  if (!loaded.config) {
    for (const auto& e : loaded.errors) std::fprintf(stderr, "%s\n", e.to_string().c_str());
    std::fprintf(stderr, "fdm_node: %zu error(s) in the configuration\n", loaded.errors.size());
    return 1;
  }
  const model::Model model = model::make_model(loaded.config->params);
  NodeOptions opt = options;
  if (opt.auto_step) {  // the step for this model (individual blades: a few degrees of azimuth)
    opt.integration_step_s = auto_integration_step_s(model, 1.0 / opt.rate_hz);
    opt.steps_per_frame = static_cast<int>(std::lround(1.0 / opt.rate_hz / opt.integration_step_s));
  }
  SimTiming timing{1.0 / opt.rate_hz, opt.integration_step_s, opt.steps_per_frame};
  std::optional<std::pair<Snapshot, std::uint64_t>> initial;
  if (!opt.initial_snapshot.empty()) {
    initial = read_initial_snapshot(model, opt.initial_snapshot, timing.frame_period_s);
    if (!initial) return 2;
  }
  // DDS entities before the trim: commands published while we trim are kept (transient-local).
  Io io(opt.domain, timing.frame_period_s);
  dds::ShutdownSignal shutdown(io.participant);
  const auto log_frames = static_cast<std::size_t>(opt.stats_csv.empty() ? 0 : std::min(opt.duration_s > 0 ? opt.duration_s * opt.rate_hz + 16 : 600.0 * opt.rate_hz, 1e7));
  // Start trim (or the start on the ground), on this thread (nothing runs yet); later ones on the worker.
  TrimSite site;
  site.env.ground_elevation_m = opt.ground_elevation_m;
  site.pad = analysis::GroundPad{opt.pad_north_m, opt.pad_east_m, opt.pad_heading_rad};
  const TrimOutcome start = compute_trim(model, site, {opt.trim, 0, opt.start_advancing, opt.start_on_ground},
                                         opt.integration_step_s, nullptr);
  io.trim_result.write(to_wire(start.result, model, opt.vehicle_id, 0));
  if (!start.result.converged) {
    std::fprintf(stderr, "fdm_node: the start %s failed: %s\n", opt.start_on_ground ? "on the ground" : "trim",
                 start.result.message.c_str());
    return 1;
  }
  TrimWorker trims(model, site, opt.integration_step_s, start.result);
  const auto period_ns = opt.realtime_factor > 0.0 ? std::llround(1e9 * timing.frame_period_s / opt.realtime_factor) : 0;
  Loop L{opt, model, io, SimCore(model, site.env, timing), PilotChannel(model.params.controls),
         sdk::PeriodicLoop(std::chrono::nanoseconds(period_ns)), FrameLog(log_frames), trims, 0, 0, false, std::nullopt,
         TrimOutcome{}, helix_InputHealth{}, 0.0, LineLimiter{kCommandLogInterval}, LineLimiter{kCommandLogInterval},
         ForeignWriters{}, {},
         nullptr, std::nullopt, helix_SnapshotStatus{}, model::PilotControls{}, helix_GROUND_NONE, 0.0, FrameParts{}};
  L.sim.set_trim(start.result.x, start.result.u);
  L.pilot.set_trim_controls(start.result.u.pilot);
  L.controls_in_effect = start.result.u.pilot;
  SnapshotWorker snapshots(model, opt.snapshot_dir, opt.config, opt.vehicle_id);
  L.snapshots = &snapshots;
  if (initial) start_from_snapshot(L, opt.initial_snapshot, initial->first, initial->second);
  L.sim.set_mode(opt.start_advancing ? SimMode::Advance : SimMode::Hold);
  // Real-time phase: lock memory, raise the scheduler (warn once without privileges).
  const RealtimeOutcome rt = apply_realtime({opt.sched_fifo, opt.priority, opt.cpu, opt.lock_memory});
  if (!rt.warnings.empty()) std::fprintf(stderr, "fdm_node: warning: %s\n", rt.warnings.c_str());
  std::printf("fdm_node: vehicle %d running at %g Hz (%d x %g ms RK4 steps per frame), realtime factor %g, scheduler %s%s\n",
              opt.vehicle_id, opt.rate_hz, opt.steps_per_frame, 1e3 * opt.integration_step_s, opt.realtime_factor,
              rt.fifo ? "SCHED_FIFO" : "normal", rt.locked ? ", memory locked" : "");
  std::fflush(stdout);
  run_loop(L, shutdown);
  publish_status(L, L.clock.stats().total());
  print_summary(L);
  if (!opt.stats_csv.empty() && !L.log.write_csv(opt.stats_csv.c_str())) {
    std::fprintf(stderr, "fdm_node: cannot write %s: %s\n", opt.stats_csv.c_str(), std::strerror(errno));
    return 1;
  }
  return 0;
}

}  // namespace
}  // namespace helix::node

int main(int argc, char** argv) {
  // A line at a time: the launcher and a log file see each event when it happens, not at exit.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  helix::dds::ShutdownSignal::block_signals();
  int code = 0;
  const auto options = helix::node::parse_node_options(argc, argv, code);
  if (!options) return code;
  try {
    return helix::node::run(*options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fdm_node: error: %s\n", e.what());
    return 1;
  }
}
