#include "commands.hpp"

#include "helix/analysis/simulate.hpp"
#include "helix/analysis/step_stability.hpp"

#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <utility>

namespace helix::node {

namespace {
void print_trim(const analysis::TrimResult& r, const TrimRequest& request) {
  std::printf("fdm_node: %s %u %s after %d iterations (residual %.2e): collective %.4f lateral %.4f longitudinal %.4f "
              "pedal %.4f theta %.2f deg phi %.2f deg power %.0f kW\n",
              request.on_ground ? "ground start" : "trim", request.request_id, r.converged ? "converged" : "FAILED", r.iterations, r.residual_norm, r.u.pilot.collective,
              r.u.pilot.lateral_cyclic, r.u.pilot.longitudinal_cyclic, r.u.pilot.pedal, r.theta_rad * 180.0 / M_PI,
              r.phi_rad * 180.0 / M_PI, r.outputs.power_W / 1000.0);
  if (!r.converged) std::printf("fdm_node:   %s\n", r.message.c_str());
  std::fflush(stdout);
}
}  // namespace

TrimOutcome compute_trim(const model::Model& model, const TrimSite& site, const TrimRequest& request,
                         double integration_step_s, const analysis::TrimResult* warm) {
  TrimOutcome out;
  out.request = request;
  analysis::TrimOptions options;
  options.env = site.env;
  out.result = request.on_ground ? analysis::ground_trim(model, site.pad, options)
                                 : analysis::trim(model, request.condition, options, warm);
  print_trim(out.result, request);
  if (!out.result.converged) return out;
  if (std::string below = analysis::start_below_terrain(model, out.result, site.env); !below.empty()) {
    out.result.converged = false;
    out.result.message = std::move(below);
    return out;
  }
  try {
    const analysis::StepCheck step = analysis::check_integration_step(model, out.result, integration_step_s, site.env);
    out.step_ok = step.ok;
    std::printf("fdm_node: %s\n", step.message.c_str());
    std::fflush(stdout);
    if (!step.ok) out.result.message = "--integration-step: " + step.message;
  } catch (const std::exception& e) {
    out.step_ok = false;
    out.result.message = std::string("RK4 step check failed: ") + e.what();
  }
  if (!out.step_ok) out.result.converged = false;
  return out;
}

TrimWorker::TrimWorker(const model::Model& model, const TrimSite& site, double integration_step_s,
                       const analysis::TrimResult& start)
    : model_(model), site_(site), step_s_(integration_step_s), warm_(start), thread_([this] { run(); }) {}

TrimWorker::~TrimWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

bool TrimWorker::submit(const TrimRequest& request, bool& accepted) noexcept {
  std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
  accepted = lock.owns_lock();
  if (!accepted) return false;
  const bool coalesced = pending_;
  request_ = request;
  pending_ = true;
  busy_.store(true, std::memory_order_relaxed);
  lock.unlock();
  wake_.notify_one();
  return coalesced;
}

bool TrimWorker::take_result(TrimOutcome& out) noexcept {
  std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock() || !ready_) return false;
  std::swap(out, outcome_);  // the caller's old buffers are freed by the worker, not in the frame
  ready_ = false;
  busy_.store(pending_ || computing_, std::memory_order_relaxed);
  return true;
}

// Worker: waits for a request, keeps the start interval, trims outside the lock, publishes the outcome.
void TrimWorker::run() {
  auto last_start = std::chrono::steady_clock::now() - kMinTrimInterval;
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return stop_ || pending_; });
    if (stop_) return;
    // Rate limit: newer requests that arrive meanwhile replace this one.
    const auto earliest = last_start + kMinTrimInterval;
    if (std::chrono::steady_clock::now() < earliest) {
      wake_.wait_until(lock, earliest, [this] { return stop_; });
      if (stop_) return;
    }
    const TrimRequest request = request_;
    pending_ = false;
    computing_ = true;
    last_start = std::chrono::steady_clock::now();
    lock.unlock();
    TrimOutcome done;
    try {
      done = compute_trim(model_, site_, request, step_s_, warm_.converged ? &warm_ : nullptr);
    } catch (const std::exception& e) {  // answered as a failed trim; the node goes on
      done.request = request;
      done.result.converged = false;
      done.result.message = std::string("trim failed: ") + e.what();
    }
    if (done.result.converged) warm_ = done.result;
    lock.lock();
    if (stop_) return;
    // An outcome not yet taken by the frame loop is replaced by the newer one (it was superseded).
    outcome_ = std::move(done);
    ready_ = true;
    computing_ = false;
  }
}

}  // namespace helix::node
