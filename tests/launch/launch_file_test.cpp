// Launch-file reading: malformed files are rejected with file:line: element: message (nothing started),
// args take defaults and command-line overrides, includes pass their own args, env is applied per node.
#include <sys/stat.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "launcher_test_util.hpp"

namespace helix::launch::test {
namespace {

// Expects helix-launch to reject `text` (written as bad.launch.xml) with `expected` in its output.
void expect_rejected(const std::string& test, const std::string& text, const std::string& expected,
                     const std::vector<std::string>& extra_args = {}) {
  ScratchDir dir(test);
  std::string file = dir.write("bad.launch.xml", text);
  std::vector<std::string> args{file, "--dry-run"};
  args.insert(args.end(), extra_args.begin(), extra_args.end());
  RunResult run = run_launcher(args);
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find(expected), std::string::npos) << "expected \"" << expected << "\" in:\n" << run.output;
  EXPECT_NE(run.output.find("nothing started"), std::string::npos) << run.output;
}

TEST(LaunchFileErrors, UnknownElementNamesItsLine) {
  expect_rejected("unknown-element",
                  "<launch>\n  <arg name=\"a\" default=\"1\"/>\n  <nodee name=\"x\" executable=\"launch_fake_node\"/>\n"
                  "</launch>\n",
                  "bad.launch.xml:3: nodee: This element is not expected");
}

TEST(LaunchFileErrors, MissingExecutableAttribute) {
  expect_rejected("missing-executable-attr", "<launch>\n\n\n  <node name=\"x\"/>\n</launch>\n",
                  "bad.launch.xml:4: node: The attribute 'executable' is required but missing");
}

TEST(LaunchFileErrors, ExecutableNotFound) {
  expect_rejected("executable-not-found",
                  "<launch>\n  <node name=\"x\" executable=\"no_such_helix_node\"/>\n</launch>\n",
                  "bad.launch.xml:2: node: executable 'no_such_helix_node' not found");
}

TEST(LaunchFileErrors, UndefinedArgListsTheDeclaredOnes) {
  expect_rejected("undefined-arg",
                  "<launch>\n  <arg name=\"rate\" default=\"100Hz\"/>\n  <node name=\"x\" executable=\"launch_fake_node\"\n"
                  "        args=\"--rate $(arg rat)\"/>\n</launch>\n",
                  "bad.launch.xml:3: node: args=\"--rate $(arg rat)\": undefined $(arg rat) (declared: rate)");
}

TEST(LaunchFileErrors, UnknownSubstitution) {
  expect_rejected("unknown-substitution",
                  "<launch>\n  <node name=\"x\" executable=\"launch_fake_node\" args=\"$(find pkg)\"/>\n</launch>\n",
                  "bad.launch.xml:2: node: args=\"$(find pkg)\": unknown substitution $(find pkg)");
}

TEST(LaunchFileErrors, NotWellFormed) {
  expect_rejected("not-well-formed", "<launch>\n  <node name=\"x\" executable=\"launch_fake_node\">\n</launch>\n",
                  "bad.launch.xml:3: xml: Opening and ending tag mismatch: node line 2 and launch");
}

TEST(LaunchFileErrors, BadBooleanAndUnitlessDelay) {
  expect_rejected("bad-bool",
                  "<launch>\n  <node name=\"x\" executable=\"launch_fake_node\" required=\"yes\"/>\n</launch>\n",
                  "bad.launch.xml:2: node: required=\"yes\": expected true, false, 1, 0");
  expect_rejected("bad-delay",
                  "<launch>\n\n  <node name=\"x\" executable=\"launch_fake_node\" start_delay=\"5\"/>\n</launch>\n",
                  "bad.launch.xml:3: node: start_delay=\"5\":");
}

TEST(LaunchFileErrors, DuplicateNodeName) {
  expect_rejected("duplicate-node",
                  "<launch>\n  <node name=\"x\" executable=\"launch_fake_node\"/>\n"
                  "  <node name=\"x\" executable=\"launch_fake_node\"/>\n</launch>\n",
                  "bad.launch.xml:3: node: node name 'x' is already used at");
}

TEST(LaunchFileErrors, UnknownOverrideListsTheArgs) {
  expect_rejected("unknown-override",
                  "<launch>\n  <arg name=\"config\" default=\"a.xml\"/>\n  <arg name=\"pilot\" default=\"trim\"/>\n</launch>\n",
                  "bad.launch.xml: command line: unknown argument plot:=script (", {"plot:=script"});
  expect_rejected("unknown-override-list",
                  "<launch>\n  <arg name=\"config\" default=\"a.xml\"/>\n  <arg name=\"pilot\" default=\"trim\"/>\n</launch>\n",
                  "declares: config, pilot)", {"plot:=script"});
}

TEST(LaunchFileErrors, ArgWithoutDefaultMustBeGiven) {
  expect_rejected("arg-without-default", "<launch>\n  <arg name=\"config\" doc=\"aircraft\"/>\n</launch>\n",
                  "bad.launch.xml:2: arg: arg 'config' has no default and was not given (config:=VALUE)");
}

TEST(LaunchFileErrors, IncludeCycle) {
  ScratchDir dir("include-cycle");
  dir.write("b.launch.xml", "<launch>\n  <arg name=\"x\" default=\"1\"/>\n  <include file=\"a.launch.xml\"/>\n</launch>\n");
  std::string a = dir.write("a.launch.xml", "<launch>\n  <include file=\"b.launch.xml\"/>\n</launch>\n");
  RunResult run = run_launcher({a, "--dry-run"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("b.launch.xml:3: include: include cycle:"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("a.launch.xml:2: include: in the file included here"), std::string::npos) << run.output;
}

TEST(LaunchFileErrors, EveryErrorIsReported) {
  expect_rejected("several-errors",
                  "<launch>\n  <node name=\"x\" executable=\"nope1\"/>\n  <node name=\"y\" executable=\"nope2\"/>\n</launch>\n",
                  "bad.launch.xml:3: node: executable 'nope2'");
}

// The dry-run command line of one node, from "  command: ..." after "node NAME ".
std::string command_of(const std::string& output, const std::string& node) {
  size_t at = output.find("node " + node + " (");
  if (at == std::string::npos) return "";
  size_t start = output.find("command: ", at);
  return output.substr(start + 9, output.find('\n', start) - start - 9);
}

// A DOCTYPE is refused at its line before its declarations are read: an entity could otherwise put
// text (or a file's content) into an attribute, and libxml2's schema walk fails on entity nodes.
TEST(LaunchFileErrors, DoctypeIsRefused) {
  expect_rejected("doctype",
                  "<?xml version=\"1.0\"?>\n<!DOCTYPE launch [\n<!ENTITY n \"launch_fake_node\">\n]>\n"
                  "<launch>\n  <node name=\"x\" executable=\"&n;\"/>\n</launch>\n",
                  "bad.launch.xml:2: xml: a <!DOCTYPE> is not accepted");
}

TEST(LaunchFileErrors, UndefinedEntityIsNotASchemaInternalError) {
  ScratchDir dir("undefined-entity");
  RunResult run = run_launcher({dir.write("bad.launch.xml", "<launch>\n  <node name=\"&x;\" executable=\"a\"/>\n</launch>\n"),
                                "--dry-run"});
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("bad.launch.xml:2: xml: Entity 'x' not defined"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("xmlSchemaVDocWalk"), std::string::npos) << run.output;
}

// A huge attribute value is quoted abbreviated, on one line.
TEST(LaunchFileErrors, HugeValueIsAbbreviated) {
  ScratchDir dir("huge-value");
  const std::string huge(1000000, 'x');
  RunResult run = run_launcher({dir.write("bad.launch.xml", "<launch>\n  <node name=\"x\" executable=\"launch_fake_node\" "
                                                           "start_delay=\"" + huge + "\"/>\n</launch>\n"),
                                "--dry-run"});
  EXPECT_EQ(run.exit_code, 2) << run.output.substr(0, 2000);
  EXPECT_LT(run.output.size(), 1000u) << run.output.substr(0, 2000);
  EXPECT_NE(run.output.find("characters omitted"), std::string::npos) << run.output.substr(0, 2000);
}

TEST(LaunchFileErrors, DelaysAndRespawnsHaveRanges) {
  expect_rejected("delay-range",
                  "<launch>\n  <node name=\"x\" executable=\"launch_fake_node\" start_delay=\"1e30s\"/>\n</launch>\n",
                  "bad.launch.xml:2: node: start_delay=\"1e30s\": must be 0 s to 3600 s");
  expect_rejected("respawn-range",
                  "<launch>\n  <node name=\"x\" executable=\"launch_fake_node\" respawn_max=\"2147483647\"/>\n</launch>\n",
                  "respawn_max=\"2147483647\": expected an integer from 0 to 10000");
}

TEST(LaunchFileArgs, DefaultsAndOverrides) {
  ScratchDir dir("args");
  std::string file = dir.write("a.launch.xml",
                               "<launch>\n  <arg name=\"speed\" default=\"60kt\" doc=\"trim airspeed\"/>\n"
                               "  <arg name=\"label\" default=\"at $(arg speed)\"/>\n"
                               "  <node name=\"n\" executable=\"launch_fake_node\" args=\"--speed $(arg speed)\">\n"
                               "    <param name=\"label\" value=\"$(arg label)\"/>\n    <param name=\"flag\"/>\n"
                               "    <param name=\"never\" value=\"x\" if=\"false\"/>\n  </node>\n</launch>\n");
  RunResult defaults = run_launcher({file, "--dry-run"});
  ASSERT_EQ(defaults.exit_code, 0) << defaults.output;
  EXPECT_NE(command_of(defaults.output, "n").find("launch_fake_node --speed 60kt --label 'at 60kt' --flag"),
            std::string::npos) << defaults.output;
  EXPECT_EQ(command_of(defaults.output, "n").find("never"), std::string::npos);
  RunResult overridden = run_launcher({file, "speed:=80kt", "--dry-run"});
  ASSERT_EQ(overridden.exit_code, 0) << overridden.output;
  EXPECT_NE(command_of(overridden.output, "n").find("--speed 80kt --label 'at 80kt'"), std::string::npos)
      << overridden.output;
}

TEST(LaunchFileInclude, IncludedFileGetsItsOwnArgsAndDirname) {
  ScratchDir dir("include");
  dir.write("sub/pilot.launch.xml",
            "<launch>\n  <arg name=\"source\" default=\"trim\"/>\n"
            "  <node name=\"pilot\" executable=\"launch_fake_node\" args=\"--source $(arg source) --dir $(dirname)\"/>\n"
            "</launch>\n");
  std::string top = dir.write("top.launch.xml",
                              "<launch>\n  <arg name=\"pilot\" default=\"script\"/>\n"
                              "  <node name=\"first\" executable=\"launch_fake_node\"/>\n"
                              "  <include file=\"sub/pilot.launch.xml\">\n    <arg name=\"source\" value=\"$(arg pilot)\"/>\n"
                              "  </include>\n</launch>\n");
  RunResult run = run_launcher({top, "--dry-run", "pilot:=joystick"});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(command_of(run.output, "pilot").find("--source joystick --dir " + dir.file("sub")), std::string::npos)
      << run.output;
  EXPECT_LT(run.output.find("node first"), run.output.find("node pilot"));
  // An arg the included file does not declare is an error at the include.
  std::string wrong = dir.write("wrong.launch.xml",
                                "<launch>\n  <include file=\"sub/pilot.launch.xml\">\n"
                                "    <arg name=\"sauce\" value=\"x\"/>\n  </include>\n</launch>\n");
  RunResult bad = run_launcher({wrong, "--dry-run"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("wrong.launch.xml:2: include: unknown argument sauce:=x ("), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("wrong.launch.xml:2: include: in the file included here"), std::string::npos);
}

TEST(LaunchFileEnv, GlobalThenNodeEnvReachTheProcess) {
  ScratchDir dir("env");
  std::string file = dir.write("e.launch.xml",
                               "<launch>\n  <env name=\"HELIX_A\" value=\"global\"/>\n  <env name=\"HELIX_B\" value=\"global\"/>\n"
                               "  <node name=\"n\" executable=\"launch_fake_node\"\n"
                               "        args=\"--sleep 0 --print-env HELIX_A --print-env HELIX_B --print-env CYCLONEDDS_URI\">\n"
                               "    <env name=\"HELIX_B\" value=\"node $(env HELIX_TEST_OUTER)\"/>\n  </node>\n</launch>\n");
  RunResult run = run_launcher({file}, {}, {{"HELIX_TEST_OUTER", "outer"}, {"CYCLONEDDS_URI", ""}});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("[n] env HELIX_A=global"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("[n] env HELIX_B=node outer"), std::string::npos) << run.output;
  // CYCLONEDDS_URI defaults to the repository's loopback config...
  EXPECT_NE(run.output.find("[n] env CYCLONEDDS_URI=file://"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("/config/cyclonedds-local.xml"), std::string::npos) << run.output;
  // ...unless the user set one.
  RunResult user = run_launcher({file}, {}, {{"HELIX_TEST_OUTER", "x"}, {"CYCLONEDDS_URI", "file:///tmp/mine.xml"}});
  EXPECT_NE(user.output.find("[n] env CYCLONEDDS_URI=file:///tmp/mine.xml"), std::string::npos) << user.output;
}

TEST(LaunchFileArgs, ConditionsAndArgWords) {
  ScratchDir dir("conditions");
  std::string file = dir.write("c.launch.xml",
                               "<launch>\n  <arg name=\"pilot\" default=\"script\"/>\n"
                               "  <node name=\"n\" executable=\"launch_fake_node\" console=\"$(arg pilot) == keyboard\">\n"
                               "    <param name=\"device\" value=\"js0\" if=\"$(arg pilot) == joystick\"/>\n"
                               "    <arg value=\"--input 'a b' c\" if=\"$(arg pilot) == script\"/>\n"
                               "    <arg value=\"--not-keyboard\" unless=\"$(arg pilot) == keyboard\"/>\n  </node>\n"
                               "  <node name=\"m\" executable=\"launch_fake_node\" if=\"$(arg pilot) != script\"/>\n</launch>\n");
  RunResult script = run_launcher({file, "--dry-run"});
  ASSERT_EQ(script.exit_code, 0) << script.output;
  EXPECT_NE(command_of(script.output, "n").find("launch_fake_node --input 'a b' c --not-keyboard"), std::string::npos)
      << script.output;
  EXPECT_EQ(script.output.find("node m"), std::string::npos) << script.output;
  RunResult joystick = run_launcher({file, "--dry-run", "pilot:=joystick"});
  EXPECT_NE(command_of(joystick.output, "n").find("launch_fake_node --device js0 --not-keyboard"), std::string::npos)
      << joystick.output;
  EXPECT_NE(joystick.output.find("node m"), std::string::npos);
  RunResult keyboard = run_launcher({file, "--dry-run", "pilot:=keyboard"});
  EXPECT_NE(keyboard.output.find("node n (" + file + ":3) console"), std::string::npos) << keyboard.output;
  // A condition that is neither a boolean nor a comparison is an error with its line.
  expect_rejected("bad-condition",
                  "<launch>\n  <node name=\"n\" executable=\"launch_fake_node\" if=\"maybe so\"/>\n</launch>\n",
                  "bad.launch.xml:2: node: if=\"maybe so\": expected true, false, 1, 0, 'A == B' or 'A != B'");
}

// Stand-ins for the real nodes, first on PATH (only used while the real ones are not built in bin/).
std::string stub_nodes(const ScratchDir& dir) {
  for (const char* name : {"fdm_node", "pilot_input_node", "logger_node", "autopilot_node"}) {
    std::string path = dir.write(std::string("stubs/") + name, "#!/bin/sh\nexit 0\n");
    ::chmod(path.c_str(), 0755);
  }
  return dir.file("stubs") + ":" + std::getenv("PATH");
}

TEST(ShippedLaunchFiles, DesktopSessionUsesTheNodesOptions) {
  ScratchDir dir("desktop");
  std::string path = stub_nodes(dir);
  RunResult run = run_launcher({std::string(HELIX_SOURCE_DIR) + "/launch/desktop.launch.xml", "--dry-run",
                                "airspeed:=80kt", "duration:=7s", "output_dir:=/tmp/out"}, {}, {{"PATH", path}});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::string fdm = command_of(run.output, "fdm_node"), pilot = command_of(run.output, "pilot_input_node");
  EXPECT_NE(fdm.find("--config " + std::string(HELIX_SOURCE_DIR) + "/config/puma.xml --rate 100Hz "
                     "--integration-step auto --trim-airspeed 80kt --start air --duration 7s"), std::string::npos) << fdm;
  EXPECT_NE(pilot.find("--source script --config"), std::string::npos) << pilot;
  EXPECT_NE(pilot.find("--input doublet:longitudinal_cyclic:"), std::string::npos) << pilot;
  EXPECT_NE(pilot.find(" 3211:longitudinal_cyclic:"), std::string::npos) << pilot;
  EXPECT_NE(command_of(run.output, "logger_node").find("--output-dir /tmp/out"), std::string::npos) << run.output;
  EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n') > 0, true);
  EXPECT_NE(run.output.find("required"), std::string::npos);
}

// The ground start with the scripted take-off: the FDM on the pad, the pilot's take-off script instead of the
// doublet, and the autopilot engaged at the lift-off with the altitude profile; without takeoff no autopilot.
TEST(ShippedLaunchFiles, DesktopGroundStartWithTakeOff) {
  ScratchDir dir("desktop_ground");
  std::string path = stub_nodes(dir);
  RunResult run = run_launcher({std::string(HELIX_SOURCE_DIR) + "/launch/desktop.launch.xml", "--dry-run",
                                "start:=ground", "takeoff:=true"}, {}, {{"PATH", path}});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(command_of(run.output, "fdm_node").find("--start ground"), std::string::npos) << run.output;
  const std::string pilot = command_of(run.output, "pilot_input_node");
  EXPECT_NE(pilot.find("--input ramp:lateral_cyclic:"), std::string::npos) << pilot;
  EXPECT_NE(pilot.find(" ramp:collective:"), std::string::npos) << pilot;
  EXPECT_EQ(pilot.find("doublet"), std::string::npos) << pilot;
  const std::string autopilot = command_of(run.output, "autopilot_node");
  EXPECT_NE(autopilot.find("--engage lift-off --altitude-profile 0s:0m,"), std::string::npos) << run.output;
  EXPECT_LT(run.output.find("node pilot_input_node"), run.output.find("node autopilot_node"));

  RunResult plain = run_launcher({std::string(HELIX_SOURCE_DIR) + "/launch/desktop.launch.xml", "--dry-run",
                                  "start:=ground"}, {}, {{"PATH", path}});
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  EXPECT_EQ(plain.output.find("autopilot_node"), std::string::npos) << plain.output;
  EXPECT_NE(command_of(plain.output, "pilot_input_node").find("--input doublet:"), std::string::npos) << plain.output;
}

TEST(ShippedLaunchFiles, HeadlessIncludesDesktopWithScriptedPilot) {
  ScratchDir dir("headless");
  std::string path = stub_nodes(dir);
  RunResult run = run_launcher({std::string(HELIX_SOURCE_DIR) + "/launch/headless.launch.xml", "--dry-run",
                                "duration:=3s"}, {}, {{"PATH", path}});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(command_of(run.output, "fdm_node").find("--duration 3s"), std::string::npos) << run.output;
  EXPECT_NE(command_of(run.output, "pilot_input_node").find("--source script"), std::string::npos);
  EXPECT_LT(run.output.find("node logger_node"), run.output.find("node fdm_node")) << "logger first, stopped last";
  EXPECT_LT(run.output.find("node fdm_node"), run.output.find("node pilot_input_node"));
}

}  // namespace
}  // namespace helix::launch::test
