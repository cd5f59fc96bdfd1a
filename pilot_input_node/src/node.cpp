// pilot_input_node run loop (ros2 pendulum demo pattern): set-up first (config, source, DDS entities),
// then a fixed-rate loop on absolute CLOCK_MONOTONIC deadlines (clock_nanosleep TIMER_ABSTIME).
#include "node.hpp"

#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <iostream>
#include <memory>
#include <sstream>

#include "helix/dds/dds.hpp"
#include "helix/pilot/metrics_ranges.hpp"
#include "helix/pilot/source.hpp"
#include "helix/pilot/trim.hpp"
#include "helix/sdk/periodic.hpp"
#include "helix/sdk/qos.hpp"
#include "helix/sdk/state_source.hpp"

namespace helix::pilot {

namespace {

constexpr double kNoSimTimeNote_s = 1.0;     // wall time without sim time before saying so
constexpr int kStatusEveryTicks = 10;        // keyboard status line refresh divider
constexpr double kSimReaderPeriod_s = 1.0;   // reader deadline period: >= any FDM period, so QoS always matches
constexpr double kSlowestMatchedRate_hz = 10.0;  // fdm_node reads PilotControls with period 0.1 s
constexpr double kQosCheckPeriod_s = 1.0;    // how often failed QoS matches are looked for
// VehicleStates kept between two ticks: every sample since the last tick is seen, so that a second writer of
// the vehicle cannot hide the FDM's newest sample behind its own in a one-sample cache.
constexpr int kStateHistory = 16;

double monotonic_s() { return 1e-9 * static_cast<double>(sdk::monotonic_now_ns()); }

// Messages to stderr; in keyboard mode the status line (stdout, "\r", no scrolling) is cleared first.
class Console {
 public:
  explicit Console(bool status_line) : status_line_(status_line) {}
  void note(const std::string& message) {
    if (status_line_) std::cout << "\r\x1b[K" << std::flush;
    std::cerr << "pilot_input_node: " << message << (status_line_ ? "\r\n" : "\n") << std::flush;
  }
  void status(const Controls& c, const std::string& extra) {
    if (status_line_) std::cout << status_line(c, extra) << std::flush;
  }
  bool has_status_line() const { return status_line_; }

 private:
  bool status_line_;
};

std::unique_ptr<Source> make_source(const NodeOptions& o, const Ranges& ranges, Console& console) {
  switch (o.source) {
    case SourceKind::Joystick:
      return std::make_unique<JoystickSource>(o.device, o.joystick_map ? load_joystick_map(*o.joystick_map) : default_joystick_map(),
                                              ranges, [&console](const std::string& m) { console.note(m); });
    case SourceKind::Keyboard: {
      Controls step;
      step.value.fill(o.key_step);
      return std::make_unique<KeyboardSource>(STDIN_FILENO, step);
    }
    case SourceKind::Script:
      if (o.script_csv) return std::make_unique<CsvSource>(load_csv_history(*o.script_csv));
      return std::make_unique<ScriptSource>(o.inputs);
    case SourceKind::Trim: return std::make_unique<TrimHoldSource>();
  }
  return nullptr;
}

TrimSample to_sample(const helix_TrimResult& r) {
  TrimSample s;
  s.request_id = r.request_id;
  s.converged = r.converged;
  s.controls.value = {r.collective, r.lateral_cyclic, r.longitudinal_cyclic, r.pedal};
  s.message.assign(r.message, strnlen(r.message, sizeof r.message));
  return s;
}

std::string describe(const Controls& c) {
  std::ostringstream s;
  s << "collective " << c[Control::Collective] << ", lateral_cyclic " << c[Control::LateralCyclic]
    << ", longitudinal_cyclic " << c[Control::LongitudinalCyclic] << ", pedal " << c[Control::Pedal];
  return s.str();
}

// The subscriptions: TrimResult (events) and sim time (VehicleState stream, SimStatus events).
class Inbox {
 public:
  explicit Inbox(const dds::Participant& p)
      : trims_(p, dds::Profile::Event), states_(p, dds::Profile::Stream, {kSimReaderPeriod_s, kStateHistory, 0}),
        statuses_(p, dds::Profile::Event) {}

  // Applies new trims of `vehicle` to the tracker, saying what changed.
  void poll_trims(std::int32_t vehicle, TrimTracker& tracker, Console& console) {
    helix_TrimResult r[4];
    for (int n; (n = trims_.take(r, 4)) > 0;)
      for (int i = 0; i < n; ++i) {
        if (r[i].vehicle_id != vehicle) continue;
        const TrimSample s = to_sample(r[i]);
        switch (tracker.update(s)) {
          case TrimTracker::Update::First: console.note("trim " + std::to_string(s.request_id) + " received: " + describe(s.controls) + "; publishing"); break;
          case TrimTracker::Update::Changed: console.note("new trim " + std::to_string(s.request_id) + ": recentred on " + describe(s.controls) + " (offsets kept)"); break;
          case TrimTracker::Update::Rejected: console.note("trim " + std::to_string(s.request_id) + " did not converge (" + s.message + "): keeping the previous trim"); break;
          case TrimTracker::Update::None: break;
        }
      }
  }

  // Latest sim time of `vehicle` (VehicleState first, else SimStatus), if any arrived. Only the vehicle's one
  // VehicleState writer counts (sdk/state_source.hpp): a second writer is said once and kept out of the clock.
  std::optional<double> poll_sim_time(std::int32_t vehicle, Console& console) {
    std::optional<double> t;
    helix_VehicleState vs[4];
    dds_instance_handle_t writers[4];
    const auto now = std::chrono::steady_clock::now();
    for (int n; (n = states_.take(vs, writers, 4)) > 0;)
      for (int i = 0; i < n; ++i) {
        if (vs[i].vehicle_id != vehicle) continue;
        if (state_source_.check(writers[i], now) == sdk::StateSource::Verdict::Foreign) {
          if (state_source_.new_foreign_writer())
            console.note("a second VehicleState writer publishes vehicle " + std::to_string(vehicle) +
                         ": its sim time is ignored (the first writer is kept)");
          continue;
        }
        t = vs[i].sim_time_s;
      }
    helix_SimStatus ss[4];
    for (int n; (n = statuses_.take(ss, 4)) > 0;)
      for (int i = 0; i < n; ++i)
        if (ss[i].vehicle_id == vehicle && !t) t = ss[i].sim_time_s;
    return t;
  }

  // Failed matches because of QoS, per subscription, for the start-up check.
  std::array<int, 3> incompatible_qos() {
    return {trims_.incompatible_qos_total(), states_.incompatible_qos_total(), statuses_.incompatible_qos_total()};
  }

 private:
  dds::Reader<helix_TrimResult> trims_;
  dds::Reader<helix_VehicleState> states_;
  dds::Reader<helix_SimStatus> statuses_;
  sdk::StateSource state_source_;
};

// The node: set-up in the constructor (everything that can fail on bad input fails there), then ticks.
class Node {
 public:
  explicit Node(const NodeOptions& o)
      : o_(o),
        ranges_(load_metrics_ranges(o.config)),
        console_(o.source == SourceKind::Keyboard),
        source_(make_source(o, ranges_, console_)),
        participant_(o.domain),
        shutdown_(participant_),
        writer_(participant_, dds::Profile::Stream, {1.0 / o.rate_hz, 0, o.ownership_strength}),
        commands_(participant_, dds::Profile::Event, sdk::aircraft_command_qos()),
        inbox_(participant_),
        clipper_(ranges_, clip_warnings_),
        rate_(sdk::period_from_rate_hz(o.rate_hz)) {
    if (o.initial_controls) trim_.set_initial(*o.initial_controls);
    out_.vehicle_id = o.vehicle_id;
    out_.source_id = o.source_id;
    fired_.assign(o.inputs.size(), false);
  }

  int run() {
    if (o_.rate_hz < kSlowestMatchedRate_hz)
      console_.note("warning: --rate " + format_number(o_.rate_hz) + " Hz is below " + format_number(kSlowestMatchedRate_hz) +
                    " Hz: fdm_node's pilot reader (deadline 5 x 0.1 s) will not match this writer");
    if (o_.source == SourceKind::Keyboard)
      console_.note("keys: w/s or Up/Down longitudinal cyclic, a/d or Left/Right lateral cyclic, r/f or PgUp/PgDn "
                    "collective, q/e or z/x pedal, space or c recentre on the trim, Ctrl-C quit (step " +
                    format_number(o_.key_step) + ")");
    if (!trim_.has_trim())
      console_.note("waiting for a TrimResult of vehicle " + std::to_string(o_.vehicle_id) +
                    " (publishing nothing until then; --initial-controls c,l,lo,p starts without an FDM)");
    const double t_begin = monotonic_s();
    // The fixed-rate loop, until a signal, a quit key or --duration.
    while (!shutdown_.requested() && !source_->quit_requested()) {
      const double now = monotonic_s();
      if (o_.duration_s > 0.0 && now - t_begin >= o_.duration_s) break;
      tick(now);
      rate_.wait_next();
    }
    if (console_.has_status_line()) std::cout << "\r\n" << std::flush;
    console_.note("stopped after " + std::to_string(out_.sample) + " samples; " + rate_.summary());
    return 0;
  }

 private:
  // One period: read trims and sim time, ask the source, publish trim + offsets clipped.
  void tick(double now) {
    inbox_.poll_trims(o_.vehicle_id, trim_, console_);
    if (auto t = inbox_.poll_sim_time(o_.vehicle_id, console_))
      if (clock_.on_sim_time(*t) == ScriptClock::Update::Restarted) {
        console_.note("sim time went back to " + format_number(*t) + " s (reset): the script restarts");
        fired_.assign(fired_.size(), false);
      }
    // Script time: sim time since the first one seen (held with the sim), or wall time since publishing began.
    const double wall_script_s = publishing_since_ ? now - *publishing_since_ : 0.0;
    const Tick tick{o_.time_source == TimeSource::Wall ? wall_script_s : clock_.script_time_s(), now};
    const Controls offsets = source_->offsets(tick);
    check_qos(now);
    const bool status_due = ticks_++ % kStatusEveryTicks == 0;
    if (!trim_.has_trim()) {
      if (status_due) console_.status(offsets, "(offsets; waiting for trim)");
      return;
    }
    if (!publishing_since_) publishing_since_ = now;
    const Controls cmd = clipper_.clip(trim_.compose(offsets));
    publish(cmd);
    send_engine_events(tick.script_time_s);
    if (status_due) console_.status(cmd, "t=" + format_number(std::round(tick.script_time_s * 100.0) / 100.0) + "s");
    report(now);
  }

  void publish(const Controls& cmd) {
    out_.sample++;
    out_.sim_time_s = clock_.sim_time_s();
    out_.collective = cmd[Control::Collective];
    out_.lateral_cyclic = cmd[Control::LateralCyclic];
    out_.longitudinal_cyclic = cmd[Control::LongitudinalCyclic];
    out_.pedal = cmd[Control::Pedal];
    writer_.write(out_);
  }

  // The script's engine events whose time has come, once each, as AircraftCommands (fdm_node applies them).
  void send_engine_events(double script_time_s) {
    if (o_.source != SourceKind::Script) return;
    for (std::size_t i = 0; i < o_.inputs.size(); ++i) {
      const script::Input& in = o_.inputs[i];
      const bool failure = in.kind == script::InputKind::EngineFailure;
      if (fired_[i] || (!failure && in.kind != script::InputKind::EngineRestart) || script_time_s < in.start_s) continue;
      fired_[i] = true;
      helix_AircraftCommand c{};
      c.vehicle_id = o_.vehicle_id;
      c.request_id = ++command_count_;
      c.action = failure ? helix_ACTION_ENGINE_FAILURE : helix_ACTION_ENGINE_RESTART;
      c.engine = static_cast<std::int32_t>(in.engine);
      commands_.write(c);
      console_.note(std::string(failure ? "engine failure" : "engine restart") + " (" +
                    (c.engine == 0 ? std::string("every engine") : "engine " + std::to_string(c.engine)) + ") at t=" +
                    format_number(script_time_s) + " s");
    }
  }

  // Endpoints that did not match ours because of their QoS (a profile mismatch elsewhere), said once a second.
  void check_qos(double now) {
    if (now < next_qos_check_s_) return;
    next_qos_check_s_ = now + kQosCheckPeriod_s;
    const auto readers = inbox_.incompatible_qos();
    const std::array<int, 4> counts = {writer_.incompatible_qos_total(), readers[0], readers[1], readers[2]};
    constexpr const char* kWhat[] = {"PilotControls readers", "TrimResult writers", "VehicleState writers", "SimStatus writers"};
    for (std::size_t i = 0; i < counts.size(); ++i)
      if (counts[i] > qos_reported_[i]) {
        console_.note(std::to_string(counts[i]) + " " + kWhat[i] + " did not match because of incompatible QoS "
                      "(idl/README.md: profiles and periods)");
        qos_reported_[i] = counts[i];
      }
  }

  // Clipping warnings (once per control) and the note that a script has no sim time to follow.
  void report(double now) {
    std::string warnings = clip_warnings_.str();
    if (!warnings.empty()) {
      const std::string prefix = "pilot_input_node: ";
      if (warnings.rfind(prefix, 0) == 0) warnings.erase(0, prefix.size());
      if (warnings.back() == '\n') warnings.pop_back();
      console_.note(warnings);
      clip_warnings_.str("");
    }
    if (source_->uses_script_time() && o_.time_source == TimeSource::Sim && !clock_.has_time() && !no_time_noted_ &&
        now - *publishing_since_ > kNoSimTimeNote_s) {
      no_time_noted_ = true;
      console_.note("no sim time yet (VehicleState/SimStatus of vehicle " + std::to_string(o_.vehicle_id) +
                    "): the script holds at t = 0 (--time wall runs it on the wall clock)");
    }
  }

  const NodeOptions& o_;
  const Ranges ranges_;
  Console console_;
  std::unique_ptr<Source> source_;  // before DDS: a keyboard source restores the terminal last
  dds::Participant participant_;
  dds::ShutdownSignal shutdown_;
  dds::Writer<helix_PilotControls> writer_;
  dds::Writer<helix_AircraftCommand> commands_;
  Inbox inbox_;
  TrimTracker trim_;
  ScriptClock clock_;
  std::ostringstream clip_warnings_;
  Clipper clipper_;
  sdk::PeriodicLoop rate_;
  helix_PilotControls out_{};
  std::optional<double> publishing_since_;
  bool no_time_noted_ = false;
  unsigned long long ticks_ = 0;
  double next_qos_check_s_ = 0.0;
  std::array<int, 4> qos_reported_{};
  std::vector<bool> fired_;  // per script input: its engine event was sent
  unsigned command_count_ = 0;
};

}  // namespace

int run_node(const NodeOptions& options) { return Node(options).run(); }

}  // namespace helix::pilot
