#include "realtime.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>

namespace helix::node {
namespace {

// Warnings as one line: "a; b".
void add_warning(std::string& warnings, const std::string& text) { warnings.append(warnings.empty() ? "" : "; ").append(text); }

}  // namespace

RealtimeOutcome apply_realtime(const RealtimeRequest& request) {
  RealtimeOutcome out;
  // CPU affinity of the calling thread.
  if (request.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(request.cpu, &set);
    const int rc = pthread_setaffinity_np(pthread_self(), sizeof(set), &set);
    if (rc == 0) {
      out.affinity = true;
    } else {
      add_warning(out.warnings, "cannot pin to CPU " + std::to_string(request.cpu) + ": " + std::strerror(rc));
    }
  }
  // Lock current and future pages so that the loop never page-faults.
  if (request.lock_memory) {
    if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
      out.locked = true;
    } else {
      add_warning(out.warnings, std::string("mlockall failed: ") + std::strerror(errno) +
                                    " (needs root or CAP_IPC_LOCK / a memlock limit)");
    }
  }
  // SCHED_FIFO at the requested priority.
  if (request.fifo) {
    sched_param param{};
    param.sched_priority = request.priority;
    const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
    if (rc == 0) {
      out.fifo = true;
    } else {
      add_warning(out.warnings, "SCHED_FIFO priority " + std::to_string(request.priority) + " refused: " +
                                    std::strerror(rc) + " (needs root or CAP_SYS_NICE); running with the normal scheduler");
    }
  }
  return out;
}

}  // namespace helix::node
