// Linear models of the Puma: linear vs nonlinear doublet response, M-file round trip of A, B G and the
// eigenvalues, the M-file's function name, blade-control mapping consistency.
#include "puma_fixture.hpp"

#include "helix/analysis/linearize.hpp"
#include "helix/analysis/mfile.hpp"
#include "helix/analysis/report.hpp"
#include "helix/analysis/simulate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <sstream>

namespace helix::analysis {
namespace {

using testing::config_model;
using testing::kKt;

struct Fixture {
  TrimResult trim;
  LinearModel lm;
};

Fixture linear_puma(double kt, bool pilot_inputs, bool full_order = false) {
  const model::Model& m = config_model("puma.xml");
  FlightCondition fc;
  fc.airspeed_mps = kt * kKt;
  Fixture f{analysis::trim(m, fc), {}};
  LinearizeOptions o;
  o.pilot_inputs = pilot_inputs;
  o.full_order = full_order;
  f.lm = linearize(m, f.trim, o);
  return f;
}

// Linear state (u w q theta v p phi r psi) of a nonlinear state, as a perturbation from the trim.
VecX perturbation(const model::StateVector& x, const model::StateVector& x0) {
  auto euler = [](const model::StateVector& s) {
    const Eigen::Matrix3d R = Eigen::Quaterniond(s[3], s[4], s[5], s[6]).normalized().toRotationMatrix();
    return Eigen::Vector3d(std::atan2(R(2, 1), R(2, 2)), std::asin(-R(2, 0)), std::atan2(R(1, 0), R(0, 0)));
  };
  const Eigen::Vector3d e = euler(x), e0 = euler(x0);
  VecX d(9);
  d << x[7] - x0[7], x[9] - x0[9], x[11] - x0[11], e[1] - e0[1], x[8] - x0[8], x[10] - x0[10], e[0] - e0[0],
      x[12] - x0[12], e[2] - e0[2];
  return d;
}

// Max |linear - nonlinear| and peak |nonlinear| per body channel (u w q theta v p phi r) for a 1 %
// longitudinal-cyclic doublet (1 s each way) at 100 kt over 5 s.
struct Comparison {
  double peak[8] = {};
  double error[8] = {};
};

Comparison doublet_comparison(bool full_order) {
  const Fixture f = linear_puma(100, true, full_order);
  EXPECT_TRUE(f.trim.converged) << f.trim.message;
  const std::vector<script::Input> in = {script::parse_input("doublet:longitudinal_cyclic:amp=0.01:start=0.5s:width=1s")};
  SimulationOptions o;
  o.duration_s = 5.0;
  o.env.ground_elevation_m = -1000.0;  // the trim is at sea level: the ground (and the gear) out of reach
  std::vector<VecX> nonlinear, linear;
  simulate(config_model("puma.xml"), f.trim, in, o,
           [&](double, const model::StateVector& x, const model::Inputs&) { nonlinear.push_back(perturbation(x, f.trim.x)); });
  simulate_linear(f.lm, in, o, [&](double, const VecX& x) { linear.push_back(x); });
  EXPECT_EQ(linear.size(), nonlinear.size());
  Comparison c;
  for (int k = 0; k < 8; ++k)
    for (size_t i = 0; i < std::min(linear.size(), nonlinear.size()); ++i) {
      c.peak[k] = std::max(c.peak[k], std::abs(nonlinear[i][k]));
      c.error[k] = std::max(c.error[k], std::abs(linear[i][k] - nonlinear[i][k]));
    }
  return c;
}

const char* const kChannels[8] = {"u", "w", "q", "theta", "v", "p", "phi", "r"};
// Absolute floors per channel (m/s, rad/s, rad): below these a difference is not meaningful for 1 %.
constexpr double kFloor[8] = {0.01, 0.01, 1e-3, 1e-3, 0.01, 1e-3, 1e-3, 1e-3};

TEST(LinearPuma, FullOrderDoubletMatchesNonlinearOver5s) {
  // The full-order linear model (rotor flap and inflow states kept, full coupling) is the tangent of the
  // simulated equations: differences are second order in the ~1e-2 responses (measured: <= 5 % of the
  // peak, v and u; the angular channels < 1 %). 5 % of each channel's peak plus a tenth of the floor.
  const Comparison c = doublet_comparison(true);
  for (int k = 0; k < 8; ++k) {
    std::printf("  full-order %-5s peak %.4g  max |linear - nonlinear| %.4g\n", kChannels[k], c.peak[k], c.error[k]);
    EXPECT_LT(c.error[k], 0.05 * c.peak[k] + 0.1 * kFloor[k]) << kChannels[k];
  }
}

TEST(LinearPuma, QuasiSteadyDoubletFollowsNonlinearOver5s) {
  // The quasi-steady model (rotor re-trimmed, paper Fig. 5) neglects the rotor's own dynamics; the paper
  // (§IV.B) notes the short-term (< 2 s) response "may be quite different". The pitch channel, which the
  // input drives directly, must stay within 25 % of its peak; the off-axis roll channels (driven only by
  // the rotor's pitch-roll cross coupling, whose phase the rotor lag sets) within 75 %.
  const Comparison c = doublet_comparison(false);
  const double share[8] = {0.25, 0.25, 0.25, 0.25, 0.75, 0.75, 0.75, 0.75};
  for (int k = 0; k < 8; ++k) {
    std::printf("  quasi-steady %-5s peak %.4g  max |linear - nonlinear| %.4g\n", kChannels[k], c.peak[k], c.error[k]);
    EXPECT_LT(c.error[k], share[k] * c.peak[k] + kFloor[k]) << kChannels[k];
  }
}

// The quasi-steady model's rotor sees the trim's specific force at every perturbation (EvalOptions::
// cg_specific_force_B), not that of a steady state at the perturbed state (omega x v - g), which a rate or an
// attitude perturbation changes by U r, -U q or g d theta while the body's own acceleration cancels it. Check
// against the simulated equations: the full-order coupled model with its rotor states residualized
// (x_r = -A_rr^-1 A_rb x_b), Helisim's Puma at 120 kt (config/validation/puma_helisim.xml). With the body's
// rotational inertia 100 times larger the body's angular accelerations, and with them the rotor-body
// angular-acceleration coupling that the quasi-steady model leaves out (paper eq. 22), are 100 times
// smaller, so the moments per state (J times the p, q, r rows of A) of the two models must agree. Measured:
// within 1.4 % (u, q, v, p, r), the attitude columns within 1 N m; the heave column within 8 % (L_w 123.5
// against 133.5 N m s/m), the change of the loads over the mass that the held specific force leaves out.
// With omega x v - g of the perturbed state L_r would be 5442 against 3106 N m s/rad, and M_r 1.13 times.
TEST(LinearHelisimPuma, QuasiSteadyRotorSeesTheTrimsSpecificForce) {
  const config::LoadResult r =
      config::load_aircraft(std::string(HELIX_SOURCE_DIR) + "/config/validation/puma_helisim.xml");
  ASSERT_TRUE(r.config);
  model::Params p = r.config->params;
  p.mass.inertia_kgm2 *= 100.0;
  const model::Model m = model::make_model(p);
  FlightCondition fc;
  fc.airspeed_mps = 120 * kKt;
  const TrimResult t = trim(m, fc);
  ASSERT_TRUE(t.converged) << t.message;
  const LinearModel qs = linearize(m, t);
  LinearizeOptions o;
  o.full_order = true;
  const LinearModel full = linearize(m, t, o);
  const Eigen::Index n = 9, k = full.A.rows() - n;
  const MatX reduced = full.A.topLeftCorner(n, n) -
                       full.A.topRightCorner(n, k) * full.A.bottomRightCorner(k, k).lu().solve(full.A.bottomLeftCorner(k, n));
  // Rows p, q, r of (u w q theta v p phi r psi); moments J omega_dot.
  auto moments = [&](const MatX& A) {
    Eigen::Matrix<double, 3, 8> w;
    for (int j = 0; j < 8; ++j) w.col(j) = Eigen::Vector3d(A(5, j), A(2, j), A(7, j));
    return Eigen::Matrix<double, 3, 8>(p.mass.inertia_kgm2 * w);
  };
  const Eigen::Matrix<double, 3, 8> a = moments(qs.A), b = moments(reduced);
  const char* const rows[3] = {"L", "M", "N"};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 8; ++j) {
      const bool attitude = j == 3 || j == 6;
      const double tol = attitude ? 1.0 : (j == 1 ? 0.12 : 0.02) * std::abs(b(i, j)) + 5.0;
      EXPECT_NEAR(a(i, j), b(i, j), tol) << rows[i] << kChannels[j] << ": quasi-steady " << a(i, j)
                                         << ", residualized full order " << b(i, j);
    }
}

TEST(LinearPuma, BladeInputsMapThroughTheMixing) {
  // B_blade G = B_pilot with G the eq. (1)-(2) mixing: both extractions come from one set of differences.
  const Fixture blade = linear_puma(60, false), pilot = linear_puma(60, true);
  ASSERT_EQ(blade.lm.inputs[0], "theta_0");
  const model::Params& p = config_model("puma.xml").params;
  MatX G(4, 4);
  G.row(0) = p.rotors[0].mixing.gain_rad.row(0);
  G.row(1) = p.rotors[0].mixing.gain_rad.row(2);
  G.row(2) = p.rotors[0].mixing.gain_rad.row(1);
  G.row(3) = p.tail_rotors[0].mixing.gain_rad.row(0);
  EXPECT_LT((blade.lm.B * G - pilot.lm.B).norm(), 1e-9 * pilot.lm.B.norm());
  EXPECT_LT((blade.lm.A - pilot.lm.A).norm(), 1e-12 * pilot.lm.A.norm());
}

// Parses "NAME = [ ... ];" of an M-file into a matrix (rows end with ';').
MatX parse_m_matrix(const std::string& text, const std::string& name) {
  const size_t at = text.find("\n" + name + " = [");
  EXPECT_NE(at, std::string::npos) << name;
  const size_t begin = text.find('[', at) + 1, end = text.find("];", begin);
  std::stringstream body(text.substr(begin, end - begin));
  std::vector<std::vector<double>> rows;
  std::string row;
  while (std::getline(body, row, ';')) {
    std::stringstream rs(row);
    std::vector<double> values;
    double v;
    while (rs >> v) values.push_back(v);
    if (!values.empty()) rows.push_back(values);
  }
  MatX M(static_cast<Eigen::Index>(rows.size()), rows.empty() ? 0 : static_cast<Eigen::Index>(rows[0].size()));
  for (size_t i = 0; i < rows.size(); ++i)
    for (size_t j = 0; j < rows[i].size(); ++j) M(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = rows[i][j];
  return M;
}

TEST(LinearPuma, JsonEigenvaluesEqualThoseOfTheMFileA) {
  const Fixture f = linear_puma(100, false);
  std::ostringstream mfile;
  write_mfile(mfile, config_model("puma.xml"), f.trim, f.lm, "puma100", "test");
  const std::string text = mfile.str();
  EXPECT_EQ(text.rfind("function lin = puma100()\n", 0), 0u) << text.substr(0, 80);
  EXPECT_EQ(text.substr(text.size() - 4), "end\n");
  const MatX A = parse_m_matrix(text, "lin.A");
  ASSERT_EQ(A.rows(), 9);
  ASSERT_EQ(A.cols(), 9);
  const MatX B = parse_m_matrix(text, "lin.B");
  EXPECT_EQ(B.cols(), 4);
  // B G is B over the pilot controls, as the pilot-input linearization gives it.
  const MatX G = parse_m_matrix(text, "lin.G");
  ASSERT_EQ(G.rows(), 4);
  const Fixture pilot = linear_puma(100, true);
  EXPECT_LT((B * G - pilot.lm.B).cwiseAbs().maxCoeff(), 1e-9 * pilot.lm.B.cwiseAbs().maxCoeff());
  // The M-file's A, recomputed independently (17 significant digits), against the JSON eigenvalues.
  Eigen::EigenSolver<MatX> es(A, false);
  const nlohmann::json j = linear_to_json(f.lm);
  ASSERT_EQ(j["eigenvalues"].size(), 9u);
  for (const auto& ev : j["eigenvalues"]) {
    const std::complex<double> lambda(ev[0].get<double>(), ev[1].get<double>());
    double nearest = INFINITY;
    for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) nearest = std::min(nearest, std::abs(es.eigenvalues()[i] - lambda));
    EXPECT_LT(nearest, 1e-9) << lambda;  // same matrix, same algorithm: rounding only
  }
  EXPECT_NE(text.find("lin.state_names = {'u'; 'w'; 'q'; 'theta'; 'v'; 'p'; 'phi'; 'r'; 'psi'};"), std::string::npos);
  EXPECT_NE(text.find("lin.trim.condition.airspeed_kt = 100;"), std::string::npos);
  EXPECT_NE(text.find("lin.trim.condition.turn_radius_m = Inf;"), std::string::npos);
}

TEST(MFile, FunctionNameIsTheFileName) {
  EXPECT_EQ(mfile_function_name("out/puma_100kt.m"), "puma_100kt");
  EXPECT_EQ(mfile_function_name("p.m"), "p");
  for (const char* bad : {"puma-100.m", "100kt.m", "puma.txt", "dir/.m", "end.m", "_x.m", "puma", "a b.m"})
    EXPECT_THROW(mfile_function_name(bad), std::invalid_argument) << bad;
  try {
    mfile_function_name("runs/puma-100.m");
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "'runs/puma-100.m': 'puma-100' is not a function name (a letter, then letters, digits "
                           "or _, at most 63 characters)");
  }
}

TEST(MFile, ConditionText) {
  FlightCondition fc;
  fc.airspeed_mps = 100 * kKt;
  EXPECT_EQ(condition_text(fc), "100 kt");
  fc.flight_path_angle_rad = 3 * M_PI / 180;
  fc.turn_radius_m = 800;
  fc.turn = TurnDirection::CounterClockwise;
  EXPECT_EQ(condition_text(fc), "100 kt, flight-path angle 3 deg, turn radius 800 m ccw");
}

TEST(LinearPuma, FullOrderKeepsRotorStates) {
  const model::Model& m = config_model("puma.xml");
  FlightCondition fc;
  fc.airspeed_mps = 60 * kKt;
  const TrimResult t = trim(m, fc);
  LinearizeOptions o;
  o.full_order = true;
  const LinearModel lm = linearize(m, t, o);
  // Flap and inflow, tail-rotor inflow, and the drive train (rotor speed, engine torques, governor).
  const int rotor_states = 6 + m.layout.rotors[0].inflow_count + m.layout.tail_rotor_count + 2 + m.layout.engine_count;
  EXPECT_EQ(lm.A.rows(), 9 + rotor_states);
  // The flap kinematics rows: d(beta)/dt = beta_dot exactly (identity block).
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(lm.A(9 + i, 9 + 3 + i), 1.0, 1e-6);
}

}  // namespace
}  // namespace helix::analysis
