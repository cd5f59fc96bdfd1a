// The validation against Padfield's Helisim (validation.hpp, docs/validation.md): the reference reader's
// checks, the conversions and pairing, and the regression floor of the Helisim Puma development set.
#include "puma_fixture.hpp"

#include "helix/analysis/validation.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace helix::analysis {
namespace {

using testing::config_model;

const std::string kReference = std::string(HELIX_SOURCE_DIR) + "/config/validation/helisim_puma_linear.json";

// Writes `text` to a temporary file and returns its path.
std::string temp_file(const std::string& name, const std::string& text) {
  const std::filesystem::path p = std::filesystem::temp_directory_path() / ("helix_validation_" + name);
  std::ofstream(p) << text;
  return p.string();
}

// A small reference: 2 states, 1 input, one airspeed.
std::string small_reference(const std::string& airspeeds = "[0]", const std::string& models =
                                R"({"0": {"A": [[1, 2], [3, 4]], "B": [[5], [6]]}})") {
  return R"({
  "meta": {
    "state_order": ["u", "w"],
    "input_order": ["theta_0"],
    "airspeeds_kt": )" + airspeeds + R"(
  },
  "models": )" + models + "\n}\n";
}

void expect_error(const std::string& name, const std::string& text, const std::string& where, const std::string& what) {
  const std::string path = temp_file(name, text);
  try {
    read_reference(path);
    ADD_FAILURE() << "accepted " << name;
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(path + ":", 0), 0u) << m;
    EXPECT_NE(m.find(where), std::string::npos) << m;
    EXPECT_NE(m.find(what), std::string::npos) << m;
  }
}

TEST(Reference, ReadsTheShippedHelisimPuma) {
  const ReferenceSet r = read_reference(kReference);
  ASSERT_EQ(r.models.size(), 4u);
  EXPECT_EQ(r.states, (std::vector<std::string>{"u", "w", "q", "theta", "v", "p", "phi", "r"}));
  EXPECT_EQ(r.inputs, (std::vector<std::string>{"theta_0", "theta_1s", "theta_1c", "theta_0T"}));
  EXPECT_TRUE(r.tail_collective_positive_side_force);
  EXPECT_EQ(r.models[2].airspeed_kt, 80.0);
  EXPECT_DOUBLE_EQ(r.models[2].A(4, 4), -0.1367);  // Yv at 80 kt
  EXPECT_NE(r.source.find("Padfield"), std::string::npos);
}

TEST(Reference, BadFilesSayWhereAndWhat) {
  expect_error("missing_speed.json", small_reference("[0, 40]"), ":5: models", "no model for airspeed 40 kt");
  expect_error("rows.json", small_reference("[0]", R"({"0": {"A": [[1, 2]], "B": [[5], [6]]}})"), "models/0/A",
               "expected 2 rows");
  expect_error("cols.json", small_reference("[0]", R"({"0": {"A": [[1, 2], [3]], "B": [[5], [6]]}})"),
               "models/0/A[1]", "expected 2 numbers");
  expect_error("nan.json", small_reference("[0]", R"({"0": {"A": [[1, "x"], [3, 4]], "B": [[5], [6]]}})"),
               "models/0/A[0][1]", "not a finite number");
  std::string unknown = small_reference();
  unknown.replace(unknown.find("\"w\""), 3, "\"zz\"");
  expect_error("state.json", unknown, "meta/state_order", "unknown name \"zz\"");
  expect_error("syntax.json", "{\n \"meta\": {\n  \"state_order\": [,\n}", ":3: json", "not valid JSON");
  expect_error("no_meta.json", "{}", "meta", "missing object");
  EXPECT_THROW(read_reference("/nonexistent/ref.json"), std::invalid_argument);
}

TEST(Validation, DerivativeNamesFollowTheForceAndMomentLetters) {
  EXPECT_EQ(derivative_name("u", "u", false), "Xu");
  EXPECT_EQ(derivative_name("r", "v", false), "Nv");
  EXPECT_EQ(derivative_name("q", "theta_1s", true), "M_theta_1s");
  EXPECT_EQ(derivative_name("theta", "q", false), "theta_dot_q");
  DerivativeComparison d{"Xu", -0.012, -0.010, true};
  EXPECT_TRUE(d.agrees());  // ratio 1.2
  d.helix = -0.0126;
  EXPECT_FALSE(d.agrees());  // ratio 1.26
  d.helix = 0.010;
  EXPECT_FALSE(d.agrees());  // wrong sign
}

TEST(Validation, EigenvaluesArePairedOneToOne) {
  Eigen::VectorXcd ref(4), helix(4);
  ref << std::complex<double>(-1, 1), std::complex<double>(-1, -1), -0.2, -3.0;
  helix << -2.9, std::complex<double>(-0.9, -1.1), -0.25, std::complex<double>(-0.9, 1.1);
  EXPECT_EQ(pair_eigenvalues(ref, helix), (std::vector<int>{3, 1, 2, 0}));
}

// A spring-mass-damper x'' + c x' + k x = 0 in states (w, q) = (x, x'): A = [[0, 1], [-k, -c]], eigenvalues
// -c/2 +- i sqrt(k - c^2/4). Helix's c = 1, k = 4; the reference's c = 2, k = 9 (eigenvalue -1 + i sqrt 8).
// With the reference's k alone: -0.5 + i sqrt 8.75, 0.517 from it; with its c alone: -1 + i sqrt 3, 1.096.
TEST(Validation, SubstitutionsFollowTheModeAndRankByDistance) {
  MatX A_helix(2, 2), A_reference(2, 2);
  A_helix << 0.0, 1.0, -4.0, -1.0;
  A_reference << 0.0, 1.0, -9.0, -2.0;
  const std::complex<double> helix(-0.5, std::sqrt(3.75)), reference(-1.0, std::sqrt(8.0));
  const std::vector<std::string> states{"w", "q"};
  const std::vector<Substitution> s = closest_substitutions(A_helix, A_reference, helix, reference, 3, states);
  ASSERT_EQ(s.size(), 2u);  // the two entries that differ
  EXPECT_EQ(s[0].derivative, "Mw");
  EXPECT_NEAR(s[0].helix.real(), -0.5, 1e-12);
  EXPECT_NEAR(s[0].helix.imag(), std::sqrt(8.75), 1e-12);
  EXPECT_NEAR(s[0].distance, std::abs(std::complex<double>(-0.5, std::sqrt(8.75)) - reference), 1e-12);
  EXPECT_EQ(s[1].derivative, "Mq");
  EXPECT_NEAR(s[1].helix.real(), -1.0, 1e-12);
  EXPECT_NEAR(s[1].helix.imag(), std::sqrt(3.0), 1e-12);
  EXPECT_LT(s[0].distance, s[1].distance);
  EXPECT_EQ(closest_substitutions(A_helix, A_reference, helix, reference, 1, states).size(), 1u);
  EXPECT_TRUE(closest_substitutions(A_helix, MatX::Zero(3, 3), helix, reference, 3, states).empty());
}

// The unmatched modes of the development set carry their closest substitutions, matched modes none.
TEST(Validation, UnmatchedModesNameTheDerivativesThatSeparateThem) {
  const model::Model& m = config_model("validation/puma_helisim.xml");
  const ReferenceSet ref = read_reference(kReference);
  int unmatched = 0;
  for (std::size_t i = 0; i < ref.models.size(); ++i) {
    const ValidationPoint p = validate_point(m, ref, i);
    ASSERT_TRUE(p.converged);
    for (const ModePair& mp : p.modes) {
      if (mp.matched) {
        EXPECT_TRUE(mp.closest_substitutions.empty());
        continue;
      }
      ++unmatched;
      ASSERT_EQ(mp.closest_substitutions.size(), static_cast<std::size_t>(kSubstitutionsShown)) << mp.mode;
      for (std::size_t k = 1; k < mp.closest_substitutions.size(); ++k)
        EXPECT_LE(mp.closest_substitutions[k - 1].distance, mp.closest_substitutions[k].distance);
    }
  }
  EXPECT_GT(unmatched, 0);
}

// The development set (Helisim Puma, 0 40 80 120 kt). Regression floor, per airspeed: the key
// derivatives and modes that agree today (docs/validation.md gives every value). A physics change that
// loses one of them fails here and must say why in docs/validation.md.
TEST(Validation, HelisimPumaDevelopmentSetHoldsItsAgreement) {
  const model::Model& m = config_model("validation/puma_helisim.xml");
  const ReferenceSet ref = read_reference(kReference);
  const int key_floor[] = {12, 11, 14, 14};    // of 14 key derivatives within 25 % with the right sign
  const int mode_floor[] = {2, 3, 4, 3};       // of 5 reference modes matched
  int key = 0, modes = 0;
  for (std::size_t i = 0; i < ref.models.size(); ++i) {
    const ValidationPoint p = validate_point(m, ref, i);
    ASSERT_TRUE(p.converged) << p.airspeed_kt << " kt: " << p.message;
    std::string report;
    for (const DerivativeComparison& d : p.derivatives)
      if (d.key) report += d.name + " " + std::to_string(d.helix) + " / " + std::to_string(d.reference) + (d.agrees() ? "\n" : "  DIFFERS\n");
    EXPECT_GE(p.key_agree, key_floor[i]) << p.airspeed_kt << " kt\n" << report;
    EXPECT_GE(p.modes_matched, mode_floor[i]) << p.airspeed_kt << " kt";
    key += p.key_agree;
    modes += p.modes_matched;
  }
  // The validation target: at least 90 % of the 56 key derivatives.
  EXPECT_GE(key, 51);
  EXPECT_GE(modes, 12);
}

// Helisim's hover has one unstable oscillation; Helix's must be unstable too (its frequency and growth are
// in docs/validation.md: 0.14 +- 0.38i against 0.28 +- 0.50i, outside the 0.15 rad/s of a match).
TEST(Validation, TheHoverOscillationIsUnstableAsInHelisim) {
  const model::Model& m = config_model("validation/puma_helisim.xml");
  const ReferenceSet ref = read_reference(kReference);
  const ValidationPoint p = validate_point(m, ref, 0);
  int unstable_oscillations = 0;
  for (const ModePair& mp : p.modes)
    if (mp.reference.real() > 0.0 && mp.reference.imag() > 0.0) {
      EXPECT_GT(mp.helix.real(), 0.0) << mp.mode << " helix " << mp.helix << " reference " << mp.reference;
      EXPECT_GT(mp.helix.imag(), 0.0) << mp.mode;
      ++unstable_oscillations;
    }
  EXPECT_EQ(unstable_oscillations, 1);
}

TEST(Validation, TheTailCollectiveFollowsPadfieldsSign) {
  // Padfield's positive theta_0T gives +Y; the Puma's tail rotor pushes to port, so Helix's column flips.
  const model::Model& m = config_model("validation/puma_helisim.xml");
  const ReferenceSet ref = read_reference(kReference);
  const ValidationPoint p = validate_point(m, ref, 2);
  EXPECT_GT(p.B(4, 3), 0.0);  // Y_theta_0T
  EXPECT_LT(p.B(7, 3), 0.0);  // N_theta_0T
}

TEST(Validation, TheBo105FromItsDataTrimsAndIsStableInYaw) {
  // No reference matrices here: the same physics must hold for the Bo105 built from its data. Its trims
  // converge over the development speeds and the directional modes are damped.
  const model::Model& m = config_model("validation/bo105_helisim.xml");
  for (double kt : {0.0, 40.0, 80.0, 120.0}) {
    FlightCondition fc;
    fc.airspeed_mps = kt * testing::kKt;
    const TrimResult t = trim(m, fc);
    ASSERT_TRUE(t.converged) << kt << " kt: " << t.message;
    const LinearModel lm = linearize(m, t);
    EXPECT_LT(lm.A(7, 7), 0.0) << kt << " kt: Nr";  // (u w q theta v p phi r psi): r row, r column
    EXPECT_LT(lm.A(5, 5), 0.0) << kt << " kt: Lp";
  }
}

}  // namespace
}  // namespace helix::analysis
