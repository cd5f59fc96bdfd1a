// Blade and azimuth stations of a blade-element rotor, computed once by make_model (fixed-size tables,
// nothing allocated when derivatives() runs).
#pragma once

#include "helix/model/airfoil.hpp"
#include "helix/model/fast_math.hpp"
#include "helix/model/inflow.hpp"
#include "helix/model/params.hpp"

#include <array>
#include <cstddef>
#include <new>
#include <vector>

namespace helix::model {

// Allocator of the per-element tables: 64-byte aligned (one cache line, one AVX-512 register), so that the
// element loop's vector loads at multiples of 8 elements never straddle two cache lines (operator new gives
// 16-byte alignment only).
template <class T>
struct CacheLineAllocator {
  using value_type = T;
  CacheLineAllocator() = default;
  template <class U>
  CacheLineAllocator(const CacheLineAllocator<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(64))); }
  void deallocate(T* p, std::size_t) { ::operator delete(p, std::align_val_t(64)); }
  template <class U>
  bool operator==(const CacheLineAllocator<U>&) const { return true; }
};
using AlignedTable = std::vector<double, CacheLineAllocator<double>>;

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

// Padding unit of the per-station arrays (RotorAero) and station loops (8 doubles: one AVX-512 register,
// two AVX2 registers); kMaxAzimuthStations is a multiple of it.
inline constexpr int kAzimuthLanes = 8;
static_assert(kMaxAzimuthStations % kAzimuthLanes == 0);

// Vector width of the blade-element loop (rotor.cpp): consecutive elements of the flattened (radial,
// azimuth) grid per pass, one AVX-512 register. (Two registers per pass were measured slower.)
inline constexpr int kElementLanes = 8;
inline constexpr int kMaxElements = (kMaxBladeSegments * kMaxAzimuthStations + kElementLanes - 1) / kElementLanes * kElementLanes;
// Length of the per-element scratch arrays of rotor.cpp: every element, plus the padded row of the last radial
// station that the inflow products and the per-station sums read and write past the last element (at most
// kAzimuthLanes - 1 entries), plus kAzimuthLanes zeros after the elements, plus 8 more so that consecutive
// arrays are not a multiple of 4 KB apart.
inline constexpr int kElementScratch = kMaxElements + 3 * kAzimuthLanes;

// Default azimuth station count for an inflow model with highest harmonic M (uniform 0, Pitt-Peters 1,
// Peters-He max_harmonic): max(8, M + 6, 2 M + 2), i.e. 8 for uniform and Pitt-Peters (and Peters-He up to
// M = 2), 9, 10 and 12 for Peters-He with M = 3, 4, 5.
// Why: K equally spaced stations integrate a periodic function exactly up to harmonic K - 1 (trapezoidal
// rule), so the projection of the blade loads on harmonic m of the inflow forcing (and m = 1 of the flap
// and hub equations) is exact for load harmonics below K - m; K >= M + 6 keeps that exact through the
// 5th load harmonic for every m <= M, and K >= 2 M + 2 resolves harmonic M with a station to spare (with
// 2 M + 1 = 11 stations, M = 5 was measured 2e-4 of the response off, with 12 1e-5). Never fewer than 8:
// the count measured for Pitt-Peters. Measured (docs/azimuth_stations.md,
// tests/analysis/azimuth_convergence_test.cpp): with Pitt-Peters, 8 stations match 72 as closely as 16 do
// over 0-150 kt for the Puma and the tandem; Peters-He with M = 4 needs more than 8 (8 stations are 0.4 %
// of the velocity response off at 80 kt, 10 agree with 72 to 1e-5). The blade-element loop runs over the
// flattened (radial, azimuth) grid, so any K fills its vectors: 10 stations cost 10/16 of 16.
int default_azimuth_stations(const InflowParams& inflow);

// The station count a rotor's tables use: rotor.azimuth_stations, or the default for its inflow when 0.
int azimuth_station_count(const RotorParams& rotor);

// Equally spaced azimuth stations psi_k = 2 pi k / N_psi with their sines and cosines (zero in the padding
// entries beyond count).
struct AzimuthStations {
  int count = 0;
  // 64-byte aligned: the station loops read them in vector lanes.
  alignas(64) std::array<double, kMaxAzimuthStations> psi_rad{};
  alignas(64) std::array<double, kMaxAzimuthStations> cos_psi{};
  alignas(64) std::array<double, kMaxAzimuthStations> sin_psi{};
  alignas(64) std::array<double, kMaxAzimuthStations> weight{};  // 1 for the stations, 0 for the padding beyond count
};

// How a rotor of individual blades places its blades and their inflow basis (individual_blade_stations).
// Every inflow state's azimuth function is a_i cos(m_i psi) or a_i sin(m_i psi) (inflow.hpp's bases), read
// off the separated basis of equally spaced stations by make_rotor_tables and checked there.
struct BladeAzimuthFunctions {
  std::array<int, kMaxInflowStates> harmonic{};      // m_i
  std::array<bool, kMaxInflowStates> sine{};         // sin (else cos)
  std::array<double, kMaxInflowStates> amplitude{};  // a_i
};

// Everything make_model derives once for one main rotor.
struct RotorTables {
  BladeStations blade;
  AzimuthStations azimuth;
  bool mirrored = false;        // clockwise rotor: computed in the mirror image y -> -y
  double disc_area_m2 = 0.0;    // pi R^2
  double tip_speed_mps = 0.0;   // Omega R
  double tan_delta3 = 0.0;      // pitch-flap coupling factor tan(delta_3)
  // How the blade-element loop forms U and 1/U (fast_polar): by the square root and a division where the
  // loader picks the AVX2 or the baseline version of the rotor functions (measured faster), by fast_rsqrt's
  // multiplications in the AVX-512 version, whose 8-double square root and divisions have half the
  // throughput per lane (llvm-mca, docs/performance.md). make_rotor_tables sets it from the CPU as the
  // loader does; the two agree to rounding (tests/model/rotor_kernel_test.cpp runs both).
  PolarNorm polar_norm = PolarNorm::kSquareRoot;
  // Azimuth station count rounded up to a multiple of kAzimuthLanes (the padded per-station arrays of
  // RotorAero and the station loops of rotor.cpp and flapping.cpp); individual blades: 4 for up to 4 blades,
  // else kAzimuthLanes (RotorAero's entries beyond it are not written).
  int azimuth_padded = 0;
  int inflow_states = 0;
  // The blade elements in the order of the blade-element loop (rotor.cpp): element e = j K + k for radial
  // station j and azimuth station k (K = azimuth.count), so that a vector of kElementLanes consecutive
  // elements is full at any K (with K = 10, a vector holds stations 0-9 of one radial station and 0-5 of the
  // next); padded with zero-chord elements (zero loads) to a multiple of kElementLanes.
  // Per element: hinge distance s, 1/2 c dr (the loop multiplies by the density at the end), built-in twist
  // with its cosine and sine (elements_padded entries; zero chord in the padding). All tables are built once
  // by make_rotor_tables; derivatives() only reads them (no allocation in the loop).
  int elements = 0;
  int elements_padded = 0;
  AlignedTable element_s_m, element_half_chord_dr, element_twist_rad, element_cos_twist, element_sin_twist;
  // Azimuth station of the first element of each vector of kElementLanes elements (e mod K).
  std::vector<int> element_first_station;
  // How many entries past K of the per-station arrays the element loop reads (the wrapped entries
  // K + k = k of rotor.cpp): max(element_first_station) + kElementLanes - K, or 0.
  int wrapped_stations = 0;
  // The inflow basis (inflow.hpp) in separated form: every model's basis is a radial shape times an azimuth
  // function, phi_i(r_bar_j, psi_k) = group_radial[j kMaxInflowStates + g_i] state_azimuth[i azimuth_padded + k]
  // with g_i = state_group[i]; states of one radial shape share a group (Pitt-Peters: 1 and r_bar, 2
  // groups; Peters-He: one per phi_n^m, 9 for 15 states). state_azimuth is zero on the padding stations.
  // The products with the basis then cost (groups) instead of (states) multiply-adds per element, from
  // tables of a few KB instead of one entry per state and element. One element's forcing is
  // forcing_scale[i] phi_i dCT: every model's unit forcing (inflow_forcing_add with dCT = 1) is its basis
  // times a constant per state (Pitt-Peters 1; Peters-He 1/2 for m = 0, 1 otherwise). make_rotor_tables
  // checks the separation and the forcing scale at every element against inflow_basis and inflow_forcing_add.
  int inflow_groups = 0;
  std::array<int, kMaxInflowStates> state_group{};
  AlignedTable group_radial, state_azimuth;
  std::array<double, kMaxInflowStates> forcing_scale{};
  // Individual blades (BladeModel::Individual): N > 0 blades, the azimuth stations are the blades (count N,
  // at psi_k = 2 pi k / N in `azimuth`, moved to Psi + 2 pi k / N by individual_blade_stations at each
  // evaluation); per blade its pitch offset and the factors of its mass and flap spring (1 beyond N).
  int individual_blades = 0;
  BladeAzimuthFunctions blade_azimuth;
  alignas(64) std::array<double, kAzimuthLanes> blade_pitch_offset_rad{};
  std::array<double, kAzimuthLanes> blade_mass_factor{};
  std::array<double, kAzimuthLanes> blade_spring_factor{};
  AirfoilKernel airfoil;                                // the blade's airfoil (airfoil.hpp)
  PetersHeTable peters_he;                              // Peters-He L-matrix structure (inflow.hpp)
};

static_assert(kMaxIndividualBlades <= kAzimuthLanes, "the blades of an individual-blade rotor fill one station vector");

// The stations of one evaluation of an individual-blade rotor: the blades at psi_k = Psi + 2 pi k / N
// (weight 1) and zero padding to azimuth_padded, with the inflow basis's azimuth functions there in
// RotorTables::state_azimuth's layout ([i azimuth_padded + k]).
struct BladeStationsAt {
  // The blades' stations in AzimuthStations' form, one vector of kAzimuthLanes (no initializers: written
  // whole at every evaluation).
  struct Stations {
    int count;
    alignas(64) std::array<double, kAzimuthLanes> psi_rad, cos_psi, sin_psi, weight;
  } stations;
  alignas(64) std::array<double, kMaxInflowStates * kAzimuthLanes> state_azimuth;
};
void individual_blade_stations(const RotorTables& t, double psi_rad, BladeStationsAt& out);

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
