// Names of the flat state vector (state_names.hpp): every entry of every shipped configuration is named,
// once, with a unit; the Peters-He names follow the harmonics the model itself tabulates.
#include "puma_fixture.hpp"

#include "helix/analysis/linearize.hpp"
#include "helix/analysis/state_names.hpp"
#include "helix/model/inflow.hpp"

#include <gtest/gtest.h>

#include <set>

namespace helix::analysis {
namespace {

using testing::config_model;

void expect_complete(const model::Model& m, const std::string& what) {
  const std::vector<StateEntry> e = state_entries(m);
  ASSERT_EQ(static_cast<int>(e.size()), m.layout.size) << what;
  std::set<std::string> seen;
  for (size_t i = 0; i < e.size(); ++i) {
    // The fallback "x<i>" / "?" marks an entry no slice of the layout names: a state added to StateLayout
    // without a name in state_names.cpp.
    EXPECT_NE(e[i].unit, "?") << what << ": state " << i << " (" << e[i].name << ") has no name";
    EXPECT_TRUE(seen.insert(e[i].name).second) << what << ": '" << e[i].name << "' twice";
  }
}

TEST(StateNames, EveryEntryOfEveryConfigurationIsNamedOnce) {
  for (const char* c : {"puma.xml", "puma_us.xml", "bo105.xml", "tandem.xml", "validation/puma_helisim.xml",
                        "validation/bo105_helisim.xml"})
    expect_complete(config_model(c), c);
}

TEST(StateNames, PumaLayout) {
  const model::Model& m = config_model("puma.xml");
  const std::vector<StateEntry> e = state_entries(m);
  EXPECT_EQ(e[model::StateLayout::kVelocity].name, "u");
  EXPECT_EQ(e[model::StateLayout::kVelocity].unit, "m/s");
  EXPECT_EQ(e[model::StateLayout::kRates + 1].name, "q");
  EXPECT_EQ(e[model::StateLayout::kQuaternion].name, "q_w");
  const auto& sl = m.layout.rotors[0];
  EXPECT_EQ(e[static_cast<size_t>(sl.flap + 1)].name, "beta_1c[main]");
  EXPECT_EQ(e[static_cast<size_t>(sl.flap + 4)].unit, "rad/s");
  EXPECT_EQ(e[static_cast<size_t>(sl.inflow + 2)].name, "lambda_1s[main]");
  EXPECT_EQ(e[static_cast<size_t>(m.layout.tail_inflow[0])].name, "lambda_0T[tail]");
}

// Peters-He: the harmonic m in each name equals the model's own table (PetersHeTable::harmonic), and the
// cosine/sine split its sine_partner pairing, for several truncations.
TEST(StateNames, PetersHeNamesFollowTheModelsHarmonics) {
  for (int M : {2, 3, 4}) {
    model::Params p = config_model("puma.xml").params;
    p.rotors[0].inflow.kind = model::InflowKind::PetersHe;
    p.rotors[0].inflow.max_harmonic = M;
    p.rotors[0].inflow.max_radial_order = M + 1;
    p.rotors[0].inflow.state_count = model::inflow_state_count(p.rotors[0].inflow);
    const model::Model m = model::make_model(p);
    expect_complete(m, "Peters-He M = " + std::to_string(M));
    const model::PetersHeTable t = model::make_peters_he_table(p.rotors[0].inflow);
    const std::vector<std::string> names = inflow_state_names(p.rotors[0].inflow, t.states);
    ASSERT_EQ(static_cast<int>(names.size()), t.states);
    for (int i = 0; i < t.states; ++i) {
      const std::string& n = names[static_cast<size_t>(i)];
      EXPECT_EQ(n.substr(n.find('^') + 1), std::to_string(t.harmonic[static_cast<size_t>(i)])) << n;
      if (t.sine_partner[static_cast<size_t>(i)] >= 0) {
        EXPECT_EQ(n.rfind("alpha_", 0), 0u) << n;
        const std::string& s = names[static_cast<size_t>(t.sine_partner[static_cast<size_t>(i)])];
        EXPECT_EQ(s, "beta_" + n.substr(6)) << n;
      }
    }
    EXPECT_EQ(names[0], "alpha_1^0");
  }
}

// The full-order linear model names its rotor states with the same names.
TEST(StateNames, FullOrderLinearModelUsesThem) {
  const model::Model& m = config_model("puma.xml");
  FlightCondition fc;
  fc.airspeed_mps = 30.0;
  LinearizeOptions o;
  o.full_order = true;
  const LinearModel lm = linearize(m, trim(m, fc), o);
  const std::vector<StateEntry> e = state_entries(m);
  ASSERT_EQ(lm.states.size(), lm.state_units.size());
  EXPECT_EQ(lm.states[9], e[static_cast<size_t>(m.layout.rotors[0].flap)].name);
  // Then the inflow, the tail rotor's inflow and the drive train (the governor's integrator last); no contact
  // states about a trim in the air.
  EXPECT_EQ(lm.states[18], "lambda_0T[tail]");
  EXPECT_EQ(lm.states.back(), "governor");
  EXPECT_EQ(lm.state_units[3], "rad");
}

}  // namespace
}  // namespace helix::analysis
