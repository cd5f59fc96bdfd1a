// logger_node multi-process tests: logger_node + logger_test_publisher over loopback DDS (CYCLONEDDS_URI set
// by ctest). Each test has its own DDS domain and vehicle id, and its own temporary output directory.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/stat.h>

#include <filesystem>
#include <regex>

#include "helix/logger/fields.hpp"
#include "process.hpp"

namespace helix::logger::test {
namespace {

using helix::test::ChildProcess;

// Generous waits: the machine is shared; these bound a hang, they are not timing assertions.
constexpr auto kStartTimeout = std::chrono::seconds(20);
constexpr auto kRunTimeout = std::chrono::seconds(120);

struct TestRun {
  std::string dir;
  explicit TestRun(const std::string& name) {
    char tmpl[] = "/tmp/logger_test.XXXXXX";
    dir = ::mkdtemp(tmpl);
    dir += "/" + name;
    std::filesystem::create_directories(dir);
  }
  ~TestRun() { std::filesystem::remove_all(std::filesystem::path(dir).parent_path()); }
  std::string out() const { return dir + "/runs"; }
  std::string latest(const std::string& file) const { return out() + "/latest/" + file; }
};

std::unique_ptr<ChildProcess> start_logger(const TestRun& run, int domain, int vehicle, std::vector<std::string> extra) {
  std::vector<std::string> argv{LOGGER_NODE_EXE, "--output-dir", run.out(), "--domain", std::to_string(domain),
                                "--vehicle-id", std::to_string(vehicle), "--rate", "1000Hz"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  auto p = std::make_unique<ChildProcess>(argv);
  // The logger prints its kst commands once its readers exist.
  EXPECT_TRUE(p->wait_output("kst2 ", kStartTimeout)) << p->output();
  return p;
}

std::unique_ptr<ChildProcess> start_publisher(int domain, int vehicle, std::vector<std::string> extra) {
  std::vector<std::string> argv{PUBLISHER_EXE, "--domain", std::to_string(domain), "--vehicle-id",
                                std::to_string(vehicle)};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return std::make_unique<ChildProcess>(argv);
}

// Column index (k) of a VehicleState double field in the publisher's n + k/8 pattern.
double expected_cell(const std::string& field, std::uint64_t n) {
  const auto fields = fields_of(Topic::VehicleState);
  int first = -1;
  for (int i = 0; i < static_cast<int>(fields.size()); ++i) {
    if (fields[i].name == "x_n_m") first = i;
    if (fields[i].name == field) return static_cast<double>(n) + (i - first) / 8.0;
  }
  return -1.0;
}

const std::vector<std::string> kColumns{"frame", "u_mps", "q_radps", "theta_rad", "power_w"};
const std::string kSpec = "s.csv:VehicleState:frame,u_mps,q_radps,theta_rad,power_w";

// Checks that `path` holds frames first..last once each, in order, with the chosen columns and values.
void expect_frames(const std::string& path, std::uint64_t first, std::uint64_t last, double rate_hz) {
  bool complete = false;
  const auto lines = read_lines(path, &complete);
  EXPECT_TRUE(complete) << "last line cut";
  ASSERT_EQ(lines.size(), last - first + 1);
  std::vector<double> cells;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::uint64_t n = first + i;
    ASSERT_TRUE(parse_row(lines[i], cells)) << "line " << i + 1 << ": " << lines[i];
    ASSERT_EQ(cells.size(), kColumns.size() + 1) << lines[i];
    ASSERT_DOUBLE_EQ(cells[0], static_cast<double>(n) / rate_hz);
    ASSERT_EQ(cells[1], static_cast<double>(n));
    for (std::size_t c = 1; c < kColumns.size(); ++c) ASSERT_EQ(cells[c + 1], expected_cell(kColumns[c], n));
  }
}

TEST(LoggerNode, TenThousandFramesAt1kHzEachOnceInOrder) {
  TestRun run("10k");
  auto logger = start_logger(run, 81, 801, {"--file", kSpec});
  auto pub = start_publisher(81, 801, {"--count", "10000", "--rate", "1000Hz"});
  ASSERT_EQ(pub->wait_exit(kRunTimeout), 0) << pub->output();
  logger->signal(SIGTERM);
  ASSERT_EQ(logger->wait_exit(kStartTimeout), 0) << logger->output();
  expect_frames(run.latest("s.csv"), 1, 10000, 1000.0);
  EXPECT_NE(logger->output().find("gaps 0 (0 missing), duplicates 0"), std::string::npos) << logger->output();
}

TEST(LoggerNode, SigtermLeavesEveryPublishedFrame) {
  TestRun run("term");
  auto logger = start_logger(run, 82, 802, {"--file", kSpec});
  // As fast as possible; the publisher exits once the logger acknowledged every sample.
  auto pub = start_publisher(82, 802, {"--count", "3000", "--rate", "0Hz"});
  ASSERT_EQ(pub->wait_exit(kRunTimeout), 0) << pub->output();
  logger->signal(SIGTERM);
  ASSERT_EQ(logger->wait_exit(kStartTimeout), 0) << logger->output();
  // Rate 0: the publisher stamps sample n with n ms.
  expect_frames(run.latest("s.csv"), 1, 3000, 1000.0);
}

TEST(LoggerNode, SigkillLeavesOnlyWholeLines) {
  TestRun run("kill");
  auto logger = start_logger(run, 83, 803, {"--file", kSpec, "--flush-interval", "1ms"});
  auto pub = start_publisher(83, 803, {"--count", "20000", "--rate", "1000Hz"});
  // Kill once a good part of the data is on disk, while rows are still arriving.
  ASSERT_TRUE(eventually([&] {
    struct stat st{};
    return ::stat(run.latest("s.csv").c_str(), &st) == 0 && st.st_size > 100'000;
  }, kRunTimeout));
  logger->signal(SIGKILL);
  ASSERT_EQ(logger->wait_exit(kStartTimeout), 128 + SIGKILL);
  pub->signal(SIGKILL);
  bool complete = false;
  const auto lines = read_lines(run.latest("s.csv"), &complete);
  EXPECT_TRUE(complete) << "the file ends inside a line";
  ASSERT_GT(lines.size(), 100u);
  std::vector<double> cells;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    ASSERT_TRUE(parse_row(lines[i], cells)) << "line " << i + 1 << ": " << lines[i];
    ASSERT_EQ(cells.size(), kColumns.size() + 1) << lines[i];
    ASSERT_EQ(cells[1], static_cast<double>(i + 1));
  }
}

TEST(LoggerNode, InjectedGapIsReportedWithItsSize) {
  TestRun run("gap");
  auto logger = start_logger(run, 84, 804, {"--file", kSpec});
  auto pub = start_publisher(84, 804,
                             {"--count", "3000", "--rate", "1000Hz", "--skip-from", "1201", "--skip-count", "10"});
  ASSERT_EQ(pub->wait_exit(kRunTimeout), 0) << pub->output();
  logger->signal(SIGTERM);
  ASSERT_NE(logger->wait_exit(kStartTimeout), -1) << logger->output();  // -1: no exit in time
  const std::string err = logger->output();
  EXPECT_NE(err.find("gap: frames 1201..1210 missing (10)"), std::string::npos) << err;
  EXPECT_NE(err.find("gaps 1 (10 missing)"), std::string::npos) << err;
  EXPECT_EQ(read_lines(run.latest("s.csv")).size(), 2990u);
}

TEST(LoggerNode, StalledLoggerNeverHidesALoss) {
  // The whole logger is stopped for 3 s while the publisher (keep-last, never blocking) goes on at 1 kHz:
  // afterwards every frame is either in the file or counted as missing in a reported gap.
  TestRun run("stall");
  auto logger = start_logger(run, 79, 799, {"--file", kSpec});
  auto pub = start_publisher(79, 799, {"--count", "6000", "--rate", "1000Hz", "--depth", "100"});
  ASSERT_TRUE(eventually([&] { return !read_lines(run.latest("s.csv")).empty(); }, kRunTimeout));
  logger->signal(SIGSTOP);
  std::this_thread::sleep_for(std::chrono::seconds(3));
  logger->signal(SIGCONT);
  ASSERT_EQ(pub->wait_exit(kRunTimeout), 0) << pub->output();
  logger->signal(SIGTERM);
  ASSERT_NE(logger->wait_exit(kStartTimeout), -1) << logger->output();  // -1: no exit in time
  const std::string err = logger->output();
  std::smatch m;
  ASSERT_TRUE(std::regex_search(err, m, std::regex(R"(VehicleState frames: received (\d+), gaps (\d+) \((\d+) missing\))")))
      << err;
  std::printf("after the stall: %s\n", m[0].str().c_str());
  const auto lines = read_lines(run.latest("s.csv"));
  EXPECT_EQ(lines.size(), std::stoull(m[1]));
  EXPECT_EQ(lines.size() + std::stoull(m[3]), 6000u) << err;
  // Rows stay in order whatever was lost.
  std::vector<double> cells;
  double previous = 0.0;
  for (const std::string& line : lines) {
    ASSERT_TRUE(parse_row(line, cells)) << line;
    ASSERT_GT(cells[1], previous);
    previous = cells[1];
  }
}

// A second VehicleState writer with the session's vehicle id (here: other frame numbers and values) used to
// go straight into the CSV. Only the first writer's rows are logged; the second one is reported and counted.
TEST(LoggerNode, SecondVehicleStateWriterIsKeptOutOfTheCsv) {
  TestRun run("second");
  auto logger = start_logger(run, 78, 798, {"--file", kSpec});
  auto pub = start_publisher(78, 798, {"--count", "3000", "--rate", "1000Hz"});
  ASSERT_TRUE(eventually([&] { return read_lines(run.latest("s.csv")).size() > 100; }, kRunTimeout)) << logger->output();
  auto rogue = start_publisher(78, 798, {"--count", "500", "--first", "100000", "--rate", "1000Hz"});
  ASSERT_NE(rogue->wait_exit(kRunTimeout), -1) << rogue->output();  // -1: no exit in time
  ASSERT_EQ(pub->wait_exit(kRunTimeout), 0) << pub->output();
  logger->signal(SIGTERM);
  ASSERT_NE(logger->wait_exit(kStartTimeout), -1) << logger->output();
  const std::string err = logger->output();
  EXPECT_NE(err.find("a second VehicleState writer publishes this vehicle"), std::string::npos) << err;
  EXPECT_NE(err.find("VehicleStates from a second writer not logged: 500"), std::string::npos) << err;
  expect_frames(run.latest("s.csv"), 1, 3000, 1000.0);
}

// A logger stalled for longer than Cyclone's default participant lease (10 s) would lose the newest frames of
// the stall despite the writer's history: the writer forgets the silent logger just before it wakes up and
// publishes the frames until the rediscovery to nobody. The logger's participant lease is longer than any
// stall its history covers, so nothing is lost.
TEST(LoggerNode, StallLongerThanTheDefaultLeaseLosesNothing) {
  TestRun run("lease");
  auto logger = start_logger(run, 77, 797, {"--file", kSpec});
  auto pub = start_publisher(77, 797, {"--count", "1600", "--rate", "100Hz", "--depth", "2000"});
  ASSERT_TRUE(eventually([&] { return !read_lines(run.latest("s.csv")).empty(); }, kRunTimeout));
  logger->signal(SIGSTOP);
  std::this_thread::sleep_for(std::chrono::milliseconds(10500));
  logger->signal(SIGCONT);
  ASSERT_EQ(pub->wait_exit(kRunTimeout), 0) << pub->output();
  // The publisher ended normally: its writer was deleted, which is a writer that left. (During the stall it
  // was "died or stalled" for the logger, whose own lease check saw no liveliness.)
  EXPECT_TRUE(eventually([&] {
    return logger->output().find("VehicleState writer left: 0 alive, 0 not alive") != std::string::npos;
  }, kStartTimeout)) << logger->output();
  logger->signal(SIGTERM);
  ASSERT_NE(logger->wait_exit(kStartTimeout), -1) << logger->output();
  const std::string err = logger->output();
  EXPECT_NE(err.find("VehicleState frames: received 1600, gaps 0 (0 missing)"), std::string::npos) << err;
  expect_frames(run.latest("s.csv"), 1, 1600, 100.0);
}

TEST(LoggerNode, DeadPublisherIsReported) {
  TestRun run("dead");
  auto logger = start_logger(run, 80, 800, {"--file", kSpec});
  auto pub = start_publisher(80, 800, {"--count", "100000", "--rate", "1000Hz"});
  ASSERT_TRUE(eventually([&] { return logger->output().find("writer joined") != std::string::npos; }, kStartTimeout));
  pub->signal(SIGKILL);
  // Automatic liveliness (0.5 s lease): the killed writer becomes not alive.
  EXPECT_TRUE(eventually([&] {
    return logger->output().find("VehicleState writer died or stalled: 0 alive, 1 not alive") != std::string::npos;
  }, kStartTimeout)) << logger->output();
  logger->signal(SIGTERM);
  ASSERT_NE(logger->wait_exit(kStartTimeout), -1) << logger->output();  // -1: no exit in time
  EXPECT_NE(logger->output().find("stream writers died or stalled (liveliness): 1, left: 0"), std::string::npos) << logger->output();
}

TEST(LoggerNode, DefaultFilesSessionAndLatestLink) {
  TestRun run("defaults");
  auto logger = start_logger(run, 85, 805, {"--config-file-name", "config/puma.xml"});
  auto pub = start_publisher(85, 805, {"--topic", "PilotControls", "--count", "500", "--rate", "1000Hz"});
  ASSERT_EQ(pub->wait_exit(kRunTimeout), 0) << pub->output();
  logger->signal(SIGINT);
  ASSERT_EQ(logger->wait_exit(kStartTimeout), 0) << logger->output();
  // pilot_ctrls.csv: time + four controls; states.csv exists (nothing published on VehicleState).
  const auto lines = read_lines(run.latest("pilot_ctrls.csv"));
  ASSERT_EQ(lines.size(), 500u);
  std::vector<double> cells;
  ASSERT_TRUE(parse_row(lines[41], cells));
  EXPECT_EQ(cells, (std::vector<double>{42 / 1000.0, 42.0, 42.125, 42.25, 42.375}));
  EXPECT_TRUE(std::filesystem::exists(run.latest("states.csv")));
  EXPECT_TRUE(std::filesystem::is_symlink(run.out() + "/latest"));
  const std::string session = slurp(run.latest("session.txt"));
  EXPECT_NE(session.find("config_file: config/puma.xml"), std::string::npos) << session;
  EXPECT_NE(session.find("vehicle_id: 805"), std::string::npos) << session;
  EXPECT_NE(session.find("pilot_ctrls.csv: 500 rows"), std::string::npos) << session;
  // The kst command with a 20 s window at the 1 kHz rate, printed at start.
  EXPECT_NE(logger->output().find("pilot_ctrls.csv -n 20000 -x 1 -y 2 -y 3 -y 4 -y 5"), std::string::npos)
      << logger->output();
  // SimStatus comes once a second, not once a frame: its 20 s window is 20 rows.
  EXPECT_NE(logger->output().find("sim_status.csv -n 20 "), std::string::npos) << logger->output();
  EXPECT_NE(slurp(run.latest("sim_status.kst")).find("count=\"20\""), std::string::npos);
  EXPECT_NE(slurp(run.latest("states.csv.columns")).find("2 u_mps [m/s]"), std::string::npos);
}

// Command-line errors: clear message, exit 2, no run directory created.
void expect_usage_error(const std::vector<std::string>& args, const std::string& message) {
  TestRun run("usage");
  std::vector<std::string> argv{LOGGER_NODE_EXE, "--output-dir", run.out()};
  argv.insert(argv.end(), args.begin(), args.end());
  ChildProcess p(argv);
  ASSERT_EQ(p.wait_exit(kStartTimeout), 2) << p.output();
  EXPECT_NE(p.output().find(message), std::string::npos) << p.output();
  EXPECT_FALSE(std::filesystem::exists(run.out()));
}

TEST(LoggerNode, UnknownColumnListsValidNames) {
  expect_usage_error({"--file", "s.csv:VehicleState:u_mps,airspeed_kt"},
                     "--file: unknown column 'airspeed_kt' for VehicleState; valid columns: vehicle_id, frame, "
                     "sim_time_s, x_n_m");
}

TEST(LoggerNode, MalformedFileSpecs) {
  expect_usage_error({"--file", "s.csv:VehicleState"}, "--file: 's.csv:VehicleState': missing ':'");
  expect_usage_error({"--file", "s.csv:Rotor:u_mps"}, "unknown topic 'Rotor'; valid topics: VehicleState");
  expect_usage_error({"--file", "../s.csv:VehicleState:u_mps"}, "must not contain '/'");
  expect_usage_error({"--file", "s.csv:VehicleState:"}, "no columns");
  expect_usage_error({"--file", "s.csv:VehicleState:u_mps,,v_mps"}, "empty column name");
  expect_usage_error({"--file", "s.csv:VehicleState:u_mps", "--file", "s.csv:PilotControls:pedal"},
                     "file 's.csv' given twice");
  expect_usage_error({"--rate", "100"}, "--rate");
  expect_usage_error({"--flush-interval", "3m"}, "--flush-interval");
}

}  // namespace
}  // namespace helix::logger::test
