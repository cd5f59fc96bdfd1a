// Output files written whole or not at all (output_file.hpp).
#include "helix/common/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace helix::io {
namespace {

namespace fs = std::filesystem;

// The system's reason for the last failure ("No space left on device"), or `fallback` when errno is 0.
std::string reason(int error_number, const char* fallback) {
  return error_number != 0 ? std::string(std::strerror(error_number)) : std::string(fallback);
}

// A staging name unique within this process and among processes.
std::string unique_suffix() {
  static std::atomic<unsigned> counter{0};
  return std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

// Copies the file `from` into the existing device or FIFO `to`, checking every write, the flush and the
// close; "" or the reason.
std::string copy_into(const std::string& from, const std::string& to) {
  std::FILE* in = std::fopen(from.c_str(), "rb");
  if (in == nullptr) return "cannot reread the staged output: " + reason(errno, "open failed");
  std::FILE* out = std::fopen(to.c_str(), "wb");
  if (out == nullptr) {
    const int e = errno;
    std::fclose(in);
    return reason(e, "open failed");
  }
  std::string failure;
  char buffer[1 << 16];
  for (std::size_t n; failure.empty() && (n = std::fread(buffer, 1, sizeof buffer, in)) > 0;) {
    errno = 0;
    if (std::fwrite(buffer, 1, n, out) != n) failure = reason(errno, "write failed");
  }
  if (failure.empty() && std::ferror(in)) failure = "cannot reread the staged output";
  errno = 0;
  if (std::fflush(out) != 0 && failure.empty()) failure = reason(errno, "write failed");
  errno = 0;
  if (std::fclose(out) != 0 && failure.empty()) failure = reason(errno, "close failed");
  std::fclose(in);
  return failure;
}

}  // namespace

OutputFile::OutputFile(std::string option, std::string path) : option_(std::move(option)), path_(std::move(path)) {
  struct stat st {};
  special_ = ::stat(path_.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode);
}

OutputFile::~OutputFile() {
  if (stream_.is_open()) stream_.close();
  if (!staging_.empty() && !committed_) ::unlink(staging_.c_str());
}

std::string OutputFile::message(const std::string& what) const { return option_ + ": " + path_ + ": " + what; }

std::string OutputFile::check() const {
  if (path_.empty()) return option_ + ": empty file name";
  struct stat st {};
  const fs::path p(path_);
  const std::string dir = p.has_parent_path() ? p.parent_path().string() : std::string(".");
  if (::stat(path_.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) return message("is a directory");
    if (::access(path_.c_str(), W_OK) != 0) return message(reason(errno, "not writable"));
    if (special_) return "";
  } else if (errno != ENOENT) {
    return message(reason(errno, "cannot be examined"));
  }
  // A regular or new file is staged and renamed in its directory.
  struct stat ds {};
  if (::stat(dir.c_str(), &ds) != 0 || !S_ISDIR(ds.st_mode)) return message("directory " + dir + " does not exist");
  if (::access(dir.c_str(), W_OK | X_OK) != 0) return message("directory " + dir + ": " + reason(errno, "not writable"));
  return "";
}

bool OutputFile::open(std::string& error) {
  if (std::string problem = check(); !problem.empty()) {
    error = problem;
    return false;
  }
  const fs::path p(path_);
  const std::string name = p.filename().string();
  staging_ = special_ ? (fs::temp_directory_path() / ("helix-" + unique_suffix() + "-" + name)).string()
                      : (p.parent_path() / ("." + name + ".tmp-" + unique_suffix())).string();
  errno = 0;
  stream_.open(staging_, std::ios::binary | std::ios::trunc);
  if (!stream_) {
    // The staging file is ours, not the user's: the message names the directory it could not be made in.
    const std::string where = fs::path(staging_).parent_path().string();
    error = message("cannot create a file in " + (where.empty() ? std::string(".") : where) +
                    " to write it through: " + reason(errno, "open failed"));
    staging_.clear();
    return false;
  }
  return true;
}

bool OutputFile::open_for_writer(std::string& error) {
  if (!open(error)) return false;
  stream_.close();
  return true;
}

bool OutputFile::commit(std::string& error) {
  if (staging_.empty()) {
    error = message("not opened");
    return false;
  }
  // Every write, the flush and the close of the staging file.
  errno = 0;
  if (stream_.is_open()) {
    stream_.flush();
    const int flush_errno = errno;
    const bool written = static_cast<bool>(stream_);
    stream_.close();
    if (!written || stream_.fail()) {
      error = message("write failed: " + reason(flush_errno, "I/O error") + " (nothing written)");
      return false;
    }
  }
  if (sync_ && !special_) {
    errno = 0;
    const int fd = ::open(staging_.c_str(), O_RDONLY | O_CLOEXEC);
    const bool synced = fd >= 0 && ::fsync(fd) == 0;
    const int sync_errno = errno;
    if (fd >= 0) ::close(fd);
    if (!synced) {
      error = message("write failed: " + reason(sync_errno, "fsync failed") + " (nothing written)");
      return false;
    }
  }
  // Into place: rename beside it, or a checked copy into the device.
  if (special_) {
    if (const std::string failure = copy_into(staging_, path_); !failure.empty()) {
      error = message("write failed: " + failure);
      return false;
    }
    ::unlink(staging_.c_str());
  } else if (std::rename(staging_.c_str(), path_.c_str()) != 0) {
    error = message("cannot replace the file: " + reason(errno, "rename failed") + " (nothing written)");
    return false;
  }
  committed_ = true;
  return true;
}

bool write_whole_file(const std::string& option, const std::string& path, const std::string& content, std::string& error,
                      bool sync) {
  OutputFile file(option, path);
  if (sync) file.sync_on_commit();
  if (!file.open(error)) return false;
  file.stream() << content;
  return file.commit(error);
}

std::string check_output_directory(const std::string& option, const std::string& dir) {
  if (dir.empty()) return option + ": empty directory name";
  // The directory itself, else its nearest existing ancestor (where the missing part will be created).
  const fs::path wanted = fs::path(dir).lexically_normal();
  fs::path p = wanted;
  struct stat st {};
  while (::stat(p.c_str(), &st) != 0) {
    if ((errno != ENOENT && errno != ENOTDIR) || p == "." || p == "/") return option + ": " + dir + ": " + reason(errno, "cannot be examined");
    p = p.has_parent_path() && p.parent_path() != p ? p.parent_path() : fs::path(".");
  }
  const std::string ancestor = p == wanted ? "" : " (" + p.string() + ")";
  if (!S_ISDIR(st.st_mode)) return option + ": " + dir + ": " + (ancestor.empty() ? "" : p.string() + " ") + "is not a directory";
  if (::access(p.c_str(), W_OK | X_OK) != 0) return option + ": " + dir + ancestor + ": " + reason(errno, "not writable");
  return "";
}

}  // namespace helix::io
