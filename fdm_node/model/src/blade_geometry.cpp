// Blade and azimuth stations (see blade_geometry.hpp for the definitions).
#include "helix/model/blade_geometry.hpp"

#include "helix/model/inflow.hpp"
#include "simd_clones.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace helix::model {

double blade_twist_rad(const BladeParams& blade, double radius_m, double r_m) {
  // Twist coordinate x in [0, 1] from the twist origin (hub centre or cuff) to the tip.
  double x = r_m / radius_m;
  if (blade.twist_start == TwistStart::Cuff) {
    x = (r_m - blade.root_cutout_m) / (radius_m - blade.root_cutout_m);
  }
  if (x < 0.0) x = 0.0;
  // Shape function of the twist variant.
  switch (blade.twist_variant) {
    case TwistVariant::Linear: return blade.twist_rad * x;
    case TwistVariant::Quadratic: return blade.twist_rad * x * x;
    case TwistVariant::Sqrt: return blade.twist_rad * std::sqrt(x);
  }
  return blade.twist_rad * x;
}

BladeStations make_blade_stations(const BladeParams& blade, double radius_m) {
  const int n = blade.segments;
  if (n < 1 || n > kMaxBladeSegments) {
    throw std::invalid_argument("blade segments = " + std::to_string(n) + " must be in [1, " +
                                std::to_string(kMaxBladeSegments) + "]");
  }
  BladeStations s;
  s.count = n;
  const double rc = blade.root_cutout_m;
  const double R = radius_m;
  for (int i = 0; i < n; ++i) {
    // Element boundaries r_lo, r_hi and station radius (equal annuli or equal spacing).
    double r_lo = 0.0, r_hi = 0.0, r = 0.0;
    if (blade.discretization == Discretization::EqualAnnuli) {
      r_lo = std::sqrt(rc * rc + i * (R * R - rc * rc) / n);
      r_hi = std::sqrt(rc * rc + (i + 1) * (R * R - rc * rc) / n);
      r = std::sqrt(0.5 * (r_lo * r_lo + r_hi * r_hi));
    } else {
      r_lo = rc + i * (R - rc) / n;
      r_hi = rc + (i + 1) * (R - rc) / n;
      r = 0.5 * (r_lo + r_hi);
    }
    s.r_m[i] = r;
    s.dr_m[i] = r_hi - r_lo;
    s.r_bar[i] = r / R;
    // Linear chord taper from the root cutout to the tip.
    const double x = (R > rc) ? (r - rc) / (R - rc) : 0.0;
    s.chord_m[i] = blade.root_chord_m + x * (blade.tip_chord_m - blade.root_chord_m);
    s.twist_rad[i] = blade_twist_rad(blade, R, r);
  }
  return s;
}

AzimuthStations make_azimuth_stations(int count) {
  if (count < 3 || count > kMaxAzimuthStations) {
    throw std::invalid_argument("azimuth stations = " + std::to_string(count) + " must be in [3, " +
                                std::to_string(kMaxAzimuthStations) + "]");
  }
  AzimuthStations a;
  a.count = count;
  for (int k = 0; k < count; ++k) {
    a.psi_rad[k] = 2.0 * std::numbers::pi * k / count;
    a.cos_psi[k] = std::cos(a.psi_rad[k]);
    a.sin_psi[k] = std::sin(a.psi_rad[k]);
    a.weight[k] = 1.0;
  }
  return a;
}

namespace {

using StateValues = std::array<double, kMaxInflowStates>;

// The inflow basis phi_i and the unit forcing (inflow_forcing_add with dCT = 1) of every state at (r_bar, psi).
void basis_and_unit_forcing(const InflowParams& inflow, double r_bar, double psi, StateValues& phi, StateValues& tau) {
  phi.fill(0.0);
  tau.fill(0.0);
  inflow_basis(inflow, r_bar, psi, phi.data());
  inflow_forcing_add(inflow, r_bar, psi, 1.0, tau.data());
}

// Separates the basis phi of one state over the (radial, azimuth) grid (nj x nk, j major) as
// phi(j, k) = a(j) b(k), read off its largest entry (j*, k*): a(j) = phi(j, k*) / phi(j*, k*), so a(j*) = 1,
// and b(k) = phi(j*, k). Returns j*. Whether the product reproduces phi is checked by the caller, on the
// final tables. A state that is zero on the whole grid gets a = b = 0.
int separate_basis(const double* phi, int nj, int nk, std::vector<double>& a, std::vector<double>& b) {
  int at = 0;
  for (int e = 0; e < nj * nk; ++e) at = std::abs(phi[e]) > std::abs(phi[at]) ? e : at;
  const int js = at / nk, ks = at % nk;
  a.assign(static_cast<std::size_t>(nj), 0.0);
  b.assign(static_cast<std::size_t>(nk), 0.0);
  if (phi[at] == 0.0) return js;
  for (int j = 0; j < nj; ++j) a[static_cast<std::size_t>(j)] = phi[j * nk + ks] / phi[at];
  for (int k = 0; k < nk; ++k) b[static_cast<std::size_t>(k)] = phi[js * nk + k];
  return js;
}

// The element tables of RotorTables: geometry, and the inflow basis in separated form with its forcing
// scale, from inflow_basis and inflow_forcing_add at every element. The scale of state i is taken where its
// basis is largest and then checked at every element: a model whose unit forcing is not a constant times its
// basis fails here, at make_model, and never silently in the loop. States whose radial shapes are equal to
// rounding (a(j) = c a_g(j) at every station) share group g, with c folded into their azimuth function.
void tabulate_elements(const RotorParams& rotor, RotorTables& t) {
  const int n = inflow_state_count(rotor.inflow);
  const int nj = t.blade.count;
  const int nk = t.azimuth.count;
  const int kp = t.azimuth_padded;
  t.inflow_states = n;
  t.elements = nj * nk;
  t.elements_padded = (t.elements + kElementLanes - 1) / kElementLanes * kElementLanes;
  const std::size_t np = static_cast<std::size_t>(t.elements_padded);
  for (AlignedTable* v : {&t.element_s_m, &t.element_half_chord_dr, &t.element_twist_rad, &t.element_cos_twist,
                                 &t.element_sin_twist}) {
    v->assign(np, 0.0);
  }
  t.element_first_station.resize(static_cast<std::size_t>(t.elements_padded / kElementLanes));
  for (std::size_t v = 0; v < t.element_first_station.size(); ++v) {
    t.element_first_station[v] = static_cast<int>(v * kElementLanes % static_cast<std::size_t>(nk));
    t.wrapped_stations = std::max(t.wrapped_stations, t.element_first_station[v] + kElementLanes - nk);
  }
  const std::size_t ne = static_cast<std::size_t>(t.elements);
  std::vector<double> basis(static_cast<std::size_t>(n) * ne, 0.0), unit_forcing(basis.size(), 0.0);
  StateValues phi{}, tau{};
  for (int j = 0; j < nj; ++j) {
    for (int k = 0; k < nk; ++k) {
      const std::size_t e = static_cast<std::size_t>(j * nk + k);
      t.element_s_m[e] = t.blade.r_m[j] - rotor.blade.hinge_offset_m;
      t.element_half_chord_dr[e] = 0.5 * t.blade.chord_m[j] * t.blade.dr_m[j];
      t.element_twist_rad[e] = t.blade.twist_rad[j];
      t.element_cos_twist[e] = std::cos(t.blade.twist_rad[j]);
      t.element_sin_twist[e] = std::sin(t.blade.twist_rad[j]);
      basis_and_unit_forcing(rotor.inflow, t.blade.r_bar[j], t.azimuth.psi_rad[k], phi, tau);
      for (int i = 0; i < n; ++i) {
        basis[static_cast<std::size_t>(i) * ne + e] = phi[static_cast<std::size_t>(i)];
        unit_forcing[static_cast<std::size_t>(i) * ne + e] = tau[static_cast<std::size_t>(i)];
      }
    }
  }
  for (int i = 0; i < n; ++i) {
    const double* b = basis.data() + static_cast<std::size_t>(i) * ne;
    const double* f = unit_forcing.data() + static_cast<std::size_t>(i) * ne;
    std::size_t at = 0;
    for (std::size_t e = 0; e < ne; ++e) at = std::abs(b[e]) > std::abs(b[at]) ? e : at;
    const double scale = b[at] != 0.0 ? f[at] / b[at] : 0.0;
    for (std::size_t e = 0; e < ne; ++e) {
      if (std::abs(f[e] - scale * b[e]) > 1e-12 * (1.0 + std::abs(f[e]))) {
        throw std::logic_error("inflow state " + std::to_string(i) +
                               ": unit forcing is not a constant times the basis (inflow_forcing_add)");
      }
    }
    t.forcing_scale[static_cast<std::size_t>(i)] = scale;
  }
  // Separation and grouping: a state joins the first group whose radial shape its own is a multiple c of
  // (each group's shape is 1 at its peak station, so c is the state's shape there); c goes into its
  // azimuth function.
  t.group_radial.assign(static_cast<std::size_t>(nj) * kMaxInflowStates, 0.0);
  t.state_azimuth.assign(static_cast<std::size_t>(n) * static_cast<std::size_t>(kp), 0.0);
  t.inflow_groups = 0;
  std::array<int, kMaxInflowStates> group_peak{};
  auto P = [&](int j, int g) -> double& { return t.group_radial[static_cast<std::size_t>(j * kMaxInflowStates + g)]; };
  std::vector<double> a, b;
  for (int i = 0; i < n; ++i) {
    const int peak = separate_basis(basis.data() + static_cast<std::size_t>(i) * ne, nj, nk, a, b);
    int group = -1;
    double c = 1.0;
    for (int g = 0; g < t.inflow_groups && group < 0; ++g) {
      const double ratio = a[static_cast<std::size_t>(group_peak[static_cast<std::size_t>(g)])];
      bool same = true;
      for (int j = 0; j < nj && same; ++j) {
        const double aj = a[static_cast<std::size_t>(j)];
        same = std::abs(aj - ratio * P(j, g)) <= 1e-13 * (1.0 + std::abs(aj));
      }
      if (same) group = g, c = ratio;
    }
    if (group < 0) {
      group = t.inflow_groups++;
      group_peak[static_cast<std::size_t>(group)] = peak;
      for (int j = 0; j < nj; ++j) P(j, group) = a[static_cast<std::size_t>(j)];
    }
    t.state_group[static_cast<std::size_t>(i)] = group;
    for (int k = 0; k < nk; ++k) t.state_azimuth[static_cast<std::size_t>(i * kp + k)] = c * b[static_cast<std::size_t>(k)];
  }
  // The separated tables reproduce the basis at every element (what the rotor loop computes with): this
  // is where a basis that is not a radial shape times an azimuth function fails, at make_model.
  // The separated tables reproduce the basis at every element (what the rotor loop computes with).
  for (int i = 0; i < n; ++i) {
    const int g = t.state_group[static_cast<std::size_t>(i)];
    for (int j = 0; j < nj; ++j) {
      for (int k = 0; k < nk; ++k) {
        const double f = basis[static_cast<std::size_t>(i) * ne + static_cast<std::size_t>(j * nk + k)];
        const double s = t.group_radial[static_cast<std::size_t>(j * kMaxInflowStates + g)] *
                         t.state_azimuth[static_cast<std::size_t>(i * kp + k)];
        if (std::abs(f - s) > 1e-12 * (1.0 + std::abs(f))) {
          throw std::logic_error("inflow state " + std::to_string(i) +
                                 ": basis is not a radial shape times an azimuth function (inflow_basis)");
        }
      }
    }
  }
}

}  // namespace

int default_azimuth_stations(const InflowParams& inflow) {
  const int m = inflow.kind == InflowKind::Uniform ? 0 : std::max(inflow.max_harmonic, 1);
  return std::max({8, m + 6, 2 * m + 2});
}

int azimuth_station_count(const RotorParams& rotor) {
  return rotor.azimuth_stations > 0 ? rotor.azimuth_stations : default_azimuth_stations(rotor.inflow);
}

namespace {

// The azimuth function of every inflow state, a_i cos(m_i psi) or a_i sin(m_i psi), from the separated
// basis of equally spaced stations (t.state_azimuth): the largest discrete Fourier coefficient up to the
// Nyquist harmonic, then checked at every station (a basis of another form fails here, at make_model).
BladeAzimuthFunctions azimuth_functions(const RotorTables& t) {
  BladeAzimuthFunctions f;
  const int nk = t.azimuth.count;
  for (int i = 0; i < t.inflow_states; ++i) {
    const double* q = t.state_azimuth.data() + static_cast<std::size_t>(i * t.azimuth_padded);
    double best = -1.0;
    for (int m = 0; 2 * m < nk && m <= 5; ++m) {
      for (bool sine : {false, true}) {
        if (sine && m == 0) continue;
        double c = 0.0, norm = 0.0;
        for (int k = 0; k < nk; ++k) {
          const double g = sine ? std::sin(m * t.azimuth.psi_rad[k]) : std::cos(m * t.azimuth.psi_rad[k]);
          c += q[k] * g;
          norm += g * g;
        }
        if (std::abs(c) / std::sqrt(norm) > best) {
          best = std::abs(c) / std::sqrt(norm);
          f.harmonic[static_cast<std::size_t>(i)] = m;
          f.sine[static_cast<std::size_t>(i)] = sine;
          f.amplitude[static_cast<std::size_t>(i)] = c / norm;
        }
      }
    }
    for (int k = 0; k < nk; ++k) {
      const double m = f.harmonic[static_cast<std::size_t>(i)], a = f.amplitude[static_cast<std::size_t>(i)];
      const double g = f.sine[static_cast<std::size_t>(i)] ? std::sin(m * t.azimuth.psi_rad[k]) : std::cos(m * t.azimuth.psi_rad[k]);
      if (std::abs(q[k] - a * g) > 1e-12 * (1.0 + std::abs(q[k]))) {
        throw std::logic_error("inflow state " + std::to_string(i) + ": azimuth function is not one harmonic");
      }
    }
  }
  return f;
}

// Tables of a rotor of individual blades: the inflow basis separated on the equally spaced stations of the
// multiblade rotor (enough to resolve every harmonic), then the stations replaced by the N blades.
RotorTables make_individual_rotor_tables(const RotorParams& rotor) {
  const int n = rotor.blades;
  if (n < 1 || n > kMaxIndividualBlades) {
    throw std::invalid_argument("rotor '" + rotor.name + "': " + std::to_string(n) +
                                " individual blades exceed the limit " + std::to_string(kMaxIndividualBlades));
  }
  RotorParams multi = rotor;
  multi.blade_model = BladeModel::Multiblade;
  multi.azimuth_stations = 0;
  RotorTables t = make_rotor_tables(multi);
  const BladeAzimuthFunctions f = azimuth_functions(t);
  t.individual_blades = n;
  t.blade_azimuth = f;
  t.azimuth = AzimuthStations{};
  t.azimuth.count = n;
  for (int k = 0; k < n; ++k) {
    t.azimuth.psi_rad[k] = 2.0 * std::numbers::pi * k / n;
    t.azimuth.cos_psi[k] = std::cos(t.azimuth.psi_rad[k]);
    t.azimuth.sin_psi[k] = std::sin(t.azimuth.psi_rad[k]);
    t.azimuth.weight[k] = 1.0;
  }
  // Up to 4 blades in half a station vector (the loops over the blades of rotor.cpp and flapping.cpp run on
  // 4 lanes), else one whole vector.
  t.azimuth_padded = n <= kAzimuthLanes / 2 ? kAzimuthLanes / 2 : kAzimuthLanes;
  const auto groups = t.group_radial;
  const auto group_of = t.state_group;
  const auto scale = t.forcing_scale;
  const int ng = t.inflow_groups;
  tabulate_elements(multi, t);  // element geometry on the N stations (its inflow separation is replaced below)
  t.group_radial = groups;
  t.state_group = group_of;
  t.forcing_scale = scale;
  t.inflow_groups = ng;
  BladeStationsAt at;
  individual_blade_stations(t, 0.0, at);
  t.state_azimuth.assign(at.state_azimuth.begin(), at.state_azimuth.begin() + t.inflow_states * t.azimuth_padded);
  for (int k = 0; k < kAzimuthLanes; ++k) {
    const BladeDifference d = k < n ? rotor.blade_differences[static_cast<std::size_t>(k)] : BladeDifference{};
    t.blade_pitch_offset_rad[static_cast<std::size_t>(k)] = d.pitch_offset_rad;
    t.blade_mass_factor[static_cast<std::size_t>(k)] = d.mass_factor;
    t.blade_spring_factor[static_cast<std::size_t>(k)] = d.flap_spring_factor;
  }
  return t;
}

}  // namespace

// The blades' azimuths by angle addition from the stations at Psi = 0 (one sincos), the harmonics m psi_k by
// the recurrence cos((m+1) psi) = cos(m psi) cos psi - sin(m psi) sin psi, sin((m+1) psi) = sin(m psi) cos psi +
// cos(m psi) sin psi (vectorized over the blades).
void individual_blade_stations(const RotorTables& t, double psi_rad, BladeStationsAt& out) {
  const int n = t.individual_blades;
  BladeStationsAt::Stations& a = out.stations;
  a.count = n;
  const double c0 = std::cos(psi_rad), s0 = std::sin(psi_rad);
  const AzimuthStations& at0 = t.azimuth;  // the blades at Psi = 0, zero beyond n
  constexpr int kHarmonics = 6;            // m = 0 .. 5 (the largest Peters-He harmonic)
  alignas(64) double cm[kHarmonics][kAzimuthLanes], sm[kHarmonics][kAzimuthLanes];
  const int kp = t.azimuth_padded;  // the lanes beyond are never read
#pragma omp simd
  for (int k = 0; k < kp; ++k) {
    const double c = c0 * at0.cos_psi[k] - s0 * at0.sin_psi[k], s = s0 * at0.cos_psi[k] + c0 * at0.sin_psi[k];
    a.psi_rad[k] = psi_rad + at0.psi_rad[k];
    a.cos_psi[k] = c;
    a.sin_psi[k] = s;
    a.weight[k] = at0.weight[k];
    cm[0][k] = at0.weight[k];
    sm[0][k] = 0.0;
    for (int m = 1; m < kHarmonics; ++m) {
      cm[m][k] = cm[m - 1][k] * c - sm[m - 1][k] * s;
      sm[m][k] = sm[m - 1][k] * c + cm[m - 1][k] * s;
    }
  }
  const BladeAzimuthFunctions& f = t.blade_azimuth;
  for (int i = 0; i < t.inflow_states; ++i) {
    const std::size_t si = static_cast<std::size_t>(i);
    const double* g = f.sine[si] ? sm[f.harmonic[si]] : cm[f.harmonic[si]];
    double* q = out.state_azimuth.data() + i * kp;
    const double amp = f.amplitude[si];
#pragma omp simd
    for (int k = 0; k < kp; ++k) q[k] = amp * g[k];
  }
}

RotorTables make_rotor_tables(const RotorParams& rotor) {
  if (rotor.blade_model == BladeModel::Individual) return make_individual_rotor_tables(rotor);
  const BladeParams& b = rotor.blade;
  // Geometry and speed checks (the config reader reports these with file:line first).
  if (!(rotor.radius_m > b.root_cutout_m) || !(b.root_cutout_m >= b.hinge_offset_m) || !(b.hinge_offset_m >= 0.0)) {
    throw std::invalid_argument("rotor '" + rotor.name +
                                "': need radius > root_cutout >= hinge_offset >= 0");
  }
  if (!(rotor.nominal_speed_rad_s > 0.0) || rotor.blades < 1 || !(b.flap_inertia_kgm2 > 0.0)) {
    throw std::invalid_argument("rotor '" + rotor.name + "': need speed > 0, blades >= 1, flap inertia > 0");
  }
  RotorTables t;
  t.blade = make_blade_stations(b, rotor.radius_m);
  t.azimuth = make_azimuth_stations(azimuth_station_count(rotor));
  t.mirrored = rotor.direction == RotationDirection::Clockwise;
  t.polar_norm = simd_clones_use_avx512() ? PolarNorm::kNewton : PolarNorm::kSquareRoot;
  t.disc_area_m2 = std::numbers::pi * rotor.radius_m * rotor.radius_m;
  t.tip_speed_mps = rotor.nominal_speed_rad_s * rotor.radius_m;
  t.tan_delta3 = std::tan(b.pitch_flap_coupling_rad);
  t.azimuth_padded = (t.azimuth.count + kAzimuthLanes - 1) / kAzimuthLanes * kAzimuthLanes;
  t.airfoil = make_airfoil_kernel(b.airfoil);
  t.peters_he = make_peters_he_table(rotor.inflow);
  tabulate_elements(rotor, t);
  return t;
}

}  // namespace helix::model
