// Gains file: the shipped config loads; each error path gives file:line: gain[name]: message.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "helix/autopilot/gains.hpp"

namespace ha = helix::autopilot;

namespace {
std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}
}  // namespace

TEST(Gains, ShippedFileLoads) {
  const auto r = ha::load_gains(std::string(HELIX_SOURCE_DIR) + "/config/autopilot.xml");
  ASSERT_TRUE(r.errors.empty()) << r.errors.front();
  EXPECT_DOUBLE_EQ(r.gains.roll_frequency_rad_s, 3.0);
  EXPECT_NEAR(r.gains.attitude_limit_rad, 10.0 * M_PI / 180.0, 1e-15);
}

TEST(Gains, EveryErrorIsReportedWithFileAndLine) {
  const auto path = write_temp("bad_autopilot.xml",
                               "<autopilot>\n"
                               "<gain name=\"roll_frequency\" unit=\"m\"> 3 </gain>\n"
                               "<gain name=\"no_such_gain\" unit=\"-\"> 1 </gain>\n"
                               "<gain name=\"pitch_damping\"> 0.8 </gain>\n"
                               "<gain name=\"pitch_damping\" unit=\"-\"> 0.8 </gain>\n"
                               "<other/>\n"
                               "</autopilot>\n");
  const auto r = ha::load_gains(path);
  std::string all;
  for (const auto& e : r.errors) all += e + "\n";
  EXPECT_NE(all.find(path + ":2: gain[roll_frequency]:"), std::string::npos) << all;
  EXPECT_NE(all.find(path + ":3: gain[no_such_gain]: unknown gain name"), std::string::npos) << all;
  EXPECT_NE(all.find(path + ":4: gain[pitch_damping]:"), std::string::npos) << all;  // no unit
  EXPECT_NE(all.find(path + ":5: gain[pitch_damping]: given more than once"), std::string::npos) << all;
  EXPECT_NE(all.find(path + ":6: other: unknown element"), std::string::npos) << all;
  EXPECT_NE(all.find("gain 'handover_ramp' is missing"), std::string::npos) << all;
}

TEST(Gains, AbsurdValuesAreRefusedWithTheirLargestValue) {
  // A 1e9 rad/s loop flew (182 deg of attitude change, a 227 m climb) and exited 0.
  const auto path = write_temp("huge_autopilot.xml",
                               "<autopilot>\n"
                               "<gain name=\"roll_frequency\" unit=\"rad/s\"> 1e9 </gain>\n"
                               "<gain name=\"pitch_damping\" unit=\"-\"> 50 </gain>\n"
                               "<gain name=\"attitude_limit\" unit=\"deg\"> 90 </gain>\n"
                               "</autopilot>\n");
  const auto r = ha::load_gains(path);
  std::string all;
  for (const auto& e : r.errors) all += e + "\n";
  EXPECT_NE(all.find(path + ":2: gain[roll_frequency]: 1e+09 rad/s is above its largest value, 20 rad/s"), std::string::npos) << all;
  EXPECT_NE(all.find(path + ":3: gain[pitch_damping]: 50 is above its largest value, 5"), std::string::npos) << all;
  EXPECT_NE(all.find(path + ":4: gain[attitude_limit]: 90 deg is above its largest value, 60 deg"), std::string::npos) << all;
}

TEST(Gains, MalformedXmlIsAnError) {
  const auto r = ha::load_gains(write_temp("broken_autopilot.xml", "<autopilot>\n<gain name=\"x\">\n"));
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_NE(r.errors[0].find("broken_autopilot.xml:"), std::string::npos) << r.errors[0];
}
