// Output files written whole or not at all (output_file.hpp): a full device, a missing directory and an
// unwritable directory are messages; a regular file appears only after commit().
#include "helix/common/output_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

namespace {

namespace fs = std::filesystem;
using helix::io::OutputFile;

std::string scratch(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / "output_file_test";
  fs::create_directories(dir);
  return (dir / name).string();
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(OutputFile, AppearsOnlyOnCommit) {
  const std::string path = scratch("a.csv");
  fs::remove(path);
  OutputFile f("--csv", path);
  std::string error;
  ASSERT_TRUE(f.open(error)) << error;
  f.stream() << "1, 2\n";
  EXPECT_FALSE(fs::exists(path));
  ASSERT_TRUE(f.commit(error)) << error;
  EXPECT_EQ(read(path), "1, 2\n");
}

TEST(OutputFile, UncommittedLeavesTheOldFileAndNoStagingFile) {
  const std::string path = scratch("b.csv");
  std::ofstream(path) << "old\n";
  {
    OutputFile f("--csv", path);
    std::string error;
    ASSERT_TRUE(f.open(error)) << error;
    f.stream() << "new\n";
  }
  EXPECT_EQ(read(path), "old\n");
  for (const auto& entry : fs::directory_iterator(fs::path(path).parent_path()))
    EXPECT_EQ(entry.path().filename().string().find(".b.csv.tmp"), std::string::npos) << entry.path();
}

TEST(OutputFile, FullDeviceIsAnError) {
  std::string error;
  EXPECT_FALSE(helix::io::write_whole_file("--mfile", "/dev/full", std::string(100000, 'x'), error));
  EXPECT_EQ(error, "--mfile: /dev/full: write failed: No space left on device");
}

TEST(OutputFile, MissingDirectoryAndDirectoryTargetAreRefusedByCheck) {
  EXPECT_EQ(OutputFile("--csv", "/nonexistent-dir/x.csv").check(),
            "--csv: /nonexistent-dir/x.csv: directory /nonexistent-dir does not exist");
  EXPECT_EQ(OutputFile("--csv", "/tmp").check(), "--csv: /tmp: is a directory");
  EXPECT_EQ(OutputFile("--csv", "/dev/null").check(), "");
  EXPECT_EQ(OutputFile("--csv", scratch("new.csv")).check(), "");
}

TEST(OutputFile, DevicesAreCopiedInto) {
  std::string error;
  EXPECT_TRUE(helix::io::write_whole_file("--csv", "/dev/null", "rows\n", error)) << error;
}

TEST(OutputFile, SyncedWriteIsWhole) {
  const std::string path = scratch("synced.json");
  std::string error;
  ASSERT_TRUE(helix::io::write_whole_file("--snapshot-dir", path, "{}\n", error, true)) << error;
  EXPECT_EQ(read(path), "{}\n");
  EXPECT_FALSE(helix::io::write_whole_file("--snapshot-dir", "/dev/full", "{}\n", error, true));
  EXPECT_EQ(error, "--snapshot-dir: /dev/full: write failed: No space left on device");
}

// A directory written into later: itself, or the nearest existing ancestor where it will be created.
TEST(OutputDirectory, ExistingOrCreatableIsAccepted) {
  const std::string dir = scratch("snapshots");
  fs::create_directories(dir);
  EXPECT_EQ(helix::io::check_output_directory("--snapshot-dir", dir), "");
  EXPECT_EQ(helix::io::check_output_directory("--snapshot-dir", dir + "/not/yet/there/"), "");
  EXPECT_EQ(helix::io::check_output_directory("--snapshot-dir", "relative-not-yet-there"), "");
}

TEST(OutputDirectory, AFileOnTheWayIsRefused) {
  const std::string file = scratch("plain.txt");
  std::ofstream(file) << "x\n";
  EXPECT_EQ(helix::io::check_output_directory("--snapshot-dir", file), "--snapshot-dir: " + file + ": is not a directory");
  EXPECT_EQ(helix::io::check_output_directory("--snapshot-dir", file + "/snapshots"),
            "--snapshot-dir: " + file + "/snapshots: " + file + " is not a directory");
  EXPECT_EQ(helix::io::check_output_directory("--snapshot-dir", ""), "--snapshot-dir: empty directory name");
}

}  // namespace
