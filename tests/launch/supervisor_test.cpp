// Process supervision with the fake node: a required node that dies ends the session (non-zero, nothing
// left running), respawn restarts a node a bounded number of times, SIGINT to the launcher stops the nodes
// in reverse order, a node that ignores SIGINT gets SIGTERM, output is prefixed, --duration ends a session.
#include <signal.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "launcher_test_util.hpp"

namespace helix::launch::test {
namespace {

// A <node> line for the fake node logging to `log` and writing its pid to `pids`.
std::string fake(const std::string& name, const ScratchDir& dir, const std::string& extra,
                 const std::string& attributes = "") {
  return "  <node name=\"" + name + "\" executable=\"launch_fake_node\" " + attributes + " args=\"--name " + name +
         " --log " + dir.file("log.txt") + " --pid-file " + dir.file(name + ".pid") + " " + extra + "\"/>\n";
}

// Number of lines of the log that are exactly `line`.
long count_lines(const std::string& file, const std::string& line) {
  auto lines = read_lines(file);
  return std::count(lines.begin(), lines.end(), line);
}

// Position of `line` in the log (lines.size() when absent).
size_t index_of(const std::vector<std::string>& lines, const std::string& line) {
  return static_cast<size_t>(std::find(lines.begin(), lines.end(), line) - lines.begin());
}

TEST(Supervisor, RequiredNodeDeathEndsSessionAndLeavesNoProcess) {
  ScratchDir dir("required-dies");
  std::string file = dir.write("s.launch.xml", "<launch>\n" + fake("a", dir, "--child") +
                                                   fake("b", dir, "--sleep 0.3 --die 9", "required=\"true\"") +
                                                   fake("c", dir, "--child") + "</launch>\n");
  RunResult run = run_launcher({file, "--stop-timeout", "500ms"});
  EXPECT_EQ(run.exit_code, 1) << run.output;
  // The fake grandchildren keep the parent's SIGTERM handler, so they need the final SIGKILL.
  EXPECT_NE(run.output.find("processes left in the nodes' process groups after 0.5 s: SIGKILL"), std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("killed by SIGKILL: FAILED"), std::string::npos) << run.output;
  // Every node and every grandchild is gone once helix-launch has returned.
  for (const char* name : {"a", "b", "c"})
    for (pid_t pid : read_pids(dir.file(std::string(name) + ".pid"))) EXPECT_FALSE(process_exists(pid)) << name;
  for (const char* name : {"a", "c"})
    for (pid_t pid : read_pids(dir.file(std::string(name) + ".pid.child")))
      EXPECT_FALSE(process_exists(pid)) << name << " child";
  auto log = read_lines(dir.file("log.txt"));
  EXPECT_LT(index_of(log, "stop c 2"), index_of(log, "stop a 2")) << "reverse order";
}

TEST(Supervisor, RequiredNodeEndingCleanlyEndsSessionWithZero) {
  ScratchDir dir("required-exits-0");
  std::string file = dir.write("s.launch.xml", "<launch>\n" + fake("a", dir, "") +
                                                   fake("b", dir, "--sleep 0.2", "required=\"true\"") + "</launch>\n");
  RunResult run = run_launcher({file});
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(count_lines(dir.file("log.txt"), "stop a 2"), 1) << run.output;
}

TEST(Supervisor, NonRequiredFailureGivesNonZeroExitAtTheEnd) {
  ScratchDir dir("optional-fails");
  std::string file = dir.write("s.launch.xml", "<launch>\n" + fake("a", dir, "--sleep 0.5", "required=\"true\"") +
                                                   fake("b", dir, "--sleep 0 --exit 4") + "</launch>\n");
  RunResult run = run_launcher({file});
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_EQ(count_lines(dir.file("log.txt"), "exit a 0"), 1) << "a ran to its end: " << run.output;
}

TEST(Supervisor, RespawnNodeComesBackBoundedTimes) {
  ScratchDir dir("respawn");
  std::string file = dir.write("s.launch.xml", "<launch>\n" +
                                                   fake("r", dir, "--sleep 0.05 --exit 0",
                                                        "respawn=\"true\" respawn_delay=\"50ms\" respawn_max=\"3\"") +
                                                   "</launch>\n");
  RunResult run = run_launcher({file});
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(count_lines(dir.file("log.txt"), "start r"), 4) << "1 start + 3 restarts\n" << run.output;
  EXPECT_NE(run.output.find("respawning in 0.05 s (restart 3 of 3)"), std::string::npos) << run.output;
}

TEST(Supervisor, RespawnKeepsAServiceUpUntilTheSessionEnds) {
  ScratchDir dir("respawn-service");
  std::string file = dir.write("s.launch.xml",
                               "<launch>\n" + fake("r", dir, "--sleep 0.05 --exit 3", "respawn=\"true\" respawn_delay=\"10ms\" respawn_max=\"1000\"") +
                                   "</launch>\n");
  // The session runs until SIGINT; by then the node has been started more than once.
  RunResult run = run_launcher({file}, [&](pid_t launcher) {
    EXPECT_TRUE(wait_until([&] { return count_lines(dir.file("log.txt"), "start r") >= 3; }));
    ::kill(launcher, SIGINT);
  });
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_GE(count_lines(dir.file("log.txt"), "start r"), 3);
}

TEST(Supervisor, SigintStopsNodesInReverseOrder) {
  ScratchDir dir("sigint");
  std::string file = dir.write("s.launch.xml", "<launch>\n" + fake("a", dir, "") + fake("b", dir, "") +
                                                   fake("c", dir, "") + "</launch>\n");
  RunResult run = run_launcher({file}, [&](pid_t launcher) {
    EXPECT_TRUE(wait_until([&] {
      auto lines = read_lines(dir.file("log.txt"));
      return std::count_if(lines.begin(), lines.end(), [](auto& l) { return l.rfind("start", 0) == 0; }) == 3;
    }));
    ::kill(launcher, SIGINT);
  });
  EXPECT_EQ(run.exit_code, 0) << run.output;
  auto log = read_lines(dir.file("log.txt"));
  size_t a = index_of(log, "stop a 2"), b = index_of(log, "stop b 2"), c = index_of(log, "stop c 2");
  ASSERT_LT(a, log.size()) << run.output;
  EXPECT_LT(c, b);
  EXPECT_LT(b, a);
  EXPECT_LT(run.output.find("started a"), run.output.find("started b")) << "file order";
  EXPECT_LT(run.output.find("started b"), run.output.find("started c"));
  EXPECT_NE(run.output.find("SIGINT received: shutting down in reverse order"), std::string::npos) << run.output;
}

TEST(Supervisor, NodeIgnoringSigintGetsSigterm) {
  ScratchDir dir("escalate");
  std::string file = dir.write("s.launch.xml", "<launch>\n" + fake("stubborn", dir, "--ignore-sigint") + "</launch>\n");
  RunResult run = run_launcher({file, "--duration", "200ms", "--stop-timeout", "200ms"});
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("duration 0.2 s reached"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("stubborn still running 0.2 s after SIGINT: sending SIGTERM"), std::string::npos)
      << run.output;
  EXPECT_EQ(count_lines(dir.file("log.txt"), "stop stubborn 15"), 1);
}

TEST(Supervisor, SecondSigintCutsTheStopWaitShortAndSaysSo) {
  // A long stop timeout: the second SIGINT sends SIGTERM at once, and the line does not claim the timeout.
  ScratchDir dir("hurry");
  std::string file = dir.write("s.launch.xml", "<launch>\n" + fake("stubborn", dir, "--ignore-sigint") + "</launch>\n");
  RunResult run = run_launcher({file, "--stop-timeout", "60s"}, [&](pid_t launcher) {
    EXPECT_TRUE(wait_until([&] { return !read_lines(dir.file("log.txt")).empty(); }));
    ::kill(launcher, SIGINT);
    // The node ignores SIGINT and says nothing: give the launcher time to enter its SIGINT stage.
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    ::kill(launcher, SIGINT);
  });
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("SIGINT received again: escalating the current stop stage now"), std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("stubborn still running after SIGINT (the wait cut short): sending SIGTERM"),
            std::string::npos)
      << run.output;
  EXPECT_EQ(run.output.find("still running 60 s"), std::string::npos) << run.output;
  EXPECT_EQ(count_lines(dir.file("log.txt"), "stop stubborn 15"), 1);
}

TEST(Supervisor, OutputIsPrefixedLineByLine) {
  ScratchDir dir("prefix");
  std::string file = dir.write("s.launch.xml",
                               "<launch>\n  <node name=\"talker\" executable=\"launch_fake_node\"\n"
                               "        args=\"--sleep 0 --print 'first line' --print second\"/>\n</launch>\n");
  RunResult run = run_launcher({file});
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("[talker] first line\n[talker] second\n"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("[talker] stderr line from fake"), std::string::npos) << run.output;
}

// Runs `command` under script(1), i.e. with a pseudo-terminal as its terminal; returns what it printed.
std::string run_in_pty(const std::string& command) {
  std::string line = "script -qec '" + command + "' /dev/null < /dev/null 2>&1";
  FILE* pipe = ::popen(line.c_str(), "r");
  std::string out;
  char buffer[4096];
  for (size_t n; pipe != nullptr && (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
  if (pipe != nullptr) ::pclose(pipe);
  return out;
}

TEST(Supervisor, ConsoleNodeGetsTheTerminal) {
  // script(1) (Debian's bsdutils, installed by scripts/bootstrap) gives the launcher a real terminal.
  ASSERT_EQ(std::system("command -v script > /dev/null"), 0) << "script(1) (bsdutils) is missing: run scripts/bootstrap";
  ScratchDir dir("console");
  std::string file = dir.write("c.launch.xml",
                               "<launch>\n  <node name=\"kb\" executable=\"launch_fake_node\" console=\"true\"\n"
                               "        args=\"--sleep 0 --tty-report\"/>\n"
                               "  <node name=\"piped\" executable=\"launch_fake_node\" args=\"--sleep 0.2 --tty-report\"/>\n"
                               "</launch>\n");
  std::string out = run_in_pty(std::string(HELIX_LAUNCH_BIN) + " " + file);
  // The console node's output is not prefixed; the other node reads /dev/null.
  EXPECT_NE(out.find("\ntty yes foreground yes"), std::string::npos) << out;
  EXPECT_NE(out.find("[piped] tty no foreground no"), std::string::npos) << out;
  EXPECT_NE(out.find("all nodes ended cleanly"), std::string::npos) << out;
}

TEST(Supervisor, CommandLineErrors) {
  EXPECT_EQ(run_launcher({}).exit_code, 2);
  EXPECT_EQ(run_launcher({"--help"}).exit_code, 0);
  RunResult bad = run_launcher({"x.launch.xml", "--duration", "10"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("--duration"), std::string::npos) << bad.output;
}

}  // namespace
}  // namespace helix::launch::test
