// Input files read whole (input_file.hpp): regular files only, at most a given size, every failure a reason.
#include "helix/common/input_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;

std::string scratch(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / "input_file_test";
  fs::create_directories(dir);
  return (dir / name).string();
}

TEST(InputFile, ReadsAWholeRegularFile) {
  const std::string path = scratch("a.json");
  std::ofstream(path) << "{\"a\": 1}\n";
  std::string bytes;
  EXPECT_EQ(helix::io::read_input_file(path, bytes), "");
  EXPECT_EQ(bytes, "{\"a\": 1}\n");
  EXPECT_EQ(helix::io::check_input_file("--initial-snapshot", path), "");
}

// /dev/zero would never end, a FIFO without a writer would block: both are refused before a byte is read.
TEST(InputFile, DevicesDirectoriesAndMissingFilesAreRefused) {
  std::string bytes;
  EXPECT_EQ(helix::io::read_input_file("/dev/zero", bytes), "not a regular file");
  EXPECT_EQ(helix::io::read_input_file(fs::path(scratch("x")).parent_path().string(), bytes), "not a regular file");
  EXPECT_EQ(helix::io::read_input_file("/nonexistent/a.json", bytes), "cannot open the file: No such file or directory");
  EXPECT_EQ(helix::io::check_input_file("--initial-snapshot", "/dev/zero"), "--initial-snapshot: /dev/zero: not a regular file");
}

TEST(InputFile, ALargerFileThanAllowedIsRefused) {
  const std::string path = scratch("big.json");
  std::ofstream(path) << std::string(3u << 20, ' ');
  std::string bytes;
  EXPECT_EQ(helix::io::read_input_file(path, bytes, 2u << 20),
            "the file has " + std::to_string(3u << 20) + " bytes, more than the 2 MiB an input file may have");
}

}  // namespace
