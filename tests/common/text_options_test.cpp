// Numbers from text (finite and normal only), abbreviated one-line messages and range-checked
// command-line values (text.hpp, options.hpp).
#include "helix/common/options.hpp"
#include "helix/common/text.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace {

using helix::options::Range;
using helix::units::Kind;

// The message of the std::invalid_argument that `f` throws ("" when it throws none).
template <typename F>
std::string error_of(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ParseReal, AcceptsFiniteNormalNumbersAndZero) {
  EXPECT_EQ(helix::text::parse_real(" 7.5 ").value, 7.5);
  EXPECT_EQ(helix::text::parse_real("-0").value, 0.0);
  EXPECT_EQ(helix::text::parse_real("2.2250738585072014e-308").value, 2.2250738585072014e-308);  // smallest normal
  EXPECT_EQ(helix::text::parse_real("1e308").value, 1e308);
}

TEST(ParseReal, RefusesDenormalsNanInfinityAndOutOfRange) {
  EXPECT_NE(helix::text::parse_real("1e-320").error.find("'1e-320' is a denormal number"), std::string::npos);
  EXPECT_NE(helix::text::parse_real("4.9e-324").error.find("denormal"), std::string::npos);
  EXPECT_NE(helix::text::parse_real("nan").error.find("not a number (NaN)"), std::string::npos);
  EXPECT_NE(helix::text::parse_real("-inf").error.find("not finite"), std::string::npos);
  EXPECT_NE(helix::text::parse_real("1e400").error.find("beyond the range of a double"), std::string::npos);
  EXPECT_NE(helix::text::parse_real("1e-400").error.find("underflows to zero"), std::string::npos);
  EXPECT_NE(helix::text::parse_real("7.5x").error.find("'7.5x' is not a number"), std::string::npos);
  EXPECT_FALSE(helix::text::parse_real("").ok());
  EXPECT_FALSE(helix::text::is_regular(1e-320));
  EXPECT_TRUE(helix::text::is_regular(0.0));
}

TEST(Abbreviate, KeepsStartAndEndAndSaysHowMuchIsLeftOut) {
  const std::string huge = "start" + std::string(10'000'000, 'x') + "end";
  const std::string a = helix::text::abbreviate(huge);
  EXPECT_LT(a.size(), 120u);
  EXPECT_EQ(a.rfind("start", 0), 0u);
  EXPECT_EQ(a.substr(a.size() - 3), "end");
  EXPECT_NE(a.find("characters omitted"), std::string::npos) << a;
  EXPECT_EQ(helix::text::abbreviate("short"), "short");
  EXPECT_EQ(helix::text::abbreviate("a\nb\tc"), "a b c");
}

TEST(OneLine, JoinsLinesOfAMessage) {
  EXPECT_EQ(helix::text::one_line("Input is not proper UTF-8\nBytes: 0xFF 0x53\n"), "Input is not proper UTF-8; Bytes: 0xFF 0x53");
}

TEST(Options, OptionNamesHaveTwoDashes) {
  EXPECT_EQ(helix::options::option_name("rate"), "--rate");
  EXPECT_EQ(helix::options::option_name("--rate"), "--rate");
  EXPECT_EQ(helix::options::option_name("----rate"), "--rate");
  EXPECT_EQ(error_of([] { helix::units::quantity_or_throw("--rate", "1x", {Kind::Frequency}); }).rfind("--rate: ", 0), 0u);
}

TEST(Options, QuantityWithinItsRange) {
  EXPECT_EQ(helix::options::quantity("rate", "100Hz", helix::options::kRate), 100.0);
  EXPECT_EQ(helix::options::quantity("rate", "10kHz", helix::options::kRate), 1e4);
  EXPECT_EQ(error_of([] { helix::options::quantity("rate", "1e9Hz", helix::options::kRate); }),
            "--rate: '1e9Hz' = 1e+09 Hz is outside 1 Hz to 10000 Hz");
  EXPECT_NE(error_of([] { helix::options::quantity("rate", "1e-9Hz", helix::options::kRate); }).find("outside"),
            std::string::npos);
  EXPECT_NE(error_of([] { helix::options::quantity("rate", "nanHz", helix::options::kRate); }).find("NaN"),
            std::string::npos);
}

TEST(Options, ZeroMeansOffAndInfinity) {
  EXPECT_EQ(helix::options::quantity("duration", "0s", helix::options::kRunDuration), 0.0);
  EXPECT_EQ(helix::options::quantity("duration", "10s", helix::options::kRunDuration), 10.0);
  EXPECT_EQ(error_of([] { helix::options::quantity("duration", "-1s", helix::options::kRunDuration); }),
            "--duration: '-1s' = -1 s is outside 0 s (off) or 0.001 s to 1e+06 s");
  EXPECT_TRUE(std::isinf(helix::options::quantity("turn-radius", "inf", helix::options::kTurnRadius)));
  EXPECT_TRUE(std::isinf(helix::options::quantity("turn-radius", "inf m", helix::options::kTurnRadius)));
  EXPECT_FALSE(error_of([] { helix::options::quantity("rate", "inf", helix::options::kRate); }).empty());
}

TEST(Options, ExcludedBoundsAndAngles) {
  EXPECT_NE(error_of([] { helix::options::quantity("fpa", "90deg", helix::options::kFlightPathAngle); })
                .find("above -90 deg and below 90 deg"),
            std::string::npos);
  EXPECT_NEAR(helix::options::quantity("fpa", "89deg", helix::options::kFlightPathAngle), 89 * M_PI / 180, 1e-15);
}

TEST(Options, IntegersAndPlainNumbers) {
  EXPECT_EQ(helix::options::integer("domain", 232, helix::options::kDomainId), 232);
  EXPECT_EQ(error_of([] { helix::options::integer("domain", 233, helix::options::kDomainId); }),
            "--domain: 233 is outside 0 to 232");
  const Range factor{Kind::Dimensionless, 0.01, 1000.0, true};
  EXPECT_EQ(helix::options::number("realtime-factor", 0.0, factor), 0.0);
  EXPECT_FALSE(error_of([] { helix::options::number("x", std::nan(""), Range{Kind::Dimensionless, 0, 1}); }).empty());
}

}  // namespace
