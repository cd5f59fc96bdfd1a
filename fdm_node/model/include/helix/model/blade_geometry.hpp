// Blade and azimuth stations of a blade-element rotor, computed once by make_model (fixed-size tables,
// nothing allocated when derivatives() runs).
#pragma once

#include "helix/model/airfoil.hpp"
#include "helix/model/inflow.hpp"
#include "helix/model/params.hpp"

#include <array>
#include <vector>

namespace helix::model {

// Radial stations of one blade, from the root cutout to the tip (blade-element theory: Johnson,
// "Helicopter Theory" §2.3; Leishman, "Principles of Helicopter Aerodynamics" 2nd ed. §3.2).
struct BladeStations {
  int count = 0;
  std::array<double, kMaxBladeSegments> r_m{};        // station radius from the hub centre
  std::array<double, kMaxBladeSegments> dr_m{};       // element width
  std::array<double, kMaxBladeSegments> r_bar{};      // r / R
  std::array<double, kMaxBladeSegments> chord_m{};    // linear taper root_chord -> tip_chord
  std::array<double, kMaxBladeSegments> twist_rad{};  // built-in twist added to the control pitch
};

// Padding unit of the azimuth stations in the blade-element loop (8 doubles: one AVX-512 register, two
// AVX2 registers); kMaxAzimuthStations is a multiple of it.
inline constexpr int kAzimuthLanes = 8;
static_assert(kMaxAzimuthStations % kAzimuthLanes == 0);

// Azimuth functions of the separable Peters-He basis (1, cos m psi, sin m psi for m <= 5).
inline constexpr int kMaxHarmonics = 11;

// Default azimuth station count for an inflow model with highest harmonic M (uniform 0, Pitt-Peters 1,
// Peters-He max_harmonic): the smallest multiple of kAzimuthLanes that is at least M + 6, i.e. 8 for uniform
// and Pitt-Peters (and Peters-He up to M = 2), 16 for Peters-He with M = 3..5.
// Why: K equally spaced stations integrate a periodic function exactly up to harmonic K - 1 (trapezoidal
// rule), so the projection of the blade loads on harmonic m of the inflow forcing (and m = 1 of the flap
// and hub equations) is exact for load harmonics below K - m; K >= M + 6 keeps that exact through the
// 5th load harmonic for every m <= M (and K >= 2 M + 1 resolves harmonic M itself). Measured
// (docs/azimuth_stations.md, tests/analysis/azimuth_convergence_test.cpp): with Pitt-Peters, 8 stations
// match 72 as closely as 16 do over 0-150 kt for the Puma and the tandem; Peters-He with M = 4 needs more
// than 8 (8 stations are 0.4 % of the velocity response off at 80 kt, 10, 12 and 16 agree with 72).
int default_azimuth_stations(const InflowParams& inflow);

// The station count a rotor's tables use: rotor.azimuth_stations, or the default for its inflow when 0.
int azimuth_station_count(const RotorParams& rotor);

// Equally spaced azimuth stations psi_k = 2 pi k / N_psi with their sines and cosines.
struct AzimuthStations {
  int count = 0;
  std::array<double, kMaxAzimuthStations> psi_rad{};
  std::array<double, kMaxAzimuthStations> cos_psi{};
  std::array<double, kMaxAzimuthStations> sin_psi{};
};

// Everything make_model derives once for one main rotor.
struct RotorTables {
  BladeStations blade;
  AzimuthStations azimuth;
  bool mirrored = false;        // clockwise rotor: computed in the mirror image y -> -y
  double disc_area_m2 = 0.0;    // pi R^2
  double tip_speed_mps = 0.0;   // Omega R
  double tan_delta3 = 0.0;      // pitch-flap coupling factor tan(delta_3)
  // Inflow model at every (radial j, azimuth k) station, precomputed because the stations are fixed
  // (inflow.hpp), laid out for the blade-element loop, which runs over the azimuth stations innermost
  // (rotor.cpp): lambda_i(j, k) = sum_n inflow_phi[(j N + n) K + k] x_n, and one element's forcing is
  // tau_n += dCT(j, k) inflow_tau[(j N + n) K + k] (inflow_forcing_add is linear in dCT). N = inflow
  // states, K = azimuth_padded; entries of the padding stations k >= azimuth.count are zero. Uniform and
  // Pitt-Peters only (Peters-He: the separable tables below).
  // Built once by make_rotor_tables; derivatives() only reads them (no allocation in the loop).
  int inflow_states = 0;
  std::vector<double> inflow_phi;
  std::vector<double> inflow_tau;
  // Azimuth station count rounded up to a multiple of kAzimuthLanes (the loop's vector width).
  int azimuth_padded = 0;
  // Peters-He in separable form (its basis is a radial shape times 1, cos m psi or sin m psi, inflow.hpp),
  // so that the loop evaluates 2M + 1 azimuth functions per element instead of all states, from tables that
  // fit in the L1 cache (the inflow_phi / inflow_tau tables of 15 states are 58 KB): azimuth function
  // h = 0 (1), 2m - 1 (cos m psi), 2m (sin m psi), h < harmonics; state i uses state_harmonic[i], with
  // radial shape radial_basis[i J + j] and unit forcing weight radial_forcing[i J + j] at radial station j
  // (J = blade.count); azimuth_function[h K + k] at station k (K = azimuth_padded, zero at padding).
  // Then lambda(j, k) = sum_h A_h(j) H_h(k) with A_h(j) = sum_{i: h_i = h} radial_basis(i, j) x_i, and
  // tau_i = sum_k H_{h_i}(k) sum_j radial_forcing(i, j) dCT(j, k). Empty for the other models. Built and
  // checked against inflow_basis / inflow_forcing_add at every station by make_rotor_tables.
  int harmonics = 0;
  std::array<int, kMaxInflowStates> state_harmonic{};
  std::vector<double> radial_basis, radial_forcing, azimuth_function;
  AirfoilKernel airfoil;                                // the blade's airfoil (airfoil.hpp)
  PetersHeTable peters_he;                              // Peters-He L-matrix structure (inflow.hpp)
  std::array<double, kMaxBladeSegments> cos_twist{};    // cos, sin of the built-in twist per radial station
  std::array<double, kMaxBladeSegments> sin_twist{};
};

// Built-in twist at radius r_m (added to the control pitch theta_0 + theta_1c cos psi + theta_1s sin psi).
// With x the twist coordinate:
//   starts_at centre: x = r / R                    (0 at the hub centre, 1 at the tip)
//   starts_at cuff:   x = (r - r_cut) / (R - r_cut) (0 at the root cutout, 1 at the tip; x < 0 -> 0)
// the twist is twist_rad * f(x) with f(x) = x (linear), x^2 (quadratic) or sqrt(x) (sqrt). twist_rad is the
// total twist between the twist origin and the tip; the collective theta_0 is the pitch at the twist origin.
double blade_twist_rad(const BladeParams& blade, double radius_m, double r_m);

// Radial stations: N segments between root cutout r_c and tip R.
//   equal annuli:  boundaries r_i^2 = r_c^2 + i (R^2 - r_c^2) / N (equal disc area per element); the station
//                  sits at the area mid-point r = sqrt((r_i^2 + r_{i+1}^2) / 2)
//   equal spacing: boundaries r_i = r_c + i (R - r_c) / N; the station at the mid-point.
// Throws std::invalid_argument when segments is outside [1, kMaxBladeSegments].
BladeStations make_blade_stations(const BladeParams& blade, double radius_m);

// Throws std::invalid_argument when count is outside [3, kMaxAzimuthStations] (3 is the fewest stations
// that resolve the 1/rev multiblade projection).
AzimuthStations make_azimuth_stations(int count);

// Tables of one rotor (validates the geometry: radius > cutout >= hinge offset >= 0, speed > 0).
RotorTables make_rotor_tables(const RotorParams& rotor);

}  // namespace helix::model
