// Row formatting and whole-row file writes (csv.hpp).
#include "helix/logger/csv.hpp"

#include "helix/common/csv_columns.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <stdexcept>

namespace helix::logger {
namespace {

// Writes `value` in shortest round-trip form at `p`; returns the end.
char* put_number(char* p, double value) {
  return std::to_chars(p, p + 32, value).ptr;
}

}  // namespace

std::size_t format_row(char* out, Topic topic, const void* sample, const std::vector<const Field*>& columns) {
  char* p = put_number(out, time_field(topic).get(sample));
  for (const Field* f : columns) {
    *p++ = ',';
    *p++ = ' ';
    p = put_number(p, f->get(sample));
  }
  *p++ = '\n';
  return static_cast<std::size_t>(p - out);
}

namespace {

// "name [unit]" of the time field and of every column.
std::vector<std::string> column_names(Topic topic, const std::vector<const Field*>& columns) {
  const Field& t = time_field(topic);
  std::vector<std::string> out{std::string(t.name) + " [" + std::string(t.unit) + "]"};
  for (const Field* f : columns) out.push_back(std::string(f->name) + " [" + std::string(f->unit) + "]");
  return out;
}

}  // namespace

std::string header_line(Topic topic, const std::vector<const Field*>& columns) {
  return csv::csv_header_line(column_names(topic, columns));
}

std::string describe_columns(Topic topic, const std::vector<const Field*>& columns) {
  return csv::csv_columns_text(column_names(topic, columns));
}

RowFile::RowFile(const std::string& path, std::size_t buffer_bytes)
    : buffer_(std::max(buffer_bytes, 2 * kMaxRowChars)) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(path + ": " + std::strerror(errno));
}

RowFile::~RowFile() {
  flush();
  if (fd_ >= 0) ::close(fd_);
}

bool RowFile::append(Topic topic, const void* sample, const std::vector<const Field*>& columns) {
  if (buffer_.size() - used_ < kMaxRowChars && !flush()) return false;
  used_ += format_row(buffer_.data() + used_, topic, sample, columns);
  ++rows_;
  return true;
}

bool RowFile::append_text(const std::string& line) {
  if (buffer_.size() - used_ < line.size() && !flush()) return false;
  if (buffer_.size() - used_ < line.size()) return false;
  std::memcpy(buffer_.data() + used_, line.data(), line.size());
  used_ += line.size();
  return true;
}

bool RowFile::flush() {
  // One write(2) per buffer of whole rows; a short write (disk full, signal) is resumed.
  std::size_t done = 0;
  while (done < used_) {
    const ssize_t n = ::write(fd_, buffer_.data() + done, used_ - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      error_ = std::strerror(n < 0 ? errno : ENOSPC);
      std::memmove(buffer_.data(), buffer_.data() + done, used_ - done);
      used_ -= done;
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  used_ = 0;
  return true;
}

}  // namespace helix::logger
