// The desktop session's scripted take-off (launch/desktop.launch.xml, takeoff:=true) flown offline on the
// Puma: the launch file's pilot script from the ground trim until the lift-off, then hover hold along its
// altitude profile (hover 2 m up in ground effect, climb to 25 m, descent, landing), through model::rk4_step
// at the default step with the gear, brakes and crash limits of the model. The script and profile are read
// from the launch file, so this is the flight the session ships. Also the profile's parser and interpolation.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "helix/analysis/ground_start.hpp"
#include "helix/autopilot/closed_loop.hpp"
#include "helix/config/aircraft_config.hpp"

namespace ha = helix::autopilot;

namespace {

// A launch-file argument's default value.
std::string launch_default(const std::string& name) {
  std::ifstream f(std::string(HELIX_SOURCE_DIR) + "/launch/desktop.launch.xml");
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string text = ss.str();
  std::smatch m;
  EXPECT_TRUE(std::regex_search(text, m, std::regex("<arg name=\"" + name + "\"\\s+default=\"([^\"]*)\"")))
      << "launch/desktop.launch.xml: no default for " << name;
  return m.size() > 1 ? m[1].str() : std::string();
}

}  // namespace

TEST(AltitudeProfile, InterpolatesHoldsAndRejectsBadParts) {
  const ha::AltitudeProfile p = ha::parse_altitude_profile("0s:0m,4s:2m,10s:2m,20s:-4m");
  ASSERT_EQ(p.size(), 4u);
  EXPECT_DOUBLE_EQ(ha::profile_height(p, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(ha::profile_climb_rate(p, 2.0), 0.5);
  EXPECT_DOUBLE_EQ(ha::profile_height(p, 7.0), 2.0);
  EXPECT_DOUBLE_EQ(ha::profile_climb_rate(p, 7.0), 0.0);
  EXPECT_DOUBLE_EQ(ha::profile_height(p, 15.0), -1.0);
  EXPECT_DOUBLE_EQ(ha::profile_climb_rate(p, 15.0), -0.6);
  EXPECT_DOUBLE_EQ(ha::profile_height(p, 30.0), -4.0);  // the last height held
  EXPECT_DOUBLE_EQ(ha::profile_climb_rate(p, 30.0), 0.0);
  EXPECT_DOUBLE_EQ(ha::profile_height({}, 3.0), 0.0);
  EXPECT_NEAR(ha::profile_height(ha::parse_altitude_profile("0s:0ft,1min:100ft"), 30.0), 50 * 0.3048, 1e-12);
  for (const char* bad : {"0s:0m,", "0s", "0s:0m,0s:1m", "0s:0m,2s:1m,1s:2m", "0m:0s", "-1s:0m", "0s:1kg", "0s:nanm", "",
                          "0s:0m,1e7s:1m", "0s:1e300m", "0s:-21km"}) {
    EXPECT_THROW(ha::parse_altitude_profile(bad), std::invalid_argument) << bad;
  }
  try {
    ha::parse_altitude_profile("0s:0m,5s:2x");
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--altitude-profile: part '5s:2x'"), std::string::npos) << e.what();
  }
}

TEST(TakeOff, ShippedSessionScriptLiftsOffClimbsAndLandsOnTheGear) {
  const auto loaded = helix::config::load_aircraft(std::string(HELIX_SOURCE_DIR) + "/config/puma.xml");
  ASSERT_TRUE(loaded.config.has_value());
  const helix::model::Model model = helix::model::make_model(loaded.config->params);
  const ha::Gains gains = ha::load_gains(std::string(HELIX_SOURCE_DIR) + "/config/autopilot.xml").gains;
  const ha::Plan plan = ha::make_plan(model, {0.0, 5.0, 10.0}, 500.0, 2);
  const helix::analysis::TrimResult g = helix::analysis::ground_trim(model, {});
  ASSERT_TRUE(g.converged) << g.message;

  ha::Targets targets;
  targets.altitude_profile = ha::parse_altitude_profile(launch_default("altitude_profile"));
  double peak_m = 0.0;
  for (const auto& [t, h] : targets.altitude_profile) peak_m = std::max(peak_m, h);
  ha::TakeOffOptions o;
  o.duration_s = 75.0;
  std::istringstream script(launch_default("takeoff_script"));
  for (std::string spec; script >> spec;) o.pilot_script.push_back(helix::script::parse_input(spec));
  ASSERT_FALSE(o.pilot_script.empty());
  ha::Controller c(gains, plan, model.params.controls, targets);
  const ha::TakeOffResult r = ha::fly_take_off(model, g.x, g.u, c, o);
  std::printf("take-off: %s lift-off %.2f s, touchdown %.2f s at %.2f m/s, max height %.2f m, max attitude %.2f deg, "
              "%d contacts at the end, collective %.3f, speed %.3f m/s\n", r.ok ? "ok" : r.message.c_str(), r.lift_off_s,
              r.touchdown_s, r.touchdown_sink_mps, r.max_height_m, r.max_attitude_rad * 180 / M_PI, r.final_contacts,
              r.final_collective, r.final_speed_mps);
  ASSERT_TRUE(r.ok) << r.message;
  // The collective ramp (3 s to 7 s, to above the hover collective) lifts it off near its end (measured 6.94 s).
  EXPECT_GT(r.lift_off_s, 3.0);
  EXPECT_LT(r.lift_off_s, 8.0);
  // The climb reaches the profile's peak (above the lift-off point, which is just above the pad).
  EXPECT_GT(r.max_height_m, peak_m - 2.0);
  EXPECT_LT(r.max_height_m, peak_m + 3.0);
  EXPECT_LT(r.max_attitude_rad, 15.0 * M_PI / 180.0);
  // Down on the gear, not through it: a touchdown below the crash sink rate, every contact on the ground at rest.
  EXPECT_GT(r.touchdown_s, r.lift_off_s + 40.0);
  EXPECT_LT(r.touchdown_sink_mps, model.params.ground.crash.sink_rate_mps);
  EXPECT_TRUE(r.ends_on_ground);
  EXPECT_EQ(r.final_contacts, model.layout.contact_count);
  EXPECT_LT(r.final_speed_mps, 0.5);
}
