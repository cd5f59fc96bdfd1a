// The logger's two halves without DDS: Intake (on the DDS-reading thread: vehicle filter, counters, push into
// the ring, never blocks) and Sink (on the writer thread: ring -> whole CSV rows -> files, event reports).
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "helix/logger/csv.hpp"
#include "helix/logger/ring.hpp"
#include "helix/logger/sequence.hpp"
#include "helix/logger/spec.hpp"
#include "helix/sdk/state_source.hpp"

namespace helix::logger {

// A change of the writers' liveliness on a stream topic (a dead or stalled FDM or pilot is noticed).
struct LivelinessNote {
  int alive = 0;         // writers alive now
  int not_alive = 0;     // writers known but not alive now
  int lost = 0;          // writers that stopped being alive since the last note
  int regained = 0;      // writers that became alive since the last note
  int stalled = 0;       // writers that became not alive (lease ran out: killed or hung); of the lost ones,
                         // at most this many died, the others were deleted
};

// One ring slot: a sample, a sequence event or a liveliness note to report (notes travel in order with
// the samples; for events and notes, sample.topic names the topic).
struct RingEntry {
  // StateWriter: a second VehicleState writer of the vehicle appeared (liveliness.alive = 0) or the source
  // changed to a new writer (liveliness.alive = 1); see sdk/state_source.hpp.
  enum class Kind { Sample, Sequence, Liveliness, StateWriter };
  Kind kind = Kind::Sample;
  SequenceEvent event;
  LivelinessNote liveliness;
  AnySample sample;
};

using Ring = SpscRing<RingEntry>;

// Producer side. offer() filters on vehicle id, classifies the counter and pushes; a full ring drops the
// sample and counts it (dropped()), never waits.
class Intake {
 public:
  Intake(Ring& ring, std::int32_t vehicle_id) : ring_(ring), vehicle_id_(vehicle_id) {}
  void offer(const helix_VehicleState& s);
  // With the sample's writer: only the vehicle's one VehicleState writer is logged (state_source.hpp).
  void offer(const helix_VehicleState& s, dds_instance_handle_t writer, std::chrono::steady_clock::time_point now);
  void offer(const helix_PilotControls& s);
  void offer(const helix_SimStatus& s);
  // A liveliness change of `topic`'s writers (from the reader's liveliness-changed status).
  void note(Topic topic, const LivelinessNote& note);

  std::uint64_t dropped() const { return dropped_.load(std::memory_order_relaxed); }
  std::uint64_t other_vehicles() const { return other_vehicles_; }
  const SequenceTotals& frames() const { return frames_.totals(); }
  const SequenceTotals& controls() const { return controls_.totals(); }
  std::uint64_t status_samples() const { return status_samples_; }
  std::uint64_t writers_died() const { return writers_died_; }  // lease ran out (killed or hung)
  std::uint64_t writers_left() const { return writers_left_; }  // deleted (the process ended normally)
  std::uint64_t foreign_states() const { return state_source_.foreign_samples(); }

 private:
  void push(const AnySample& sample, const SequenceEvent& event);
  void push_writer_note(bool new_source);

  Ring& ring_;
  std::int32_t vehicle_id_;
  SequenceTracker frames_;
  SequenceTracker controls_;
  std::uint64_t status_samples_ = 0;
  std::uint64_t other_vehicles_ = 0;
  std::uint64_t writers_died_ = 0;
  std::uint64_t writers_left_ = 0;
  sdk::StateSource state_source_;
  std::atomic<std::uint64_t> dropped_{0};
};

// Consumer side: owns the files of a run directory.
class Sink {
 public:
  // Creates every spec's file in `run_dir` (and <file>.columns). `flush_interval`: the longest time a row
  // stays in memory. `report`: where event lines go (stderr in the node). `header`: a '#' names-and-units
  // first line in each CSV (off by default: kst2's defaults plot it as zeros).
  Sink(const std::string& run_dir, const std::vector<FileSpec>& specs, std::chrono::nanoseconds flush_interval,
       std::FILE* report, bool header = false);

  // Pops everything in the ring, writes rows, reports events, flushes when the interval has passed.
  // Returns the number of entries popped.
  std::size_t drain(Ring& ring);
  // Writes every pending row now.
  void flush_all();
  // At the end: reports a run of duplicates still open, writes every pending row.
  void finish();

  struct FileStats {
    std::string name;
    long long rows;          // whole rows on disk
    long long rows_lost;     // received but not written
    long long write_errors;  // failed write(2) calls
    std::string error;       // first write error ("" if none)
  };
  std::vector<FileStats> stats() const;
  std::uint64_t events_reported() const { return events_; }

  // Totals over every file, readable from another thread while the sink runs (the node's LoggerStatus).
  struct Health {
    std::uint64_t rows_written = 0, rows_lost = 0, write_errors = 0;
    bool failing = false;
    std::string last_error;  // "states.csv: No space left on device"
  };
  Health health() const;

 private:
  void report(const RingEntry& entry);
  void end_duplicate_run(Topic topic);
  void end_duplicate_runs();  // every topic's
  // Says at once when a file starts failing or writes again, and every kStillFailing while it fails.
  void watch_errors();
  void publish_health();

  struct Output {
    FileSpec spec;
    std::unique_ptr<RowFile> file;
    std::string first_error;
    bool failing = false;
    long long lost_reported = 0;
    std::chrono::steady_clock::time_point last_said{};
  };
  std::vector<Output> outputs_;
  std::chrono::nanoseconds flush_interval_;
  std::chrono::steady_clock::time_point last_flush_;
  std::FILE* report_;
  std::uint64_t events_ = 0;
  // A run of duplicates of one counter (the FDM resends its frame every period while it holds) is reported
  // once, when it ends: "duplicate: frames 1201 received 57 more times (not written)". One run per topic, so
  // that a replay holding both its VehicleState and its PilotControls gives one line each, not one per sample.
  struct DuplicateRun {
    std::uint64_t count = 0;  // 0: no run open
    std::uint64_t counter = 0;
  };
  std::array<DuplicateRun, 3> dup_{};  // indexed by Topic
  mutable std::mutex health_mutex_;
  Health health_;
};

}  // namespace helix::logger
