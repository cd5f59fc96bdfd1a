// Every output of helix-analyze is checked: a path that cannot be written is refused before the trim
// (exit 2), a write that fails (a full disk: /dev/full) is exit 1 with a message naming the option, the
// path and the reason, and a regular file appears only whole (no half-written file, no staging file).
// linearize --mfile /dev/full (or --csv) used to exit 0, write nothing and say nothing; an M-file's name is now
// its function's (so /dev/full itself is a usage error), and a link full.m -> /dev/full is the full disk.
#include "run_program.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace helix::inputs_testing {
namespace {

namespace fs = std::filesystem;

const std::string kConfig = " --config " + source("config/puma.xml");

struct FullDisk {
  const char* command;  // helix-analyze arguments after the config; FILE is replaced by /dev/full
  const char* message;
};

void PrintTo(const FullDisk& c, std::ostream* os) { *os << c.command; }

class Outputs : public ::testing::TestWithParam<FullDisk> {};

// FULL_M: an M-file name (its file name is the function's name) that is a link to /dev/full, one per test
// process (ctest runs the cases in parallel: a shared link was removed under another case's feet).
std::string with_full_m(std::string text) {
  if (text.find("FULL_M") == std::string::npos) return text;
  const std::string dir = std::string(HELIX_SCRATCH) + "/full_m-" + std::to_string(::getpid());
  const std::string link = dir + "/full.m";
  std::filesystem::create_directories(dir);
  std::error_code ec;
  std::filesystem::remove(link, ec);
  std::filesystem::create_symlink("/dev/full", link);
  for (std::size_t at; (at = text.find("FULL_M")) != std::string::npos;) text.replace(at, 6, link);
  return text;
}

TEST_P(Outputs, FullDiskIsAnError) {
  const ProgramRun r = run("helix-analyze", with_full_m(GetParam().command) + kConfig, 120);
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find(with_full_m(GetParam().message)), std::string::npos) << r.out;
  fs::remove_all(std::string(HELIX_SCRATCH) + "/full_m-" + std::to_string(::getpid()));
}

const FullDisk kFullDisk[] = {
    {"linearize --airspeed 60kt --mfile FULL_M", "--mfile: FULL_M: write failed: No space left on device"},
    {"linearize --airspeed 60kt --csv /dev/full", "--csv: /dev/full: write failed: No space left on device"},
    {"linearize --airspeed 60kt --json >/dev/full", "standard output: write failed"},
    {"trim --airspeed 60kt --json >/dev/full", "standard output: write failed"},
    {"sweep --airspeed 0:20:10kt --csv /dev/full", "--csv: /dev/full: write failed: No space left on device"},
    {"sweep --airspeed 0:20:10kt --plot /dev/full", "--plot: /dev/full: write failed: No space left on device"},
    {"rootlocus --airspeed 0:20:10kt --csv /dev/full", "--csv: /dev/full: write failed: No space left on device"},
    {"simulate --airspeed 60kt --duration 1s --csv /dev/full", "--csv: /dev/full: write failed: No space left on device"},
    {"simulate --airspeed 60kt --duration 1s >/dev/full", "standard output: write failed"},
};

INSTANTIATE_TEST_SUITE_P(HelixAnalyze, Outputs, ::testing::ValuesIn(kFullDisk));

std::string scratch(const std::string& name) {
  fs::create_directories(HELIX_SCRATCH);
  const std::string path = std::string(HELIX_SCRATCH) + "/" + name;
  fs::remove_all(path);
  return path;
}

// No staging file is left beside a target.
void expect_no_staging(const std::string& dir) {
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << entry.path();
}

TEST(Outputs, UnwritablePathIsRefusedBeforeTheTrim) {
  const std::string dir = scratch("missing_dir");
  for (const char* option : {"--mfile", "--csv"}) {
    const ProgramRun r = run("helix-analyze", "linearize --airspeed 60kt" + kConfig + " " + option + " " + dir + "/x/a.m");
    EXPECT_EQ(r.exit_code, 2) << r.out;
    EXPECT_EQ(lines(r.out), 1) << r.out;
    EXPECT_NE(r.out.find(std::string(option) + ": " + dir + "/x/a.m: directory " + dir + "/x does not exist"), std::string::npos)
        << r.out;
  }
  const ProgramRun r = run("helix-analyze", "sweep --airspeed 0:20:10kt" + kConfig + " --plot /tmp");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("--plot: /tmp: is a directory"), std::string::npos) << r.out;
}

// A failed run leaves no file; a good run leaves whole files and nothing else.
TEST(Outputs, FilesAppearWholeOrNotAtAll) {
  const std::string dir = scratch("whole");
  fs::create_directories(dir);
  // The trim fails (no convergence at 150 m/s): nothing is written.
  ProgramRun r = run("helix-analyze", "simulate --airspeed 150m/s" + kConfig + " --duration 1s --csv " + dir + "/fail.csv", 120);
  EXPECT_NE(r.exit_code, 0) << r.out;
  EXPECT_FALSE(fs::exists(dir + "/fail.csv"));
  EXPECT_FALSE(fs::exists(dir + "/fail.csv.columns"));
  r = run("helix-analyze", "sweep --airspeed 0:20:10kt" + kConfig + " --plot " + dir + "/sweep.png --csv " + dir + "/sweep.csv", 120);
  EXPECT_EQ(r.exit_code, 0) << r.out;
  std::ifstream png(dir + "/sweep.png", std::ios::binary);
  char signature[4] = {};
  png.read(signature, 4);
  EXPECT_EQ(std::string(signature + 1, 3), "PNG");
  EXPECT_GT(fs::file_size(dir + "/sweep.csv"), 100u);
  expect_no_staging(dir);
}

}  // namespace
}  // namespace helix::inputs_testing
