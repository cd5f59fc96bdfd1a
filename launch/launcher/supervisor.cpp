// The supervision loop: one thread, poll() over a signalfd and the nodes' pipes, timers for start delays,
// respawns, the duration and the shutdown stages.
#include "supervisor.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/signalfd.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <list>
#include <optional>

#include "output.hpp"
#include "process.hpp"

namespace helix::launch {
namespace {

using Clock = std::chrono::steady_clock;

// Seconds as a steady-clock duration.
Clock::duration seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

// "5 s", "0.5 s".
std::string seconds_text(double s) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g s", s);
  return buffer;
}

// One node's life: not started yet, running, waiting to respawn, or done.
struct NodeState {
  const NodeSpec* spec = nullptr;
  enum class Phase { Pending, Running, RespawnWait, Done } phase = Phase::Pending;
  pid_t pid = -1;
  int starts = 0;
  Clock::time_point respawn_at{};
  int stop_stage = 0;               // 0: not signalled; 1 SIGINT, 2 SIGTERM, 3 SIGKILL sent
  Clock::time_point stage_deadline{};
  bool hurried = false;  // the stage's wait was cut short by a second signal
  bool failed = false;
};

class Supervisor {
 public:
  Supervisor(const LaunchPlan& plan, const SupervisorOptions& options);
  ~Supervisor();
  int run();

 private:
  void start(NodeState& node);
  void on_signal();
  void reap();
  void on_exit(NodeState& node, int status);
  void begin_shutdown(const std::string& reason);
  void advance_shutdown(Clock::time_point now);
  void start_due_nodes(Clock::time_point now);
  int poll_once(Clock::time_point now);
  bool any_alive() const;
  void reap_leftovers();
  void restore_terminal();

  SupervisorOptions options_;
  std::vector<NodeState> nodes_;
  std::list<Stream> streams_;
  int signal_fd_ = -1;
  sigset_t old_mask_{};
  size_t next_start_ = 0;
  Clock::time_point next_start_at_{};
  std::optional<Clock::time_point> end_at_;
  bool shutting_down_ = false;
  bool terminal_given_ = false;
};

Supervisor::Supervisor(const LaunchPlan& plan, const SupervisorOptions& options) : options_(options) {
  for (const auto& spec : plan.nodes) nodes_.push_back(NodeState{&spec});
  // Signals arrive on a file descriptor, so the loop handles them between reads.
  sigset_t mask;
  sigemptyset(&mask);
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGCHLD}) sigaddset(&mask, sig);
  ::sigprocmask(SIG_BLOCK, &mask, &old_mask_);
  // An ignored signal is never queued: a background job's ignored SIGINT and an inherited SIG_IGN for
  // SIGCHLD (which would also auto-reap our children) go back to the default (SIGHUP stays, for nohup).
  for (int sig : {SIGINT, SIGTERM, SIGCHLD}) ::signal(sig, SIG_DFL);
  signal_fd_ = ::signalfd(-1, &mask, SFD_CLOEXEC | SFD_NONBLOCK);
  ::signal(SIGPIPE, SIG_IGN);
  // Orphaned grandchildren are re-parented to us and reaped here: no zombies left behind.
  ::prctl(PR_SET_CHILD_SUBREAPER, 1);
}

Supervisor::~Supervisor() {
  for (auto& stream : streams_) finish(stream);
  restore_terminal();
  if (signal_fd_ >= 0) ::close(signal_fd_);
  ::sigprocmask(SIG_SETMASK, &old_mask_, nullptr);
}

// Takes the terminal back after a console node had it in the foreground.
void Supervisor::restore_terminal() {
  if (!terminal_given_) return;
  auto previous = ::signal(SIGTTOU, SIG_IGN);
  ::tcsetpgrp(0, ::getpgrp());
  ::signal(SIGTTOU, previous);
  terminal_given_ = false;
}

void Supervisor::start(NodeState& node) {
  Spawned child = spawn(*node.spec);
  ++node.starts;
  if (!child.error.empty()) {
    say(node.spec->name + ": cannot start: " + child.error);
    node.failed = true;
    node.phase = NodeState::Phase::Done;
    if (node.spec->required) begin_shutdown("required node " + node.spec->name + " could not start");
    return;
  }
  node.pid = child.pid;
  node.phase = NodeState::Phase::Running;
  node.stop_stage = 0;
  terminal_given_ = terminal_given_ || (node.spec->console && ::isatty(0));
  say("started " + node.spec->name + " (pid " + std::to_string(child.pid) +
      (node.starts > 1 ? ", start " + std::to_string(node.starts) : "") + ")");
  std::string prefix = "[" + node.spec->name + "] ";
  if (child.stdout_fd >= 0) streams_.push_back(Stream{child.stdout_fd, 1, prefix, {}});
  if (child.stderr_fd >= 0) streams_.push_back(Stream{child.stderr_fd, 2, prefix, {}});
}

bool Supervisor::any_alive() const {
  for (const auto& node : nodes_)
    if (node.phase == NodeState::Phase::Running) return true;
  return false;
}

// SIGCHLD: reap; SIGINT/SIGTERM/SIGHUP: shut down, or hurry the shutdown when it is already running.
void Supervisor::on_signal() {
  signalfd_siginfo info;
  while (::read(signal_fd_, &info, sizeof info) == static_cast<ssize_t>(sizeof info)) {
    int sig = static_cast<int>(info.ssi_signo);
    if (sig == SIGCHLD) {
      reap();
    } else if (!shutting_down_) {
      begin_shutdown(signal_name(sig) + " received");
    } else {
      say(signal_name(sig) + " received again: escalating the current stop stage now");
      for (auto& node : nodes_)
        if (node.phase == NodeState::Phase::Running && node.stop_stage > 0) {
          node.stage_deadline = Clock::now();
          node.hurried = true;
        }
    }
  }
  reap();  // a SIGCHLD that coalesced with another signal
}

void Supervisor::reap() {
  int status = 0;
  pid_t pid;
  // Every child, including re-parented grandchildren (which we only reap).
  while ((pid = ::waitpid(-1, &status, WNOHANG)) > 0)
    for (auto& node : nodes_)
      if (node.phase == NodeState::Phase::Running && node.pid == pid) on_exit(node, status);
}

// Whether an exit status is what our stop signal should produce (the signal itself, 0, or 128+signal).
bool clean_stop(int status, int stop_stage) {
  if (stop_stage == 0) return WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (WIFEXITED(status))
    return WEXITSTATUS(status) == 0 || WEXITSTATUS(status) == 128 + SIGINT || WEXITSTATUS(status) == 128 + SIGTERM;
  return WIFSIGNALED(status) && (WTERMSIG(status) == SIGINT || WTERMSIG(status) == SIGTERM);
}

void Supervisor::on_exit(NodeState& node, int status) {
  const NodeSpec& spec = *node.spec;
  // A console node has the terminal: Ctrl-C there reaches it, not us, and is the user's way to stop.
  bool ok = clean_stop(status, node.stop_stage) || (spec.console && clean_stop(status, 1));
  // Whatever is left in its process group is an orphan of a node that is gone.
  ::kill(-node.pid, SIGTERM);
  if (spec.console) restore_terminal();
  node.phase = NodeState::Phase::Done;
  std::string what = spec.name + " (pid " + std::to_string(node.pid) + ") " + describe_status(status);
  if (shutting_down_ || node.stop_stage > 0) {
    node.failed = !ok;
    say(what + (ok ? "" : node.stop_stage == 3 ? ": it had to be killed" : ": failure while stopping"));
    return;
  }
  // Respawn: a bounded number of restarts after a delay.
  if (spec.respawn && node.starts <= spec.respawn_max) {
    node.phase = NodeState::Phase::RespawnWait;
    node.respawn_at = Clock::now() + seconds(spec.respawn_delay_s);
    say(what + "; respawning in " + seconds_text(spec.respawn_delay_s) + " (restart " +
        std::to_string(node.starts) + " of " + std::to_string(spec.respawn_max) + ")");
    return;
  }
  node.failed = !ok;
  if (spec.respawn) what += " and has used its " + std::to_string(spec.respawn_max) + " restarts";
  say(what + (ok ? "" : ": FAILED"));
  if (spec.required) begin_shutdown("required node " + spec.name + " ended");
}

void Supervisor::begin_shutdown(const std::string& reason) {
  if (shutting_down_) return;
  shutting_down_ = true;
  say(reason + ": shutting down in reverse order (SIGINT, then SIGTERM after " +
      seconds_text(options_.stop_timeout_s) + ", then SIGKILL)");
  for (auto& node : nodes_)
    if (node.phase != NodeState::Phase::Running) node.phase = NodeState::Phase::Done;
}

// Stops the last running node first; the next one only once it is gone.
void Supervisor::advance_shutdown(Clock::time_point now) {
  static const int kStageSignal[] = {0, SIGINT, SIGTERM, SIGKILL};
  for (auto it = nodes_.rbegin(); it != nodes_.rend(); ++it) {
    NodeState& node = *it;
    if (node.phase != NodeState::Phase::Running) continue;
    if (node.stop_stage > 0 && (now < node.stage_deadline || node.stop_stage == 3)) return;
    // Next stage: SIGINT first, then SIGTERM and SIGKILL when the previous one timed out.
    if (node.stop_stage > 0)
      say(node.spec->name + " still running " +
          (node.hurried ? std::string("after ") : seconds_text(options_.stop_timeout_s) + " after ") +
          signal_name(kStageSignal[node.stop_stage]) + (node.hurried ? " (the wait cut short)" : "") + ": sending " +
          signal_name(kStageSignal[node.stop_stage + 1]));
    else
      say("stopping " + node.spec->name + " (SIGINT to process group " + std::to_string(node.pid) + ")");
    node.hurried = false;
    ++node.stop_stage;
    ::kill(-node.pid, kStageSignal[node.stop_stage]);
    node.stage_deadline = now + seconds(options_.stop_timeout_s);
    return;
  }
}

// Pending nodes in file order (each start_delay after the previous start), due respawns, the duration.
void Supervisor::start_due_nodes(Clock::time_point now) {
  if (shutting_down_) return;
  while (next_start_ < nodes_.size() && now >= next_start_at_) {
    start(nodes_[next_start_++]);
    if (shutting_down_) return;
    if (next_start_ < nodes_.size()) next_start_at_ = Clock::now() + seconds(nodes_[next_start_].spec->start_delay_s);
  }
  for (auto& node : nodes_)
    if (node.phase == NodeState::Phase::RespawnWait && now >= node.respawn_at) start(node);
  if (end_at_ && now >= *end_at_) begin_shutdown("duration " + seconds_text(options_.duration_s) + " reached");
}

// Waits for output, a signal or the next timer; returns poll's result.
int Supervisor::poll_once(Clock::time_point now) {
  Clock::time_point wake = now + std::chrono::seconds(1);
  auto earlier = [&](Clock::time_point t) { wake = std::min(wake, t); };
  if (!shutting_down_ && next_start_ < nodes_.size()) earlier(next_start_at_);
  if (end_at_ && !shutting_down_) earlier(*end_at_);
  for (const auto& node : nodes_) {
    if (node.phase == NodeState::Phase::RespawnWait) earlier(node.respawn_at);
    if (node.phase == NodeState::Phase::Running && node.stop_stage > 0) earlier(node.stage_deadline);
  }
  if (shutting_down_) earlier(now);  // a node may be due its first stop signal
  std::vector<pollfd> fds{{signal_fd_, POLLIN, 0}};
  for (const auto& stream : streams_) fds.push_back({stream.fd, POLLIN, 0});
  auto wait = std::chrono::duration_cast<std::chrono::milliseconds>(wake - now).count();
  int rc = ::poll(fds.data(), fds.size(), static_cast<int>(std::max<long long>(0, wait + 1)));
  if (rc <= 0) return rc;
  // Output first (a node's last words come before the news of its exit), then signals.
  size_t i = 1;
  for (auto it = streams_.begin(); it != streams_.end(); ++i) {
    if (fds[i].revents != 0 && !pump(*it)) it = streams_.erase(it);
    else ++it;
  }
  if (fds[0].revents != 0) on_signal();
  return rc;
}

int Supervisor::run() {
  Clock::time_point begin = Clock::now();
  if (options_.duration_s > 0.0) end_at_ = begin + seconds(options_.duration_s);
  if (!nodes_.empty()) next_start_at_ = begin + seconds(nodes_[0].spec->start_delay_s);
  if (nodes_.empty()) say("the launch file starts no node");
  // The loop ends once every node is done (after a shutdown or because none is left).
  for (;;) {
    Clock::time_point now = Clock::now();
    start_due_nodes(now);
    if (shutting_down_) advance_shutdown(Clock::now());
    bool waiting = next_start_ < nodes_.size();
    for (const auto& node : nodes_) waiting = waiting || node.phase == NodeState::Phase::RespawnWait;
    if (!any_alive() && (shutting_down_ || !waiting)) break;
    poll_once(Clock::now());
  }
  // Drain what the pipes still hold (a grandchild may keep one open: read what is there and close).
  for (auto& stream : streams_) {
    while (pump(stream) && stream.fd >= 0) {
      pollfd fd{stream.fd, POLLIN, 0};
      if (::poll(&fd, 1, 0) <= 0) break;
    }
    finish(stream);
  }
  streams_.clear();
  reap_leftovers();
  int failed = 0;
  for (const auto& node : nodes_) failed += node.failed ? 1 : 0;
  say(failed == 0 ? "all nodes ended cleanly" : std::to_string(failed) + " node(s) failed: exit code 1");
  return failed == 0 ? 0 : 1;
}

// Waits for the nodes' own children (re-parented to us, the subreaper) to end; SIGKILLs the nodes' process
// groups when they outlive the stop timeout.
void Supervisor::reap_leftovers() {
  auto give_up = Clock::now() + seconds(options_.stop_timeout_s);
  bool killed = false;
  for (;;) {
    pid_t pid = ::waitpid(-1, nullptr, WNOHANG);
    if (pid < 0) return;  // ECHILD: nothing left
    if (pid > 0) continue;
    if (Clock::now() >= give_up) {
      if (killed) {
        say("warning: a process outside the nodes' process groups is still running; leaving it");
        return;
      }
      say("processes left in the nodes' process groups after " + seconds_text(options_.stop_timeout_s) + ": SIGKILL");
      for (const auto& node : nodes_)
        if (node.pid > 0) ::kill(-node.pid, SIGKILL);
      killed = true;
      give_up = Clock::now() + std::chrono::seconds(1);
    }
    ::usleep(10000);
  }
}

}  // namespace

int run_plan(const LaunchPlan& plan, const SupervisorOptions& options) {
  Supervisor supervisor(plan, options);
  return supervisor.run();
}

}  // namespace helix::launch
