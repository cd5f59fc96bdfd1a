// A child process for the node session tests: posix_spawn with this environment, stdout+stderr captured
// through a pipe by a reader thread, signals, reaping (SIGKILL in the destructor).
#pragma once

#include <sys/types.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace helix::node_test {

class ChildProcess {
 public:
  explicit ChildProcess(const std::vector<std::string>& argv);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  void signal(int sig);
  // Exit code, 128+signal when killed, -1 on timeout. After an exit, output() holds all the child wrote.
  int wait_exit(std::chrono::milliseconds timeout);
  // True once the captured output contains `text` (polls until the timeout).
  bool wait_output(const std::string& text, std::chrono::milliseconds timeout);
  std::string output();
  pid_t pid() const { return pid_; }

 private:
  pid_t pid_ = -1;
  int fd_ = -1;
  bool reaped_ = false;
  int status_ = 0;
  std::mutex mutex_;
  std::string output_;
  std::atomic<bool> output_complete_{false};  // the reader saw end of file
  std::thread reader_;
};

}  // namespace helix::node_test
