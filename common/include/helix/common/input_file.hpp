// Input files read whole, the one way every reader of a user's file uses: regular files only (a FIFO, a
// device such as /dev/zero or a directory is refused before a byte is read, so that nothing hangs or grows
// without bound) and at most kMaxInputFileBytes long.
#pragma once

#include <cstddef>
#include <string>

namespace helix::io {

// Largest input file accepted (the Puma configuration is 14 kB, a snapshot of it 10 kB).
inline constexpr std::size_t kMaxInputFileBytes = 16u << 20;

// The whole file at `path` in `bytes`: "" on success, else the reason ("not a regular file", "cannot open
// the file: No such file or directory", "the file has N bytes, more than ...").
std::string read_input_file(const std::string& path, std::string& bytes, std::size_t max_bytes = kMaxInputFileBytes);

// For a command line, before any work: "" when `path` is a readable regular file, else
// "--option: path: reason".
std::string check_input_file(const std::string& option, const std::string& path);

}  // namespace helix::io
