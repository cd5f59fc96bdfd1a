#include "snapshot_worker.hpp"

#include <dirent.h>
#include <sys/stat.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <stdexcept>

namespace helix::node {
namespace {

template <std::size_t N>
void set_text(std::array<char, N>& dst, const std::string& text) {
  std::snprintf(dst.data(), N, "%s", text.c_str());
}

// mkdir -p of `path`; throws with strerror.
void make_directories(const std::string& path) {
  for (std::size_t i = 1; i <= path.size(); ++i) {
    if (i < path.size() && path[i] != '/') continue;
    const std::string part = path.substr(0, i);
    if (::mkdir(part.c_str(), 0755) != 0 && errno != EEXIST)
      throw std::runtime_error(part + ": cannot create: " + std::strerror(errno));
  }
}

// The highest NNN of the NNN.json files in `dir` (0 when none or no directory).
unsigned highest_number(const std::string& dir) {
  unsigned highest = 0;
  DIR* d = ::opendir(dir.c_str());
  if (d == nullptr) return 0;
  while (const dirent* e = ::readdir(d)) {
    unsigned n = 0;
    char tail[8] = {};
    if (std::sscanf(e->d_name, "%u.%7s", &n, tail) == 2 && std::strcmp(tail, "json") == 0 && n > highest) highest = n;
  }
  ::closedir(d);
  return highest;
}

}  // namespace

SnapshotWorker::SnapshotWorker(const model::Model& model, std::string dir, std::string config, int vehicle_id)
    : model_(model), dir_(std::move(dir)), config_(std::move(config)), vehicle_id_(vehicle_id), thread_([this] { run(); }) {}

SnapshotWorker::~SnapshotWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

bool SnapshotWorker::submit(const SnapshotJob& job) noexcept {
  std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock() || pending_ || ready_) return false;
  job_ = job;
  pending_ = true;
  lock.unlock();
  wake_.notify_one();
  return true;
}

bool SnapshotWorker::take_result(SnapshotResult& out) noexcept {
  std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock() || !ready_) return false;
  out = result_;
  ready_ = false;
  return true;
}

// The snapshot directory, its links resolved on first use (runs/latest -> runs/<stamp>).
std::string SnapshotWorker::directory(bool create) {
  if (dir_.empty()) throw std::runtime_error("no snapshot directory (fdm_node --snapshot-dir)");
  if (!resolved_.empty()) return resolved_;
  if (create) make_directories(dir_);
  char real[PATH_MAX];
  if (::realpath(dir_.c_str(), real) == nullptr) throw std::runtime_error(dir_ + ": " + std::strerror(errno));
  resolved_ = real;
  return resolved_;
}

void SnapshotWorker::execute(const SnapshotJob& job, SnapshotResult& r) {
  r.job = job.kind;
  r.path[0] = r.error[0] = '\0';
  try {
    if (job.kind == SnapshotJob::Kind::Save) {
      const std::string dir = directory(true);
      if (next_number_ == 0) next_number_ = highest_number(dir) + 1;
      r.number = next_number_;
      const std::string path = snapshot_path(dir, r.number);
      set_text(r.path, path);
      write_snapshot_file(path, snapshot_json(model_, job.snapshot, config_, vehicle_id_));
      ++next_number_;
      r.kind = SnapshotResult::Kind::Saved;
    } else {
      r.number = job.number;
      const std::string path = snapshot_path(directory(false), job.number);
      set_text(r.path, path);
      r.snapshot = read_snapshot(model_, path);
      r.kind = SnapshotResult::Kind::Restored;
    }
  } catch (const std::exception& e) {
    r.kind = SnapshotResult::Kind::Failed;
    set_text(r.error, e.what());
  }
}

void SnapshotWorker::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return stop_ || pending_; });
    if (stop_) return;
    const SnapshotJob job = job_;
    lock.unlock();
    SnapshotResult result;
    execute(job, result);
    lock.lock();
    result_ = result;
    pending_ = false;
    ready_ = true;
  }
}

}  // namespace helix::node
