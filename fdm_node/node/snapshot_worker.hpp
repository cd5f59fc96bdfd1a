// Snapshot files beside the frame loop: saving and restoring touch the disk, so a worker thread does it. The
// loop hands a job over without blocking (a try-lock; the state is copied into a fixed-size slot, nothing
// is allocated), goes on with its frames and takes the result at a later frame boundary. No DDS here.
#pragma once

#include "snapshot.hpp"

#include <array>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace helix::node {

struct SnapshotJob {
  enum class Kind { Save, Restore };
  Kind kind = Kind::Save;
  unsigned number = 0;  // Restore: which file
  Snapshot snapshot;    // Save: what
};

struct SnapshotResult {
  enum class Kind { Saved, Restored, Failed };
  Kind kind = Kind::Failed;
  SnapshotJob::Kind job = SnapshotJob::Kind::Save;
  unsigned number = 0;
  Snapshot snapshot;             // Restored: the state to apply
  std::array<char, 160> path{};  // the file
  std::array<char, 200> error{};
};

class SnapshotWorker {
 public:
  // dir: where NNN.json go ("" = snapshots refused with a message that says why); a symbolic link on the way
  // (runs/latest) is resolved once, when the directory is first used, so a later session moving it does not
  // redirect this one. Numbers continue after the highest NNN.json already there.
  SnapshotWorker(const model::Model& model, std::string dir, std::string config, int vehicle_id);
  ~SnapshotWorker();
  SnapshotWorker(const SnapshotWorker&) = delete;
  SnapshotWorker& operator=(const SnapshotWorker&) = delete;

  // Frame thread, never blocks: false when the worker is busy or its lock is held (try again next frame).
  bool submit(const SnapshotJob& job) noexcept;
  // Frame thread, never blocks: a finished job's result, false when there is none.
  bool take_result(SnapshotResult& out) noexcept;

 private:
  void run();
  void execute(const SnapshotJob& job, SnapshotResult& result);
  std::string directory(bool create);

  const model::Model& model_;
  std::string dir_;
  std::string resolved_;  // dir_ with its links resolved ("" until first used)
  std::string config_;
  int vehicle_id_;
  unsigned next_number_ = 0;  // 0: not scanned yet
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  bool pending_ = false;
  bool ready_ = false;
  SnapshotJob job_;
  SnapshotResult result_;
  std::thread thread_;  // last: started once everything above exists
};

}  // namespace helix::node
