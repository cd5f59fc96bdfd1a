// The vectorized blade-element kernel (rotor.cpp: the flattened (radial, azimuth) grid in SIMD lanes,
// products with the separated inflow basis, fast_atan2,
// trigonometry-free large-AoA airfoil) against an independent element-by-element calculation written here
// with std::atan2, the reference airfoil_coefficients, Eigen vectors for the blade triad and the inflow
// model's own inflow_at / inflow_forcing_add (no tabulation). Covers station counts that are and are not
// multiples of the vector width, every inflow model, reverse flow and deep stall.
#include "puma_fixture.hpp"

#include "helix/model/airfoil.hpp"
#include "helix/model/inflow.hpp"
#include "helix/model/rotor.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>

namespace helix::model::test {
namespace {

// fast_atan2 is within 1e-9 rad of atan2; a load changes by at most cl_alpha * 1e-9 relative to its
// dynamic pressure scale, and the blend weights are C1: 1e-7 of the largest entry bounds the difference.
constexpr double kKernelTol = 1e-7;

struct Reference {
  Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
  std::array<double, kMaxInflowStates> tau{};
  std::array<double, kMaxAzimuthStations> f_n{}, m_n{};
};

// Element by element, scalar, straight from the equations of rotor.hpp / rotor.cpp.
Reference reference_aero(const RotorParams& r, const RotorTables& t, const Eigen::Vector3d& th,
                         const FlapState& flap, const double* inflow, const HubKinematics& kin, double rho) {
  Reference ref;
  const int nk = t.azimuth.count;
  const double omega = r.nominal_speed_rad_s, e = r.blade.hinge_offset_m, R = r.radius_m;
  const double share = static_cast<double>(r.blades) / nk;
  const double ct_norm = rho * std::numbers::pi * R * R * std::pow(omega * R, 2);
  for (int k = 0; k < nk; ++k) {
    const double psi = 2.0 * std::numbers::pi * k / nk, c = std::cos(psi), s = std::sin(psi);
    const double beta = flap.beta[0] + flap.beta[1] * c + flap.beta[2] * s;
    const double beta_dot = flap.beta_dot[0] + (flap.beta_dot[1] + omega * flap.beta[2]) * c +
                            (flap.beta_dot[2] - omega * flap.beta[1]) * s;
    const Vec3 e_r(-c, s, 0.0), e_t(s, c, 0.0), e_z(0.0, 0.0, 1.0);
    const Vec3 e_b = std::cos(beta) * e_r - std::sin(beta) * e_z;
    const Vec3 e_n = -std::sin(beta) * e_r - std::cos(beta) * e_z;
    const double theta = th[0] + th[1] * c + th[2] * s - std::tan(r.blade.pitch_flap_coupling_rad) * beta;
    const Vec3 w_az = kin.omega_R - omega * e_z;
    const Vec3 w_bl = w_az - beta_dot * e_t;
    Vec3 F = Vec3::Zero(), M = Vec3::Zero();
    for (int j = 0; j < t.blade.count; ++j) {
      const double rj = t.blade.r_m[j], sj = rj - e;
      // Velocity of the element relative to the air: hinge motion plus rotation of the blade about it.
      const Vec3 v = kin.v_air_R + w_az.cross(e * e_r) + w_bl.cross(sj * e_b);
      const double lambda = inflow_at(r.inflow, inflow, rj / R, psi);
      const double u_t = v.dot(e_t), u_p = v.dot(e_n) + lambda * omega * R * std::cos(beta);
      const double u = std::hypot(u_t, u_p);
      const AirfoilCoefficients cf =
          airfoil_coefficients(r.blade.airfoil, theta + t.blade.twist_rad[j] - std::atan2(u_p, u_t));
      const Vec3 lift_dir = (u_t * e_n - u_p * e_t) / u, drag_dir = -(u_t * e_t + u_p * e_n) / u;
      const Vec3 dF = 0.5 * rho * u * u * t.blade.chord_m[j] * t.blade.dr_m[j] * (cf.cl * lift_dir + cf.cd * drag_dir);
      F += dF;
      M += (sj * e_b).cross(dF);
      inflow_forcing_add(r.inflow, rj / R, psi, share * dF.dot(-e_z) / ct_norm, ref.tau.data());
    }
    ref.f_n[k] = F.dot(e_n);
    ref.m_n[k] = M.dot(-e_t);
    ref.force += share * F;
    ref.moment += share * ((e * e_r).cross(F) + M);
  }
  return ref;
}

double max_abs(const Vec3& v) { return v.cwiseAbs().maxCoeff(); }

class RotorKernel : public ::testing::TestWithParam<std::tuple<int, int>> {};

TEST_P(RotorKernel, MatchesElementByElementReference) {
  const auto [kind, stations] = GetParam();
  RotorParams r = puma_main_rotor();
  r.inflow.kind = static_cast<InflowKind>(kind);
  if (r.inflow.kind == InflowKind::PetersHe) {
    r.inflow.max_harmonic = 4;
    r.inflow.max_radial_order = 5;
  }
  r.blade.pitch_flap_coupling_rad = 0.1;  // exercise the delta_3 term too
  r.azimuth_stations = stations;
  // Both forms of the elements' U and 1/U (RotorTables::polar_norm; the CPU picks one): the square root's
  // against the reference, the Newton steps' against the square root's to rounding.
  RotorTables t = make_rotor_tables(r);
  t.polar_norm = PolarNorm::kSquareRoot;
  RotorTables t_newton = t;
  t_newton.polar_norm = PolarNorm::kNewton;
  const int n = inflow_state_count(r.inflow);
  std::mt19937_64 rng(7 + stations);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int trial = 0; trial < 12; ++trial) {
    // Hover to mu ~ 0.45 with sideslip and climb/descent; every fourth case with large flap and inflow
    // (deep stall and reverse flow over much of the disc).
    const double big = trial % 4 == 3 ? 8.0 : 1.0;
    HubKinematics kin;
    kin.v_air_R = Vec3(95.0 * trial / 11.0, 10.0 * U(rng), 8.0 * U(rng) * big);
    kin.omega_R = Vec3(0.3 * U(rng), 0.3 * U(rng), 0.3 * U(rng));
    FlapState flap;
    flap.beta = Eigen::Vector3d(0.05 + 0.03 * U(rng), 0.05 * U(rng), 0.05 * U(rng)) * big;
    flap.beta_dot = Eigen::Vector3d(0.2 * U(rng), 0.2 * U(rng), 0.2 * U(rng)) * big;
    const Eigen::Vector3d theta(0.2 + 0.1 * U(rng), 0.1 * U(rng), 0.1 * U(rng));
    std::array<double, kMaxInflowStates> x{};
    for (int i = 0; i < n; ++i) x[i] = (i == 0 ? 0.05 : 0.01) * (1.0 + big * U(rng));
    RotorAero aero, aero_newton;
    rotor_aerodynamics(r, t, theta, flap, x.data(), kin, 1.1, aero);
    rotor_aerodynamics(r, t_newton, theta, flap, x.data(), kin, 1.1, aero_newton);
    const Reference ref = reference_aero(r, t, theta, flap, x.data(), kin, 1.1);
    const double f_scale = max_abs(ref.force), m_scale = max_abs(ref.moment);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(aero_newton.force_R_total[i], aero.force_R_total[i], 1e-13 * f_scale) << "trial " << trial;
      EXPECT_NEAR(aero_newton.moment_R_total[i], aero.moment_R_total[i], 1e-13 * m_scale) << "trial " << trial;
    }
    for (int k = 0; k < stations; ++k) {
      EXPECT_NEAR(aero_newton.f_n[k], aero.f_n[k], 1e-13 * f_scale) << "trial " << trial << " station " << k;
    }
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(aero.force_R_total[i], ref.force[i], kKernelTol * f_scale) << "trial " << trial << " F" << i;
      EXPECT_NEAR(aero.moment_R_total[i], ref.moment[i], kKernelTol * m_scale) << "trial " << trial << " M" << i;
    }
    double tau_scale = 0.0, fn_scale = 0.0, mn_scale = 0.0;
    for (int i = 0; i < n; ++i) tau_scale = std::max(tau_scale, std::abs(ref.tau[i]));
    for (int k = 0; k < stations; ++k) {
      fn_scale = std::max(fn_scale, std::abs(ref.f_n[k]));
      mn_scale = std::max(mn_scale, std::abs(ref.m_n[k]));
    }
    for (int i = 0; i < n; ++i) EXPECT_NEAR(aero.inflow_forcing[i], ref.tau[i], kKernelTol * tau_scale) << trial;
    for (int k = 0; k < stations; ++k) {
      EXPECT_NEAR(aero.f_n[k], ref.f_n[k], kKernelTol * fn_scale) << "trial " << trial << " station " << k;
      EXPECT_NEAR(aero.m_n[k], ref.m_n[k], kKernelTol * mn_scale) << "trial " << trial << " station " << k;
    }
  }
}

// Uniform, Pitt-Peters, Peters-He x station counts below, at and above the vector width of 8, the
// Peters-He defaults (9, 10, 12) and counts whose runs of stations wrap inside a vector.
INSTANTIATE_TEST_SUITE_P(StationsAndInflow, RotorKernel,
                         ::testing::Combine(::testing::Values(0, 1, 2), ::testing::Values(3, 5, 8, 9, 10, 11, 12, 16, 17, 72)));

// The separated inflow basis of RotorTables (radial shape of the state's group times its azimuth function)
// against inflow_basis at every element; one group per distinct radial shape: uniform 1, Pitt-Peters 2
// (1 and r_bar), Peters-He one per phi_n^m (4 harmonics, radial order 5: 3 + 2 + 2 + 1 + 1 = 9 of 15 states,
// the cosine and sine states of one (m, n) sharing theirs); the azimuth functions are zero on the padding.
TEST(RotorTables, SeparatedInflowBasisReproducesInflowBasis) {
  struct Case {
    InflowKind kind;
    int max_harmonic, max_radial_order, stations, groups;
  };
  for (const Case& c : {Case{InflowKind::Uniform, 0, 0, 8, 1}, Case{InflowKind::PittPeters, 0, 0, 10, 2},
                        Case{InflowKind::PetersHe, 4, 5, 10, 9}, Case{InflowKind::PetersHe, 5, 6, 12, 12},
                        Case{InflowKind::PetersHe, 2, 3, 5, 4}}) {
    RotorParams r = puma_main_rotor();
    r.inflow.kind = c.kind;
    r.inflow.max_harmonic = c.max_harmonic;
    r.inflow.max_radial_order = c.max_radial_order;
    r.azimuth_stations = c.stations;
    const RotorTables t = make_rotor_tables(r);
    const int n = inflow_state_count(r.inflow);
    EXPECT_EQ(t.inflow_groups, c.groups) << "states " << n;
    std::array<double, kMaxInflowStates> phi{};
    for (int j = 0; j < t.blade.count; ++j) {
      for (int k = 0; k < t.azimuth_padded; ++k) {
        if (k < t.azimuth.count) inflow_basis(r.inflow, t.blade.r_bar[j], t.azimuth.psi_rad[k], phi.data());
        for (int i = 0; i < n; ++i) {
          const double separated = t.group_radial[static_cast<std::size_t>(j * kMaxInflowStates + t.state_group[i])] *
                                   t.state_azimuth[static_cast<std::size_t>(i * t.azimuth_padded + k)];
          // Rounding of the two factors (each a few operations on numbers of order 1).
          EXPECT_NEAR(separated, k < t.azimuth.count ? phi[i] : 0.0, 1e-13) << "state " << i << " j " << j << " k " << k;
        }
      }
    }
  }
}

}  // namespace
}  // namespace helix::model::test
