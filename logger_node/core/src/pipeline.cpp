// Intake and Sink (pipeline.hpp).
#include "helix/logger/pipeline.hpp"

#include <algorithm>
#include <fstream>
#include <stdexcept>

namespace helix::logger {

void Intake::push(const AnySample& sample, const SequenceEvent& event) {
  using Kind = SequenceEvent::Kind;
  // An event worth reporting travels ahead of its sample.
  if (event.kind != Kind::InOrder && event.kind != Kind::First) {
    RingEntry e;
    e.kind = RingEntry::Kind::Sequence;
    e.event = event;
    e.sample = sample;
    if (!ring_.push(e)) dropped_.fetch_add(1, std::memory_order_relaxed);
  }
  if (!event.keep()) return;
  RingEntry e;
  e.sample = sample;
  if (!ring_.push(e)) dropped_.fetch_add(1, std::memory_order_relaxed);
}

void Intake::offer(const helix_VehicleState& s) {
  if (s.vehicle_id != vehicle_id_) {
    ++other_vehicles_;
    return;
  }
  AnySample a{Topic::VehicleState, {}};
  a.vehicle_state = s;
  push(a, frames_.observe(s.frame));
}

void Intake::push_writer_note(bool new_source) {
  RingEntry e;
  e.kind = RingEntry::Kind::StateWriter;
  e.liveliness.alive = new_source ? 1 : 0;
  e.sample.topic = Topic::VehicleState;
  if (!ring_.push(e)) dropped_.fetch_add(1, std::memory_order_relaxed);
}

void Intake::offer(const helix_VehicleState& s, dds_instance_handle_t writer, std::chrono::steady_clock::time_point now) {
  if (s.vehicle_id != vehicle_id_) {
    ++other_vehicles_;
    return;
  }
  switch (state_source_.check(writer, now)) {
    case sdk::StateSource::Verdict::Foreign:
      if (state_source_.new_foreign_writer()) push_writer_note(false);
      return;
    case sdk::StateSource::Verdict::NewSource:
      if (state_source_.previous_source() != 0) push_writer_note(true);
      break;
    case sdk::StateSource::Verdict::Accept: break;
  }
  offer(s);
}

void Intake::offer(const helix_PilotControls& s) {
  if (s.vehicle_id != vehicle_id_) {
    ++other_vehicles_;
    return;
  }
  AnySample a{Topic::PilotControls, {}};
  a.pilot_controls = s;
  push(a, controls_.observe(s.sample, s.source_id));
}

void Intake::note(Topic topic, const LivelinessNote& note) {
  const int lost = std::max(note.lost, 0), died = std::clamp(note.stalled, 0, lost);
  writers_died_ += static_cast<std::uint64_t>(died);
  writers_left_ += static_cast<std::uint64_t>(lost - died);
  RingEntry e;
  e.kind = RingEntry::Kind::Liveliness;
  e.liveliness = note;
  e.sample.topic = topic;
  if (!ring_.push(e)) dropped_.fetch_add(1, std::memory_order_relaxed);
}

void Intake::offer(const helix_SimStatus& s) {
  if (s.vehicle_id != vehicle_id_) {
    ++other_vehicles_;
    return;
  }
  ++status_samples_;
  AnySample a{Topic::SimStatus, {}};
  a.sim_status = s;
  push(a, SequenceEvent{});
}

Sink::Sink(const std::string& run_dir, const std::vector<FileSpec>& specs, std::chrono::nanoseconds flush_interval,
           std::FILE* report, bool header)
    : flush_interval_(flush_interval), last_flush_(std::chrono::steady_clock::now()), report_(report) {
  for (const FileSpec& spec : specs) {
    // Column names and units beside the data (the CSV itself has no header: see csv.hpp).
    std::ofstream columns(run_dir + "/" + spec.name + ".columns");
    columns << describe_columns(spec.topic, spec.columns);
    if (!columns) throw std::runtime_error(run_dir + "/" + spec.name + ".columns: cannot write");
    outputs_.push_back({spec, std::make_unique<RowFile>(run_dir + "/" + spec.name), ""});
    if (header && !(outputs_.back().file->append_text(header_line(spec.topic, spec.columns)) && outputs_.back().file->flush()))
      throw std::runtime_error(run_dir + "/" + spec.name + ": " + outputs_.back().file->error());
  }
}

namespace {
const char* counter_name(Topic topic) { return topic == Topic::VehicleState ? "frames" : "PilotControls samples"; }
}  // namespace

void Sink::end_duplicate_run(Topic topic) {
  DuplicateRun& run = dup_[static_cast<std::size_t>(topic)];
  if (run.count == 0) return;
  std::fprintf(report_, "logger_node: duplicate: %s %llu received %llu more time%s (not written)\n",
               counter_name(topic), static_cast<unsigned long long>(run.counter),
               static_cast<unsigned long long>(run.count), run.count == 1 ? "" : "s");
  ++events_;
  run.count = 0;
}

void Sink::end_duplicate_runs() {
  for (Topic t : {Topic::VehicleState, Topic::PilotControls, Topic::SimStatus}) end_duplicate_run(t);
}

void Sink::report(const RingEntry& entry) {
  if (entry.kind == RingEntry::Kind::StateWriter) {
    end_duplicate_runs();
    std::fprintf(report_, entry.liveliness.alive == 0
                              ? "logger_node: a second VehicleState writer publishes this vehicle: its samples are not "
                                "logged (the first writer is kept; counted in the summary)\n"
                              : "logger_node: VehicleState now from another writer (the previous one was silent for 1 s)\n");
    ++events_;
    return;
  }
  // Liveliness: "VehicleState writer died or stalled: 0 alive, 1 not alive" when a writer's lease ran out
  // (it stopped asserting liveliness: killed, or hung), "... writer left: 0 alive, 0 not alive" when it was
  // deleted (a process that ended normally), "... writer joined" when one appears. A not-alive writer that
  // is forgotten later (neither lost nor regained) was reported when it died: nothing is said again.
  if (entry.kind == RingEntry::Kind::Liveliness) {
    const LivelinessNote& n = entry.liveliness;
    if (n.lost == 0 && n.regained == 0) return;
    const char* what = n.lost == 0 ? "joined" : (n.stalled > 0 ? "died or stalled" : "left");
    std::fprintf(report_, "logger_node: %s writer %s: %d alive, %d not alive\n",
                 std::string(topic_name(entry.sample.topic)).c_str(), what, n.alive, n.not_alive);
    ++events_;
    return;
  }
  // Duplicates of one counter accumulate into their topic's run, reported when something else of that topic
  // (or any other event) arrives.
  if (entry.event.kind == SequenceEvent::Kind::Duplicate) {
    DuplicateRun& run = dup_[static_cast<std::size_t>(entry.sample.topic)];
    if (run.count > 0 && run.counter == entry.event.first) {
      ++run.count;
      return;
    }
    end_duplicate_run(entry.sample.topic);
    run = {1, entry.event.first};
    return;
  }
  end_duplicate_runs();
  std::fprintf(report_, "logger_node: %s\n", describe(entry.event, counter_name(entry.sample.topic)).c_str());
  ++events_;
}

std::size_t Sink::drain(Ring& ring) {
  std::size_t popped = 0;
  RingEntry entry;
  while (ring.pop(entry)) {
    ++popped;
    if (entry.kind != RingEntry::Kind::Sample) {
      report(entry);
      continue;
    }
    end_duplicate_run(entry.sample.topic);
    // One row per sample in every file of the sample's topic.
    for (Output& out : outputs_) {
      if (out.spec.topic != entry.sample.topic) continue;
      out.file->append(out.spec.topic, entry.sample.data(), out.spec.columns);
    }
  }
  if (std::chrono::steady_clock::now() - last_flush_ >= flush_interval_) flush_all();
  watch_errors();
  return popped;
}

void Sink::flush_all() {
  for (Output& out : outputs_)
    if (out.file->pending()) out.file->flush();
  last_flush_ = std::chrono::steady_clock::now();
}

namespace {
// While a file fails, how often the rows lost so far are said again.
constexpr auto kStillFailing = std::chrono::seconds(5);
}  // namespace

void Sink::watch_errors() {
  const auto now = std::chrono::steady_clock::now();
  for (Output& out : outputs_) {
    const RowFile& f = *out.file;
    if (f.failing() && out.first_error.empty()) out.first_error = f.error();
    if (f.failing() && !out.failing) {
      std::fprintf(report_, "logger_node: %s: write error: %s: rows are kept in memory while they fit, then counted "
                   "as lost; the file ends on a whole row\n", out.spec.name.c_str(), f.error().c_str());
      out.last_said = now;
    } else if (f.failing() && now - out.last_said >= kStillFailing && f.rows_lost() != out.lost_reported) {
      std::fprintf(report_, "logger_node: %s: still failing (%s): %lld rows lost so far\n", out.spec.name.c_str(),
                   f.error().c_str(), f.rows_lost());
      out.last_said = now;
      out.lost_reported = f.rows_lost();
    } else if (!f.failing() && out.failing) {
      std::fprintf(report_, "logger_node: %s: writing again (%lld rows lost so far)\n", out.spec.name.c_str(), f.rows_lost());
    }
    if (f.failing() != out.failing) ++events_;
    out.failing = f.failing();
  }
  publish_health();
}

void Sink::publish_health() {
  Health h;
  for (const Output& out : outputs_) {
    const RowFile& f = *out.file;
    h.rows_written += static_cast<std::uint64_t>(f.rows());
    h.rows_lost += static_cast<std::uint64_t>(f.rows_lost());
    h.write_errors += static_cast<std::uint64_t>(f.write_errors());
    if (f.failing()) h.failing = true;
    if (!f.error().empty() && (f.failing() || h.last_error.empty())) h.last_error = out.spec.name + ": " + f.error();
  }
  std::lock_guard<std::mutex> lock(health_mutex_);
  health_ = std::move(h);
}

Sink::Health Sink::health() const {
  std::lock_guard<std::mutex> lock(health_mutex_);
  return health_;
}

void Sink::finish() {
  end_duplicate_runs();
  for (Output& out : outputs_) out.file->close_out();
  watch_errors();
}

std::vector<Sink::FileStats> Sink::stats() const {
  std::vector<FileStats> s;
  for (const Output& out : outputs_)
    s.push_back({out.spec.name, out.file->rows(), out.file->rows_lost(), out.file->write_errors(), out.first_error});
  return s;
}

}  // namespace helix::logger
