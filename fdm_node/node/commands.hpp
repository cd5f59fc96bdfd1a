// Commands between frames without stalling them. A re-trim (Newton over the whole model, tens of
// milliseconds) runs on a worker thread beside the frame loop: the loop hands the newest request over, goes
// on with its frames, and applies the result at a frame boundary. Requests that arrive while one waits
// replace it (coalesced, counted), and trims start at most once per kMinTrimInterval (rate-limited), so a
// flood of TrimCommands costs the loop a take and a copy per frame. No DDS here.
#pragma once

#include "helix/analysis/ground_start.hpp"
#include "helix/analysis/trim.hpp"
#include "helix/model/model.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>

namespace helix::node {

// One trim request: where, which request, what to do after it. on_ground: stand the aircraft on its gear at
// the pad instead (analysis/ground_start.hpp; the condition is not used).
struct TrimRequest {
  analysis::FlightCondition condition;
  unsigned request_id = 0;
  bool advance_after = false;
  bool on_ground = false;
};

// Where trims are computed: the terrain and the pad of a ground start.
struct TrimSite {
  model::Environment env;
  analysis::GroundPad pad;
};

// A finished trim: the result (converged false with a message when refused) and its request.
struct TrimOutcome {
  TrimRequest request;
  analysis::TrimResult result;
  bool step_ok = true;  // false: converged, but the RK4 step is unstable about it
};

// Trim at the request's condition (or on the gear at the pad), warm-started from `warm` (may be null); a
// trim that puts the aircraft into the terrain is refused; then the RK4 step check about it
// (analysis/step_stability.hpp: a too-large step drifts to a wrong state without any non-finite value).
TrimOutcome compute_trim(const model::Model& model, const TrimSite& site, const TrimRequest& request,
                         double integration_step_s, const analysis::TrimResult* warm);

class TrimWorker {
 public:
  // Least time between the starts of two trims: a flood of requests uses at most trim time / interval of
  // the worker's core.
  static constexpr std::chrono::milliseconds kMinTrimInterval{100};

  TrimWorker(const model::Model& model, const TrimSite& site, double integration_step_s,
             const analysis::TrimResult& start);
  ~TrimWorker();
  TrimWorker(const TrimWorker&) = delete;
  TrimWorker& operator=(const TrimWorker&) = delete;

  // Frame thread, never blocks: hands `request` over. A request still waiting is replaced (returns true:
  // one was coalesced). When the worker holds its lock just then, `accepted` is false and the caller keeps
  // the request for its next frame.
  bool submit(const TrimRequest& request, bool& accepted) noexcept;
  // Frame thread, never blocks: moves a finished outcome into `out` (the previous contents of `out` go back
  // to the worker, which frees them). False when none is ready (or the lock was busy).
  bool take_result(TrimOutcome& out) noexcept;
  // A trim is waiting or being computed.
  bool busy() const noexcept { return busy_.load(std::memory_order_relaxed); }

 private:
  void run();

  const model::Model& model_;
  const TrimSite site_;
  const double step_s_;
  analysis::TrimResult warm_;  // the last converged trim (worker thread only)
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  bool pending_ = false;
  TrimRequest request_;
  bool computing_ = false;
  bool ready_ = false;
  TrimOutcome outcome_;
  std::atomic<bool> busy_{false};
  std::thread thread_;  // last: started once everything above exists
};

// Says a line at most once per interval; the lines not said are counted and mentioned with the next one.
class LineLimiter {
 public:
  explicit LineLimiter(std::chrono::milliseconds interval) noexcept : interval_ns_(interval.count() * 1'000'000) {}
  // True when a line may be printed now; `suppressed` is how many were not since the last one.
  bool allow(std::int64_t now_ns, std::uint64_t& suppressed) noexcept {
    if (said_ && now_ns - last_ns_ < interval_ns_) {
      ++suppressed_;
      return false;
    }
    said_ = true;
    last_ns_ = now_ns;
    suppressed = suppressed_;
    suppressed_ = 0;
    return true;
  }

 private:
  std::int64_t interval_ns_;
  std::int64_t last_ns_ = 0;
  bool said_ = false;
  std::uint64_t suppressed_ = 0;
};

}  // namespace helix::node
