// Runs one of the built programs through the shell, with a time limit (a hang is exit 124), and returns
// its exit code and its standard error (and output).
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace helix::inputs_testing {

struct ProgramRun {
  int exit_code = -1;  // 124: killed by the time limit; 128 + n: killed by signal n
  std::string out;     // stderr and stdout (unless `args` redirects stdout)
};

inline std::string source(const std::string& relative) { return std::string(HELIX_SOURCE_DIR) + "/" + relative; }

// `program` from the build's bin directory with `args` (shell words), at most `seconds`.
inline ProgramRun run(const std::string& program, const std::string& args, int seconds = 30) {
  // stderr to the pipe first, so that a redirection of stdout in `args` (">/dev/full") leaves it there.
  const std::string cmd = "timeout -s KILL " + std::to_string(seconds) + " " + std::string(HELIX_BIN_DIR) + "/" +
                          program + " 2>&1 " + args;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return {};
  ProgramRun r;
  std::array<char, 4096> buffer{};
  for (std::size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) r.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  if (r.exit_code == 128 + 9 || r.exit_code == 137) r.exit_code = 124;
  return r;
}

// The number of lines of `text`.
inline int lines(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

}  // namespace helix::inputs_testing
