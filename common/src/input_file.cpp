// Input files read whole (input_file.hpp).
#include "helix/common/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace helix::io {
namespace {

// An open descriptor of a regular file (O_NONBLOCK: opening a FIFO does not wait for a writer), or -1 with
// the reason in `problem`.
int open_regular(const std::string& path, struct stat& st, std::string& problem) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    problem = std::string("cannot open the file: ") + std::strerror(errno);
    return -1;
  }
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    problem = "not a regular file";
    return -1;
  }
  return fd;
}

}  // namespace

std::string read_input_file(const std::string& path, std::string& bytes, std::size_t max_bytes) {
  struct stat st {};
  std::string problem;
  const int fd = open_regular(path, st, problem);
  if (fd < 0) return problem;
  if (static_cast<std::size_t>(st.st_size) > max_bytes) {
    problem = "the file has " + std::to_string(st.st_size) + " bytes, more than the " + std::to_string(max_bytes >> 20) +
              " MiB an input file may have";
  } else {
    bytes.resize(static_cast<std::size_t>(st.st_size));
    std::size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = ::read(fd, bytes.data() + done, bytes.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        problem = n < 0 ? std::string("cannot read the file: ") + std::strerror(errno) : "the file shrank while being read";
        break;
      }
      done += static_cast<std::size_t>(n);
    }
  }
  ::close(fd);
  return problem;
}

std::string check_input_file(const std::string& option, const std::string& path) {
  struct stat st {};
  std::string problem;
  const int fd = open_regular(path, st, problem);
  if (fd < 0) return option + ": " + path + ": " + problem;
  ::close(fd);
  return "";
}

}  // namespace helix::io
