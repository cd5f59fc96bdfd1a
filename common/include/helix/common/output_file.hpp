// Output files written whole or not at all: the path is checked before any work starts, the content goes
// to a staging file, and commit() checks every write, the flush and the close before the file appears
// under its name (a rename for a regular file; a checked copy for a device or FIFO such as /dev/stdout).
// A full disk, an I/O error or /dev/full is a message naming the option, the path and the system's reason,
// never a silent exit 0 or a half-written file.
#pragma once

#include <fstream>
#include <string>

namespace helix::io {

class OutputFile {
 public:
  // `option` names the file in messages ("--mfile"); `path` is where the content must end up.
  OutputFile(std::string option, std::string path);
  ~OutputFile();  // removes an uncommitted staging file
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  // "" when `path` can be written (a writable existing file or device, or a new file in a writable
  // directory), else the message ("--csv: out/a.csv: directory out does not exist").
  std::string check() const;

  // Creates the staging file; false with the message in `error`.
  bool open(std::string& error);
  // The stream to write the content to (after open()).
  std::ostream& stream() { return stream_; }
  // Same, for a writer that opens files by name itself (PLplot): it writes to staging_path() instead of
  // using stream().
  bool open_for_writer(std::string& error);
  const std::string& staging_path() const { return staging_; }

  // Flushes and closes the stream, checks that everything was written, and moves the content to `path`.
  // False with the message in `error` (the staging file is removed, `path` is left as it was).
  bool commit(std::string& error);

  // Makes commit() also fsync the staged content before the rename, so that after a crash or a power loss
  // the file is the old one or the whole new one (a snapshot), never an empty one.
  void sync_on_commit() { sync_ = true; }

  const std::string& path() const { return path_; }
  const std::string& option() const { return option_; }

 private:
  std::string message(const std::string& what) const;

  std::string option_;
  std::string path_;
  std::string staging_;
  bool special_ = false;  // a device, FIFO or socket: copied into, not replaced
  bool committed_ = false;
  bool sync_ = false;
  std::ofstream stream_;
};

// Writes `content` to `path` through an OutputFile (synced to the disk when `sync`); false with the message
// in `error`.
bool write_whole_file(const std::string& option, const std::string& path, const std::string& content, std::string& error,
                      bool sync = false);

// For a directory that files are written into later (created then when missing): "" when `dir` is a
// writable directory, or does not exist and its nearest existing ancestor is one; else
// "--option: dir: reason".
std::string check_output_directory(const std::string& option, const std::string& dir);

}  // namespace helix::io
