// The input-script grammar and evaluator of the pilot node and helix-analyze simulate
// (helix/common/input_script.hpp): each shape at given script times against its closed form (Tischler &
// Remple ch. 5), sums over inputs, the end of a script, and one malformed spec per parser error.
#include "helix/common/input_script.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace helix::script {
namespace {

constexpr double kExact = 1e-12;  // closed forms of a few operations

double at(const std::string& spec, double t) { return evaluate(parse_input(spec), t); }

TEST(Script, StepWithAndWithoutWidth) {
  const std::string s = "step:longitudinal_cyclic:amp=0.05:start=1s:width=2s";
  EXPECT_EQ(parse_input(s).control, Control::LongitudinalCyclic);
  EXPECT_EQ(at(s, 0.999), 0.0);
  EXPECT_EQ(at(s, 1.0), 0.05);
  EXPECT_EQ(at(s, 2.999), 0.05);
  EXPECT_EQ(at(s, 3.0), 0.0);
  EXPECT_EQ(at("step:collective:amp=-0.02:start=500ms", 1000.0), -0.02);
}

TEST(Script, DoubletIsPlusThenMinus) {
  const std::string s = "doublet:lateral_cyclic:amp=0.1:start=1s:width=0.5s";
  EXPECT_EQ(at(s, 0.9), 0.0);
  EXPECT_EQ(at(s, 1.2), 0.1);
  EXPECT_EQ(at(s, 1.7), -0.1);
  EXPECT_EQ(at(s, 2.0), 0.0);
}

TEST(Script, Input3211HasThreeTwoOneOneUnitWidths) {
  const std::string s = "3211:pedal:amp=0.1:start=0s:width=1s";
  const double expected[] = {0.1, 0.1, 0.1, -0.1, -0.1, 0.1, -0.1, 0.0, 0.0};
  for (int k = 0; k < 9; ++k) EXPECT_EQ(at(s, k + 0.5), expected[k]) << "t = " << k + 0.5;
  EXPECT_EQ(end_s({parse_input(s)}), 7.0);
}

TEST(Script, LinearSweepPhaseAndZeroCrossings) {
  const std::string s = "sweep:collective:amp=0.2:f0=0.1Hz:f1=2Hz:start=1s:duration=10s";
  // First peak where the phase 2 pi (f0 tau + (f1 - f0) tau^2 / 2T) = pi/2: 0.095 tau^2 + 0.1 tau - 0.25 = 0.
  const double tau_peak = (-0.1 + std::sqrt(0.01 + 4 * 0.095 * 0.25)) / (2 * 0.095);
  EXPECT_NEAR(at(s, 1.0 + tau_peak), 0.2, kExact);
  EXPECT_EQ(at(s, 0.5), 0.0);
  EXPECT_EQ(at(s, 11.0), 0.0);
  // f0 T + (f1 - f0) T / 2 = 10.5 cycles: 20 sign changes strictly inside the sweep.
  int changes = 0;
  double prev = at(s, 1.0005);
  for (double t = 1.001; t < 11.0; t += 0.001) {
    const double v = at(s, t);
    changes += (v * prev < 0.0);
    prev = v;
  }
  EXPECT_EQ(changes, 20);
}

TEST(Script, SeveralInputsSum) {
  const std::vector<Input> inputs = {parse_input("step:pedal:amp=0.1:start=0s"),
                                     parse_input("doublet:pedal:amp=0.05:start=1s:width=1s"),
                                     parse_input("step:collective:amp=0.02:start=0s")};
  const Controls c = offsets(inputs, 1.5);
  EXPECT_NEAR(c[Control::Pedal], 0.15, kExact);
  EXPECT_NEAR(c[Control::Collective], 0.02, kExact);
  EXPECT_NEAR(offsets(inputs, 2.5)[Control::Pedal], 0.05, kExact);
  EXPECT_EQ(offsets(inputs, 2.5)[Control::LateralCyclic], 0.0);
}

// The latest end over the inputs: step start + width (start alone without width), doublet 2 widths,
// 3211 7 widths, sweep its duration.
TEST(Script, EndIsTheLatestEndOfAnyInput) {
  EXPECT_EQ(end_s({}), 0.0);
  EXPECT_EQ(end_s({parse_input("step:pedal:amp=1:start=2s")}), 2.0);
  EXPECT_EQ(end_s({parse_input("step:pedal:amp=1:start=2s:width=1s")}), 3.0);
  EXPECT_EQ(end_s({parse_input("doublet:pedal:amp=1:start=1s:width=2s")}), 5.0);
  EXPECT_EQ(end_s({parse_input("sweep:pedal:amp=1:f0=1Hz:f1=2Hz:start=1s:duration=20s"),
                   parse_input("3211:collective:amp=1:start=0s:width=1s")}),
            21.0);
}

// Controls are named as on the wire, or with the config's "pilot_" prefix.
TEST(Script, ControlNamesWithOrWithoutTheConfigPrefix) {
  EXPECT_EQ(parse_input("step:pilot_pedal:amp=1:start=0s").control, Control::Pedal);
  EXPECT_EQ(parse_input("step:collective:amp=1:start=0s").control, Control::Collective);
  EXPECT_EQ(parse_input("step:lateral_cyclic:amp=1:start=0s").control, Control::LateralCyclic);
}

// The message of parsing `spec`, which must fail.
std::string error_of(const std::string& spec) {
  try {
    parse_input(spec);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Script, MalformedSpecsNameTheOffendingPart) {
  EXPECT_EQ(error_of("step:longitudinal_cyclic:amp=0.05:start=1s:wdth=2s"),
            "--input 'step:longitudinal_cyclic:amp=0.05:start=1s:wdth=2s': part 'wdth=2s': unknown key wdth for step "
            "(expected amp, start, width (optional))");
  EXPECT_NE(error_of("sine:pedal:amp=1:start=0s").find("part 'sine': unknown input shape"), std::string::npos);
  EXPECT_NE(error_of("step:yaw:amp=1:start=0s").find("part 'yaw': unknown control"), std::string::npos);
  EXPECT_NE(error_of("step:pedal:amp=1:start=1").find("part 'start=1'"), std::string::npos);
  EXPECT_NE(error_of("sweep:pedal:amp=1:f0=0.1Hz:f1=1s:start=0s:duration=5s").find("part 'f1=1s'"), std::string::npos);
  EXPECT_NE(error_of("doublet:pedal:amp=1:start=0s").find("missing key width"), std::string::npos);
  EXPECT_NE(error_of("3211:pedal:amp=1:start=0s:width=-1s").find("width must be positive"), std::string::npos);
  EXPECT_NE(error_of("step:pedal:amp").find("part 'amp': expected key=value"), std::string::npos);
  EXPECT_NE(error_of("step").find("expected SHAPE:CONTROL"), std::string::npos);
}

// The rest of the parser's rules: each key once, every required key, a key only for the shapes that take
// it, a start that is not before the script, finite values, positive frequencies and durations.
TEST(Script, EveryRuleOfTheGrammarIsAnError) {
  EXPECT_EQ(error_of("step:pedal:amp=1:start=0s:amp=2"),
            "--input 'step:pedal:amp=1:start=0s:amp=2': part 'amp=2': key amp given twice");
  EXPECT_NE(error_of("step:pedal:start=0s").find("missing key amp (expected amp, start, width (optional))"), std::string::npos);
  EXPECT_NE(error_of("step:pedal:amp=1").find("missing key start"), std::string::npos);
  EXPECT_NE(error_of("doublet:pedal:amp=1:start=0s:width=1s:f0=1Hz").find("unknown key f0 for doublet (expected amp, start, width)"),
            std::string::npos);
  EXPECT_NE(error_of("step:pedal:amp=1:start=-1s").find("part 'start=-1s': start must not be negative"), std::string::npos);
  EXPECT_NE(error_of("step:pedal:amp=inf:start=0s").find("part 'amp=inf': must be finite"), std::string::npos);
  EXPECT_EQ(error_of("step:collective:amp=1e300:start=1s"),
            "--input 'step:collective:amp=1e300:start=1s': part 'amp=1e300': amp is beyond the full travel of any "
            "control (|amp| <= 20 pilot units, the widest range -10 to 10)");
  EXPECT_EQ(error_of("step:pedal:amp=-20:start=1s"), "(no error)");
  EXPECT_NE(error_of("sweep:pedal:amp=1:f0=0Hz:f1=1Hz:start=0s:duration=5s").find("f0 must be positive"), std::string::npos);
  EXPECT_NE(error_of("sweep:pedal:amp=1:f0=1Hz:f1=1Hz:start=0s:duration=0s").find("duration must be positive"),
            std::string::npos);
  EXPECT_NE(error_of("sine:pedal:amp=1:start=0s").find("(expected step, ramp, doublet, 3211, sweep, engine_failure or engine_restart)"),
            std::string::npos);
  EXPECT_NE(error_of("engine_failure:start=1s:engine=1.5").find("engine must be a whole number"), std::string::npos);
  EXPECT_NE(error_of("engine_failure:start=1s:engine=0").find("engine must be positive"), std::string::npos);
  EXPECT_NE(error_of("engine_failure:amp=1:start=1s").find("unknown key amp for engine_failure (expected start, engine (optional))"),
            std::string::npos);
  EXPECT_NE(error_of("step:yaw:amp=1:start=0s").find("(expected one of collective, lateral_cyclic, longitudinal_cyclic, pedal)"),
            std::string::npos);
}

// Ramp: 0 at its start, A at start + width, held after.
TEST(Script, RampRisesLinearlyThenHolds) {
  const Input r = parse_input("ramp:collective:amp=0.4:start=1s:width=2s");
  EXPECT_EQ(evaluate(r, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(evaluate(r, 2.0), 0.2);
  EXPECT_DOUBLE_EQ(evaluate(r, 3.0), 0.4);
  EXPECT_DOUBLE_EQ(evaluate(r, 10.0), 0.4);
  EXPECT_EQ(end_s({r}), 3.0);
}

// Engine events act on no control; the latest event at or before t decides, per engine or for all.
TEST(Script, EngineEventsDecideWhichEnginesRun) {
  const std::vector<Input> in = {parse_input("engine_failure:start=10s"), parse_input("engine_restart:start=20s:engine=2"),
                                 parse_input("step:collective:amp=0.1:start=0s")};
  EXPECT_FALSE(in[0].control.has_value());
  EXPECT_EQ(offsets(in, 15.0)[Control::Collective], 0.1);
  EXPECT_TRUE(has_engine_events(in));
  EXPECT_FALSE(has_engine_events({in[2]}));
  for (int engine : {0, 1}) EXPECT_TRUE(engine_running(in, engine, 9.99)) << engine;
  for (int engine : {0, 1}) EXPECT_FALSE(engine_running(in, engine, 10.0)) << engine;
  EXPECT_FALSE(engine_running(in, 0, 25.0));
  EXPECT_TRUE(engine_running(in, 1, 20.0));
}

// The --input help comes from the same tables as the parser: every shape with its keys, every control.
TEST(Script, HelpListsTheGrammar) {
  const std::string help = input_help();
  EXPECT_NE(help.find("step:CONTROL:amp=A:start=T[:width=W]"), std::string::npos) << help;
  EXPECT_NE(help.find("doublet:CONTROL:amp=A:start=T:width=W"), std::string::npos) << help;
  EXPECT_NE(help.find("3211:CONTROL:amp=A:start=T:width=W"), std::string::npos) << help;
  EXPECT_NE(help.find("sweep:CONTROL:amp=A:f0=F0:f1=F1:start=T:duration=D"), std::string::npos) << help;
  EXPECT_NE(help.find("ramp:CONTROL:amp=A:start=T:width=W"), std::string::npos) << help;
  EXPECT_NE(help.find("engine_failure:start=T[:engine=N]"), std::string::npos) << help;
  EXPECT_NE(help.find("CONTROL = collective | lateral_cyclic | longitudinal_cyclic | pedal"), std::string::npos) << help;
}

}  // namespace
}  // namespace helix::script
