// logger_node run loop (node.hpp). Threads: this one waits on DDS and moves samples into the preallocated
// ring (never touches the disk); the writer thread formats rows and writes them (Sink). A slow disk fills
// the ring, whose overflow is counted and reported, and never reaches the FDM: the readers are reliable
// keep-last with depth for the rate, and the FDM's writer never blocks on a keep-last reader.
#include "node.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <optional>
#include <thread>
#include <type_traits>

#include "helix/common/output_file.hpp"
#include "helix/dds/dds.hpp"
#include "helix/logger/kst_session.hpp"
#include "helix/logger/pipeline.hpp"
#include "helix/logger/run_dir.hpp"
#include "helix/sdk/qos.hpp"

namespace helix::logger {
namespace {

// Reader history: five seconds of samples at the expected rate (the logger process may be descheduled that
// long on a loaded machine before it takes them), at least the binding's lossless default.
constexpr double kReaderHistory_s = 5.0;
constexpr int kMinReaderDepth = 2000;
// Participant lease: the writers keep this logger as a reader through a stall of up to this long (a stopped
// or swapped-out process). With Cyclone's default of 10 s, a 10 s stall made the FDM forget the logger just
// before it woke up, and the frames published until it was rediscovered (the newest 0.3-0.4 s) never came.
constexpr std::chrono::seconds kParticipantLease{60};
// Ring: 10 s of samples of every topic at the expected rate (the writer thread may stall that long),
// within 4096 .. 131072 slots (about 1.3 .. 42 MB of RingEntry).
constexpr double kRingHistory_s = 10.0;
constexpr std::size_t kMinRingSlots = 4096;
constexpr std::size_t kMaxRingSlots = 131072;
// kst sliding window printed at start.
constexpr double kKstWindow_s = 20.0;
// Rows of a strip chart's window: the frame rate's for the per-frame topics; for SimStatus, fdm_node's
// default status interval (it does not come once a frame).
long kst_rows(const FileSpec& s, long frame_rows) {
  return s.topic == Topic::SimStatus ? std::lround(kKstWindow_s / sdk::kSimStatusInterval_s) : frame_rows;
}
// Reader deadline period: the logger accepts writers of any rate (requested deadline >= any offered one).
constexpr double kLenientPeriod_s = 100.0;
// How often the reading thread wakes without data (to notice shutdown even if the guard is missed).
constexpr auto kWaitTimeout = std::chrono::milliseconds(200);
// LoggerStatus period (besides the changes of the writing state, which go out at once).
constexpr auto kStatusPeriod = std::chrono::seconds(1);

bool uses(const std::vector<FileSpec>& specs, Topic topic) {
  return std::any_of(specs.begin(), specs.end(), [&](const FileSpec& s) { return s.topic == topic; });
}

// The readers of the topics the files need (absent ones stay empty).
struct Readers {
  std::optional<dds::Reader<helix_VehicleState>> states;
  std::optional<dds::Reader<helix_PilotControls>> controls;
  std::optional<dds::Reader<helix_SimStatus>> status;

  Readers(const dds::Participant& p, const NodeOptions& o) {
    const int depth = std::max(kMinReaderDepth, static_cast<int>(std::ceil(kReaderHistory_s * o.rate_hz)));
    const dds::QosOptions stream{kLenientPeriod_s, depth, 0};
    if (uses(o.specs, Topic::VehicleState)) states.emplace(p, dds::Profile::StreamLossless, stream);
    if (uses(o.specs, Topic::PilotControls)) controls.emplace(p, dds::Profile::StreamLossless, stream);
    if (uses(o.specs, Topic::SimStatus)) status.emplace(p, dds::Profile::Event, dds::QosOptions{});
  }

  // Takes everything available from every reader into the intake; returns the number of samples.
  std::size_t drain(Intake& intake) {
    return drain_one(states, intake) + drain_one(controls, intake) + drain_one(status, intake);
  }

  // Reports liveliness changes of the stream writers (FDM, pilot) through the ring.
  void poll_liveliness(Intake& intake) {
    poll_one(states, Topic::VehicleState, intake);
    poll_one(controls, Topic::PilotControls, intake);
  }

  template <class T>
  static void poll_one(std::optional<dds::Reader<T>>& reader, Topic topic, Intake& intake) {
    if (!reader) return;
    const auto l = reader->liveliness();
    if (l.alive_count < 0 || (l.alive_change == 0 && l.not_alive_change == 0)) return;
    intake.note(topic, {l.alive_count, l.not_alive_count, std::max(0, -l.alive_change), std::max(0, l.alive_change),
                        std::max(0, l.not_alive_change)});
  }

  template <class T>
  static std::size_t drain_one(std::optional<dds::Reader<T>>& reader, Intake& intake) {
    if (!reader) return 0;
    T batch[dds::Reader<T>::kBatch];
    dds_instance_handle_t writers[dds::Reader<T>::kBatch];
    std::size_t total = 0;
    for (int n = 1; n > 0;) {
      n = reader->take(batch, writers, dds::Reader<T>::kBatch);
      const auto now = std::chrono::steady_clock::now();
      for (int i = 0; i < n; ++i) {
        // VehicleState: only the vehicle's one writer is logged.
        if constexpr (std::is_same_v<T, helix_VehicleState>) intake.offer(batch[i], writers[i], now);
        else intake.offer(batch[i]);
      }
      total += static_cast<std::size_t>(std::max(n, 0));
    }
    return total;
  }
};

// Session facts, written at start; the summary is appended at the end.
void write_session(const std::string& path, const NodeOptions& o, const std::string& run_dir, long kst_frames) {
  std::ofstream out(path);
  const std::time_t now = std::time(nullptr);
  char stamp[64];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%S%z", std::localtime(&now));
  out << "start: " << stamp << "\ncommand: " << o.command_line << "\nvehicle_id: " << o.vehicle_id
      << "\ndomain: " << o.domain << "\nrate_hz: " << o.rate_hz << "\nflush_interval_s: " << o.flush_interval_s
      << "\nconfig_file: " << (o.config_file_name.empty() ? "(not given)" : o.config_file_name)
      << "\ncsv_header_line: " << (o.header ? "yes ('#' line 1)" : "no (names and units below)") << "\n";
  for (const FileSpec& s : o.specs) {
    out << "\nfile: " << s.name << " (topic " << topic_name(s.topic) << ", one row per sample)\n"
        << "kst: " << kst_command(run_dir + "/" + s.name, s, kst_rows(s, kst_frames)) << "\ncolumns:\n"
        << describe_columns(s.topic, s.columns);
  }
  if (!out) throw std::runtime_error(path + ": cannot write");
}

// Writer thread body: drains the ring until `stop`, then once more; reports ring overflow as it grows.
void writer_loop(Sink& sink, Ring& ring, const Intake& intake, const std::atomic<bool>& stop,
                 std::chrono::nanoseconds nap) {
  std::uint64_t reported_drops = 0;
  while (!stop.load(std::memory_order_acquire)) {
    if (sink.drain(ring) == 0) std::this_thread::sleep_for(nap);
    if (const std::uint64_t d = intake.dropped(); d != reported_drops) {
      std::fprintf(stderr, "logger_node: ring full: %llu samples dropped so far (disk too slow)\n",
                   static_cast<unsigned long long>(d));
      reported_drops = d;
    }
  }
  sink.drain(ring);
  sink.finish();
}

std::string totals_line(const char* what, const SequenceTotals& t) {
  return std::string(what) + ": received " + std::to_string(t.received) + ", gaps " + std::to_string(t.gaps) +
         " (" + std::to_string(t.missing) + " missing), duplicates " + std::to_string(t.duplicates) +
         ", out of order " + std::to_string(t.backward) + ", source changes " + std::to_string(t.source_changes);
}

// Final summary: files, counters, ring drops, CPU (getrusage); to stderr and session.txt.
std::string summary(const Sink& sink, const Intake& intake, const Ring& ring) {
  std::string s = "summary:\n";
  for (const Sink::FileStats& f : sink.stats())
    s += "  " + f.name + ": " + std::to_string(f.rows) + " rows" +
         (f.error.empty() ? "" : ", write error: " + f.error + " (" + std::to_string(f.write_errors) + " failed writes, " +
                                     std::to_string(f.rows_lost) + " rows lost)") + "\n";
  s += "  " + totals_line("VehicleState frames", intake.frames()) + "\n";
  s += "  " + totals_line("PilotControls samples", intake.controls()) + "\n";
  s += "  SimStatus samples: " + std::to_string(intake.status_samples()) + "\n";
  s += "  stream writers died or stalled (liveliness): " + std::to_string(intake.writers_died()) + ", left: " +
       std::to_string(intake.writers_left()) + "\n";
  s += "  other vehicles' samples ignored: " + std::to_string(intake.other_vehicles()) + "\n";
  s += "  VehicleStates from a second writer not logged: " + std::to_string(intake.foreign_states()) + "\n";
  s += "  ring (" + std::to_string(ring.capacity()) + " slots) overflow: " + std::to_string(intake.dropped()) +
       " samples dropped\n";
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  char cpu[128];
  std::snprintf(cpu, sizeof cpu, "  cpu: user %.3f s, system %.3f s\n", ru.ru_utime.tv_sec + ru.ru_utime.tv_usec * 1e-6,
                ru.ru_stime.tv_sec + ru.ru_stime.tv_usec * 1e-6);
  return s + cpu;
}

// The DDS side: participant, readers, the SIGINT/SIGTERM guard and the waitset on all of them.
struct Subscription {
  dds::Participant participant;
  Readers readers;
  dds::Writer<helix_LoggerStatus> status;  // the logger's own health, for the session's UIs
  dds::ShutdownSignal shutdown;
  dds::WaitSet waitset;

  explicit Subscription(const NodeOptions& o)
      : participant(o.domain, kParticipantLease), readers(participant, o), status(participant, dds::Profile::Event),
        shutdown(participant), waitset(participant) {
    waitset.attach(shutdown.guard(), 0);
    if (readers.states) waitset.attach(readers.states->read_condition(), 1);
    if (readers.controls) waitset.attach(readers.controls->read_condition(), 2);
    if (readers.status) waitset.attach(readers.status->read_condition(), 3);
  }
};

// LoggerStatus of the sink's health now (rows, losses, the last error).
helix_LoggerStatus logger_status(const NodeOptions& o, const Sink& sink, const Intake& intake) {
  const Sink::Health h = sink.health();
  helix_LoggerStatus s{};
  s.vehicle_id = o.vehicle_id;
  s.rows_written = h.rows_written;
  s.rows_lost = h.rows_lost;
  s.ring_dropped = intake.dropped();
  s.write_errors = h.write_errors;
  s.writing = !h.failing;
  std::snprintf(s.last_error, sizeof s.last_error, "%s", h.last_error.c_str());
  return s;
}

// A kst2 session file beside each strip-chart CSV; the CSV is named by its absolute path (kst2 opens it
// from there, wherever the session file is opened from).
void write_kst_sessions(const std::string& run_dir, const std::vector<FileSpec>& specs, long kst_frames) {
  char real[PATH_MAX];
  const std::string dir = ::realpath(run_dir.c_str(), real) != nullptr ? std::string(real) : run_dir;
  for (const FileSpec& s : specs) {
    if (!s.strip_chart) continue;
    std::string error;
    if (!io::write_whole_file("--output-dir", kst_session_path(run_dir, s), kst_session(dir + "/" + s.name, s, kst_rows(s, kst_frames)),
                              error))
      throw std::runtime_error(error);
  }
}

std::size_t ring_slots(const NodeOptions& o) {
  const std::size_t topics = static_cast<std::size_t>(uses(o.specs, Topic::VehicleState)) +
                             uses(o.specs, Topic::PilotControls) + uses(o.specs, Topic::SimStatus);
  return std::clamp(static_cast<std::size_t>(kRingHistory_s * o.rate_hz * topics), kMinRingSlots, kMaxRingSlots);
}

}  // namespace

int run_node(const NodeOptions& o) {
  // DDS first (a bad CYCLONEDDS_URI leaves no empty run directory); samples wait in the reader history.
  Subscription dds(o);
  const std::string run_dir = make_run_dir(o.output_dir, std::time(nullptr));
  update_latest(o.output_dir, run_dir);
  const long kst_frames = std::lround(kKstWindow_s * o.rate_hz);
  write_session(run_dir + "/session.txt", o, run_dir, kst_frames);
  Ring ring(ring_slots(o));
  Intake intake(ring, o.vehicle_id);
  Sink sink(run_dir, o.specs, std::chrono::nanoseconds(std::llround(o.flush_interval_s * 1e9)), stderr,
            o.header);

  write_kst_sessions(run_dir, o.specs, kst_frames);

  std::printf("logger_node: logging vehicle %d to %s\n", o.vehicle_id, run_dir.c_str());
  for (const FileSpec& s : o.specs) {
    if (!s.strip_chart) continue;
    std::printf("  %s\n", kst_command(run_dir + "/" + s.name, s, kst_rows(s, kst_frames)).c_str());
    std::printf("  kst2 %s  (labelled panels)\n", kst_session_path(run_dir, s).c_str());
  }
  std::fflush(stdout);

  // Writer thread: naps half the flush interval when the ring is empty (0.5 ms .. 20 ms).
  std::atomic<bool> stop{false};
  const auto nap = std::chrono::nanoseconds(std::clamp<long long>(std::llround(o.flush_interval_s * 0.5e9), 500'000, 20'000'000));
  std::thread writer([&] { writer_loop(sink, ring, intake, stop, nap); });

  // Reading loop until SIGINT/SIGTERM; then whatever the readers still hold. LoggerStatus once a second,
  // and at once when writing starts or stops failing.
  auto next_status = std::chrono::steady_clock::now();
  bool was_writing = true;
  while (!dds.shutdown.requested()) {
    dds.waitset.wait(kWaitTimeout);
    dds.readers.drain(intake);
    dds.readers.poll_liveliness(intake);
    const auto now = std::chrono::steady_clock::now();
    const helix_LoggerStatus status = logger_status(o, sink, intake);
    if (now >= next_status || status.writing != was_writing) {
      dds.status.write(status);
      was_writing = status.writing;
      next_status = now + kStatusPeriod;
    }
  }
  dds.readers.drain(intake);
  stop.store(true, std::memory_order_release);
  writer.join();
  dds.status.write(logger_status(o, sink, intake));

  const std::string text = summary(sink, intake, ring);
  std::fprintf(stderr, "logger_node: %s", text.c_str());
  std::ofstream session(run_dir + "/session.txt", std::ios::app);
  session << "\n" << text;
  session.flush();
  if (!session) std::fprintf(stderr, "logger_node: %s/session.txt: cannot append the summary (disk full?)\n", run_dir.c_str());
  bool write_error = false;
  for (const Sink::FileStats& f : sink.stats()) write_error = write_error || !f.error.empty() || f.rows_lost > 0;
  return (write_error || intake.dropped() > 0) ? 1 : 0;
}

}  // namespace helix::logger
