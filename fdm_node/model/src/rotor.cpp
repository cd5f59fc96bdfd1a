// Main rotor, stage 1: blade-element aerodynamics over radial and azimuth stations (rotor.hpp).
// Sources: Johnson, "Helicopter Theory" §2.3, §5.1 (blade-element velocities U_T, U_P, section loads);
// Padfield, "Helicopter Flight Dynamics" 2nd ed. §3.2.1 (rotor loads in hub axes); Leishman, "Principles of
// Helicopter Aerodynamics" 2nd ed. §3.2 (blade-element theory, inflow angle phi = atan(U_P / U_T)).
#include "helix/model/rotor.hpp"

#include "simd_clones.hpp"

#include "helix/model/airfoil.hpp"
#include "helix/model/fast_math.hpp"

#include <cmath>
#include <numbers>

namespace helix::model {
namespace {

// Per-station arrays of the blade-element loop, extended by kElementLanes - 1 entries that repeat the first
// stations (entry K + k = entry k), so that the azimuth stations of kElementLanes consecutive elements,
// k0, k0 + 1, ... (mod K), are one contiguous run starting at k0 < K.
constexpr int kWrappedStations = kMaxAzimuthStations + kElementLanes;
// Lanes, lane_sums8 and any_lane_not_negative (simd_clones.hpp) hold one vector of stations or elements.
static_assert(kLanes == kAzimuthLanes && kLanes == kElementLanes);
using WrappedArray = std::array<double, kWrappedStations>;

// Wraps an angle a in [-3 pi, 3 pi] into [-pi, pi] (NaN passes through); selects only.
inline double wrap_pi(double a) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  const double lo = a < -std::numbers::pi ? a + two_pi : a;
  return a > std::numbers::pi ? a - two_pi : lo;
}

// What the element loop needs of one azimuth station k: element velocities at hinge distance s are
// U_T = a_T + s b_T and U_P = a_P + s b_P + lambda v_in (v_in = Omega R cos beta: lambda along e_n),
// the blade pitch theta with its sine and cosine, and the element's thrust share per unit normal force,
// ct_share = cos beta times the C_T scale (without the density, which cancels against the loads').
struct StationKinematics {
  alignas(64) WrappedArray a_T, b_T, a_P, b_P, v_in, theta, sin_theta, cos_theta, ct_share;
};

// One station's flap and pitch angles, their sines and cosines, and the flap rate (station_kinematics).
[[gnu::always_inline]] inline void station_angles(int k, double beta, double beta_dot, double theta,
                                                  StationKinematics& sk, RotorAero& aero) {
  double sb = 0.0, cb = 1.0;
  fast_sincos(beta, sb, cb);
  double st = 0.0, ct = 1.0;
  fast_sincos(theta, st, ct);
  sk.theta[k] = theta;
  sk.sin_theta[k] = st;
  sk.cos_theta[k] = ct;
  aero.beta[k] = beta;
  aero.beta_dot[k] = beta_dot;
  aero.cos_beta[k] = cb;
  aero.sin_beta[k] = sb;
}

// Blade flap, frame and element velocity coefficients at every azimuth station (vectorized over k).
// Rigid-blade element velocity relative to the air (Johnson §5.1, vector form): hub velocity, rotation of
// the azimuth frame (body rates + shaft rotation) at the hinge, blade angular velocity (incl. flap rate)
// along the blade. U_T = v . e_t (positive in the direction of rotation), U_P = v . e_n (positive for air
// flowing down through the blade, i.e. blade moving up relative to the air). Frame: the blade triad of rotor.hpp
// (e_r = (-c, s, 0), e_t = (s, c, 0), e_b = cos beta e_r - sin beta e_z, e_n = -sin beta e_r - cos beta e_z),
// written out in components here so the loop vectorizes. Flap of the blade at azimuth psi from the multiblade
// coordinates (Johnson, "Helicopter Theory" §8.4): beta = b0 + b1c cos psi + b1s sin psi,
// beta_dot = b0' + (b1c' + Omega b1s) cos psi + (b1s' - Omega b1c) sin psi.
// Individual blades (blade_flap given: the N flap angles, then the N flap rates): each station is a blade,
// its flap its own state, its pitch with the blade's pitch offset.
template <class Stations>  // AzimuthStations, or BladeStationsAt::Stations
[[gnu::always_inline]] inline void station_kinematics(const RotorParams& rotor, const RotorTables& t,
                        const Stations& az, const Eigen::Vector3d& theta_rad, const FlapState& flap,
                        const double* blade_flap, const HubKinematics& kin, double omega, double ct_scale,
                        StationKinematics& sk, RotorAero& aero) {
  const double e = rotor.blade.hinge_offset_m;
  const double b0 = flap.beta[0], b1c = flap.beta[1], b1s = flap.beta[2];
  const double bd0 = flap.beta_dot[0], bdc = flap.beta_dot[1] + omega * b1s, bds = flap.beta_dot[2] - omega * b1c;
  const double wx = kin.omega_R.x(), wy = kin.omega_R.y(), wz = kin.omega_R.z() - omega;  // w_az = w - Omega e_z
  const double vx = kin.v_air_R.x(), vy = kin.v_air_R.y(), vz = kin.v_air_R.z();
  const double th0 = theta_rad[0], th1c = theta_rad[1], th1s = theta_rad[2];
  const int nk = az.count;
  const int kp = t.azimuth_padded;
  // Two loops over the padded stations: the flap and pitch angles with their sines and cosines, then the
  // velocity coefficients. (As one loop GCC does not if-convert the body, and splits it at the padding
  // select into a vector loop to K with a scalar remainder.)
  if (blade_flap == nullptr) {
#pragma omp simd
    for (int k = 0; k < kp; ++k) {
      const double c = az.cos_psi[k], s = az.sin_psi[k];
      const double beta = b0 + b1c * c + b1s * s;
      // Blade pitch at this azimuth with pitch-flap (delta_3) coupling.
      station_angles(k, beta, bd0 + bdc * c + bds * s, th0 + th1c * c + th1s * s - t.tan_delta3 * beta, sk, aero);
    }
  } else {
    const int n = t.individual_blades;
    alignas(64) double beta_k[kAzimuthLanes] = {}, rate_k[kAzimuthLanes] = {};
    for (int k = 0; k < n; ++k) beta_k[k] = blade_flap[k], rate_k[k] = blade_flap[n + k];
#pragma omp simd
    for (int k = 0; k < kp; ++k) {
      const double c = az.cos_psi[k], s = az.sin_psi[k];
      const double beta = beta_k[k];
      station_angles(k, beta, rate_k[k],
                     th0 + th1c * c + th1s * s + t.blade_pitch_offset_rad[static_cast<std::size_t>(k)] - t.tan_delta3 * beta,
                     sk, aero);
    }
  }
  // Vectorized over the stations (tests/model/check_vectorized.py).
#pragma omp simd
  for (int k = 0; k < kp; ++k) {
    const double c = az.cos_psi[k], s = az.sin_psi[k];
    const double cb = aero.cos_beta[k], sb = aero.sin_beta[k], beta_dot = aero.beta_dot[k];
    // e_t, e_b, e_n components (e_r = (-c, s, 0)).
    const double ebx = -cb * c, eby = cb * s, ebz = -sb;
    const double enx = sb * c, eny = -sb * s, enz = -cb;
    // Hinge velocity v + w_az x (e e_r); velocity per unit s (w_az - beta_dot e_t) x e_b.
    const double vhx = vx - wz * e * s, vhy = vy - wz * e * c, vhz = vz + e * (wx * s + wy * c);
    const double wbx = wx - beta_dot * s, wby = wy - beta_dot * c;
    const double vsx = wby * ebz - wz * eby, vsy = wz * ebx - wbx * ebz, vsz = wbx * eby - wby * ebx;
    // Padding stations: zero velocities -> zero loads, by a weight from the table (with a select on k < K,
    // GCC splits the loop there into a loop to K, with a scalar remainder, and memsets).
    const double w = az.weight[k];
    sk.a_T[k] = w * (vhx * s + vhy * c);
    sk.b_T[k] = w * (vsx * s + vsy * c);
    sk.a_P[k] = w * (vhx * enx + vhy * eny + vhz * enz);
    sk.b_P[k] = w * (vsx * enx + vsy * eny + vsz * enz);
    sk.v_in[k] = w * (t.tip_speed_mps * cb);
    sk.ct_share[k] = w * (ct_scale * cb);
  }
  // The wrapped entries (K + k -> k) that the element loop reads (RotorTables::wrapped_stations; none when K
  // is a multiple of kElementLanes). At most K of them copy from entries that are not themselves copies (a
  // loop without dependences, vectorized: 4 blades wrap 4); more than K (K = 1, 2, 3, 5) wrap more than once,
  // hence in order.
  const int m = t.wrapped_stations;
  if (m == 0) return;
  for (double* a : {sk.a_T.data(), sk.b_T.data(), sk.a_P.data(), sk.b_P.data(), sk.v_in.data(), sk.theta.data(),
                    sk.sin_theta.data(), sk.cos_theta.data(), sk.ct_share.data()}) {
    if (m <= nk) {
      double* to = a + nk;
#pragma GCC ivdep
      for (int k = 0; k < m; ++k) to[k] = a[k];
    } else {
      for (int k = nk; k < nk + m; ++k) a[k] = a[k - nk];
    }
  }
}

// The blade-element loop in two stages per element (rotor_aerodynamics' comment has the formulas): the
// flow (velocities, inflow angle, angle of attack, 1/U, q = c dr / 2 U) and the loads (airfoil, normal and
// tangential force per unit density). Each element is a long dependency chain with little work beside it;
// split in two, each pass is short enough that the processor overlaps several vectors' chains (measured
// 2-5 % faster than one pass at 8 and 10 stations). The flow also gives how far alpha lies beyond the
// airfoil's small-AoA range (negative inside), so that the loads of a vector of elements all inside it skip
// the large-AoA model and its sin/cos alpha (airfoil_small_aoa, equal there to airfoil_evaluate).
struct ElementFlow {
  double u_t, u_p, alpha, inv_u, q_u, beyond;
};

// Flow at one element: geometry of radial station j from RotorTables' element tables (index e), azimuth
// station k, induced inflow ratio lambda.
template <PolarNorm kNorm>
[[gnu::always_inline]] inline ElementFlow element_flow(const RotorTables& t, const StationKinematics& sk, int e, int k,
                                                      double lambda) {
  const double s = t.element_s_m[static_cast<std::size_t>(e)];
  const double u_t = sk.a_T[k] + s * sk.b_T[k];
  const double u_p = sk.a_P[k] + s * sk.b_P[k] + lambda * sk.v_in[k];
  // U, 1/U (0 for U = 0) and the inflow angle; fast_polar's angle agrees with std::atan2 to
  // kFastAtan2MaxError_rad, U and 1/U with sqrt to rounding or kFastRsqrtMaxRelError (fast_math.hpp).
  double u = 0.0, inv_u = 0.0;
  const double alpha = wrap_pi(sk.theta[k] + t.element_twist_rad[static_cast<std::size_t>(e)] -
                               fast_polar<kNorm>(u_p, u_t, u, inv_u));
  const double over = alpha - t.airfoil.alpha_max, under = t.airfoil.alpha_min - alpha;
  return {u_t, u_p, alpha, inv_u, t.element_half_chord_dr[static_cast<std::size_t>(e)] * u,
          over > under ? over : under};
}

// sin and cos of the angle of attack alpha = (theta + twist) - phi by angle addition, from the station's
// pitch, the element's twist and (sin phi, cos phi) = (U_P, U_T) / U.
[[gnu::always_inline]] inline void element_alpha_sincos(const RotorTables& t, const StationKinematics& sk, int e,
                                                        int k, double u_t, double u_p, double inv_u,
                                                        double& sin_alpha, double& cos_alpha) {
  const double s_phi = u_p * inv_u, c_phi = u_t * inv_u;
  const double cos_tw = t.element_cos_twist[static_cast<std::size_t>(e)];
  const double sin_tw = t.element_sin_twist[static_cast<std::size_t>(e)];
  const double s_th = sk.sin_theta[k] * cos_tw + sk.cos_theta[k] * sin_tw;  // theta + twist
  const double c_th = sk.cos_theta[k] * cos_tw - sk.sin_theta[k] * sin_tw;
  sin_alpha = s_th * c_phi - c_th * s_phi;
  cos_alpha = c_th * c_phi + s_th * s_phi;
}

// Elements per chunk of the two-stage loop (the flow of a chunk in L1-resident scratch, then its loads).
constexpr int kElementChunk = 64;
static_assert(kElementChunk % kElementLanes == 0);

// Every element, kElementLanes consecutive elements per pass (e = j K + k, RotorTables), the azimuth
// stations of a pass being the contiguous run k0 .. k0 + kElementLanes - 1 of the wrapped arrays.
// Writes per element the normal and tangential force per unit density and the thrust share dCT.
template <PolarNorm kNorm>
[[gnu::always_inline]] inline void element_sweep(const RotorTables& t, const StationKinematics& sk, const double* lambda,
                                                 double* f_n, double* f_t, double* d_ct) {
  for (int c0 = 0; c0 < t.elements_padded; c0 += kElementChunk) {
    const int c1 = c0 + kElementChunk < t.elements_padded ? c0 + kElementChunk : t.elements_padded;
    alignas(64) double u_t[kElementChunk], u_p[kElementChunk], alpha[kElementChunk], inv_u[kElementChunk],
        q_u[kElementChunk], beyond[kElementChunk];
    for (int e0 = c0; e0 < c1; e0 += kElementLanes) {
      const int k0 = t.element_first_station[static_cast<std::size_t>(e0 / kElementLanes)];
      // Vectorized over the elements (tests/model/check_vectorized.py).
#pragma omp simd
      for (int l = 0; l < kElementLanes; ++l) {
        const int c = e0 - c0 + l;
        const ElementFlow f = element_flow<kNorm>(t, sk, e0 + l, k0 + l, lambda[e0 + l]);
        u_t[c] = f.u_t, u_p[c] = f.u_p, alpha[c] = f.alpha, inv_u[c] = f.inv_u, q_u[c] = f.q_u;
        beyond[c] = f.beyond;
      }
    }
    for (int e0 = c0; e0 < c1; e0 += kElementLanes) {
      const int k0 = t.element_first_station[static_cast<std::size_t>(e0 / kElementLanes)];
      // Lift normal to and drag along the relative wind.
      if (any_lane_not_negative(beyond + (e0 - c0))) {
        // Vectorized over the elements (tests/model/check_vectorized.py).
#pragma omp simd
        for (int l = 0; l < kElementLanes; ++l) {
          const int c = e0 - c0 + l, e = e0 + l;
          double sin_a = 0.0, cos_a = 1.0;
          element_alpha_sincos(t, sk, e, k0 + l, u_t[c], u_p[c], inv_u[c], sin_a, cos_a);
          const AirfoilCoefficients cf = airfoil_evaluate(t.airfoil, alpha[c], sin_a, cos_a);
          const double fn = q_u[c] * (cf.cl * u_t[c] - cf.cd * u_p[c]);
          f_n[e] = fn;
          f_t[e] = -q_u[c] * (cf.cl * u_p[c] + cf.cd * u_t[c]);
          d_ct[e] = fn * sk.ct_share[k0 + l];
        }
      } else {  // every element of the vector inside the small-AoA range
        // Vectorized over the elements (tests/model/check_vectorized.py).
#pragma omp simd
        for (int l = 0; l < kElementLanes; ++l) {
          const int c = e0 - c0 + l, e = e0 + l;
          const AirfoilCoefficients cf = airfoil_small_aoa(t.airfoil, alpha[c]);
          const double fn = q_u[c] * (cf.cl * u_t[c] - cf.cd * u_p[c]);
          f_n[e] = fn;
          f_t[e] = -q_u[c] * (cf.cl * u_p[c] + cf.cd * u_t[c]);
          d_ct[e] = fn * sk.ct_share[k0 + l];
        }
      }
    }
  }
}

// Per element: inflow from the separated basis (RotorTables), U = sqrt(U_T^2 + U_P^2), inflow angle
// phi = atan2(U_P, U_T), angle of attack alpha = theta + twist - phi over the full range (Leishman §3.2),
// sin/cos alpha by angle addition from theta, twist and (U_T, U_P) / U, the airfoil (airfoil_evaluate), lift
// normal to and drag along the relative wind: dF = q (cl (U_T e_n - U_P e_t) - cd (U_T e_t + U_P e_n)) with
// q = rho/2 U c dr. The element loop runs over the flattened (radial, azimuth) grid (element_sweep); the
// induced inflow of every element before it and the inflow forcing after it are products with the
// separated basis, and the per-station sums over the blade follow.
// The stations az with the inflow basis's azimuth functions there (state_azimuth, RotorTables' layout);
// blade_flap as station_kinematics.
// V: the vector of the station sums, Quads (8 lanes), or LowQuad when the stations fit in 4 lanes (the lanes
// beyond are padding whose results are overwritten with zeros).
template <class Stations, class V>
[[gnu::always_inline]] inline void aerodynamics(const RotorParams& rotor, const RotorTables& t,
                                                const Stations& az, const double* state_azimuth,
                                                const Eigen::Vector3d& theta_rad, const FlapState& flap,
                                                const double* blade_flap, const double* inflow,
                                                const HubKinematics& kin, double density_kg_m3,
                                                const RotorSpeed& speed, RotorAero& aero) {
  const double e = rotor.blade.hinge_offset_m;
  const double share = static_cast<double>(rotor.blades) / az.count;  // blades per azimuth station
  const double ct_norm = density_kg_m3 * t.disc_area_m2 * t.tip_speed_mps * t.tip_speed_mps;
  // dCT of an element from its normal force per unit density (the density cancels).
  const double ct_scale = ct_norm > 0.0 ? share * density_kg_m3 / ct_norm : 0.0;
  const int n = t.inflow_states;
  const int nk = az.count;
  const int kp = t.azimuth_padded;
  const int ne = t.elements_padded;
  const int nj = t.blade.count;
  const int ng = t.inflow_groups;
  const double* radial = t.group_radial.data();     // [j kMaxInflowStates + g]
  const double* azimuth = state_azimuth;   // [i kp + k]
  StationKinematics sk;
  station_kinematics(rotor, t, az, theta_rad, flap, blade_flap, kin, speed.omega_rad_s, ct_scale, sk, aero);
  // Induced inflow ratio of every element from the separated basis (RotorTables):
  //   lambda(j, k) = sum_i x_i phi_i(j, k) = sum_g P_g(r_j) A_g(psi_k),  A_g(psi_k) = sum_{i in g} x_i Q_i(psi_k).
  // Row j (the padded stations, vectorized over k) is stored at element j K, in ascending j: its padding
  // lanes (A_g = 0 there, since Q_i is) land on the next row's first elements, which that row overwrites.
  alignas(64) std::array<double, kElementScratch> lambda, f_n, f_t, d_ct;
  alignas(64) double per_group[kMaxInflowStates * kMaxAzimuthStations];  // A_g, then W_g below: [g kp + k]
  for (int q = 0; q < ng * kp; ++q) per_group[q] = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = inflow[i];
    const double* q = azimuth + i * kp;
    double* a = per_group + t.state_group[static_cast<std::size_t>(i)] * kp;
#pragma omp simd
    for (int k = 0; k < kp; ++k) a[k] += x * q[k];
  }
  for (int j = 0; j < nj; ++j) {
    const double* p = radial + j * kMaxInflowStates;
    double* row = lambda.data() + j * nk;
    for (int k0 = 0; k0 < kp; k0 += kAzimuthLanes) {
      V v0 = {}, v1 = {};  // two chains (even and odd groups): half the latency of one
      int g = 0;
      for (; g + 1 < ng; g += 2) {
        v0 += p[g] * load_lanes<V>(per_group + g * kp + k0);
        v1 += p[g + 1] * load_lanes<V>(per_group + (g + 1) * kp + k0);
      }
      if (g < ng) v0 += p[g] * load_lanes<V>(per_group + g * kp + k0);
      store_lanes(row + k0, v0 + v1);
    }
  }
  for (int e = nj * nk; e < ne; ++e) lambda[static_cast<std::size_t>(e)] = 0.0;  // zero-chord padding elements
  if (t.polar_norm == PolarNorm::kNewton) {
    element_sweep<PolarNorm::kNewton>(t, sk, lambda.data(), f_n.data(), f_t.data(), d_ct.data());
  } else {
    element_sweep<PolarNorm::kSquareRoot>(t, sk, lambda.data(), f_n.data(), f_t.data(), d_ct.data());
  }
  // Inflow forcing tau_i = forcing_scale_i sum_(j,k) phi_i(j, k) dCT(j, k) = forcing_scale_i sum_k Q_i(psi_k)
  // W_g(psi_k) with W_g(psi_k) = sum_j P_g(r_j) dCT(j, k): the rows of dCT are read at element j K over the
  // padded stations (the padding lanes read the next row, or the zeros after the last element, and meet
  // Q_i = 0). The sum over k of each state runs in kAzimuthLanes lanes, stored transposed, so that the final
  // sums over the lanes run vectorized over the states instead of one horizontal sum per state.
  for (int q = ne; q < ne + kAzimuthLanes; ++q) d_ct[static_cast<std::size_t>(q)] = 0.0;
  for (int g = 0; g < ng; ++g) {
    for (int k0 = 0; k0 < kp; k0 += kAzimuthLanes) {
      V v0 = {}, v1 = {}, v2 = {}, v3 = {};  // four chains over the radial stations j mod 4
      const double* r = radial + g;      // r[j kMaxInflowStates] = P_g(r_j)
      const double* w = d_ct.data() + k0;  // w + j nk: row j
      int j = 0;
      for (; j + 3 < nj; j += 4) {
        v0 += r[j * kMaxInflowStates] * load_lanes<V>(w + j * nk);
        v1 += r[(j + 1) * kMaxInflowStates] * load_lanes<V>(w + (j + 1) * nk);
        v2 += r[(j + 2) * kMaxInflowStates] * load_lanes<V>(w + (j + 2) * nk);
        v3 += r[(j + 3) * kMaxInflowStates] * load_lanes<V>(w + (j + 3) * nk);
      }
      for (; j < nj; ++j) v0 += r[j * kMaxInflowStates] * load_lanes<V>(w + j * nk);
      store_lanes(per_group + g * kp + k0, (v0 + v1) + (v2 + v3));
    }
  }
  alignas(64) double lanes[kAzimuthLanes][kMaxInflowStates + kAzimuthLanes];
  for (int i = 0; i < n; ++i) {
    const double* q = azimuth + i * kp;
    const double* w = per_group + t.state_group[static_cast<std::size_t>(i)] * kp;
    V partial = {};
    for (int k0 = 0; k0 < kp; k0 += kAzimuthLanes) partial += load_lanes<V>(q + k0) * load_lanes<V>(w + k0);
    alignas(64) double sum[kAzimuthLanes] = {};
    store_lanes(sum, partial);
    for (int l = 0; l < kAzimuthLanes; ++l) lanes[l][i] = sum[l];
  }
  static_assert(kAzimuthLanes == 8, "the lane sum below is written out for 8 lanes");
#pragma omp simd
  for (int i = 0; i < n; ++i) {
    const double sum = ((lanes[0][i] + lanes[1][i]) + (lanes[2][i] + lanes[3][i])) +
                       ((lanes[4][i] + lanes[5][i]) + (lanes[6][i] + lanes[7][i]));
    aero.inflow_forcing[i] = t.forcing_scale[static_cast<std::size_t>(i)] * sum;
  }
  // Per-station sums over the blade: normal and tangential force, their moments about the hinge (padding
  // stations zero), times the density.
  // kAzimuthLanes stations at a time, so that the sums over the radial stations stay in registers; the lanes
  // beyond the last station read the next radial station's elements (or the zeros after the last element)
  // and are overwritten with the padding zeros below.
  for (int l = 0; l < kAzimuthLanes; ++l) f_n[static_cast<std::size_t>(ne + l)] = f_t[static_cast<std::size_t>(ne + l)] = 0.0;
  for (int k0 = 0; k0 < kp; k0 += kAzimuthLanes) {
    // GCC vector extension (simd_clones.hpp): written as 8-lane scalar loops, these sums were compiled to
    // half-width vectors without multiply-adds and a store-to-load stall.
    V fn = {}, ft = {}, mn = {}, mt = {};
    for (int j = 0; j < nj; ++j) {
      const double s = t.blade.r_m[j] - e;
      const V a = load_lanes<V>(f_n.data() + j * nk + k0);
      const V b = load_lanes<V>(f_t.data() + j * nk + k0);
      fn += a;
      ft += b;
      mn += s * a;
      mt += s * b;
    }
    store_lanes(aero.f_n.data() + k0, density_kg_m3 * fn);
    store_lanes(aero.f_t.data() + k0, density_kg_m3 * ft);
    store_lanes(aero.m_n.data() + k0, density_kg_m3 * mn);
    store_lanes(aero.m_t.data() + k0, density_kg_m3 * mt);
  }
  for (int k = nk; k < kp; ++k) aero.f_n[k] = aero.f_t[k] = aero.m_n[k] = aero.m_t[k] = 0.0;
  // Blade force and moment about the hinge: sum s e_b x dF = M_n (e_b x e_n) + M_t (e_b x e_t)
  // = -M_n e_t + M_t e_n (blade triad of rotor.hpp); rotor totals over the stations (padding adds zero).
  aero.stations = az.count;
  double F[3] = {0, 0, 0}, M[3] = {0, 0, 0};
#pragma omp simd reduction(+ : F[:3], M[:3])
  for (int k = 0; k < kp; ++k) {
    const double c = az.cos_psi[k], s = az.sin_psi[k], cb = aero.cos_beta[k], sb = aero.sin_beta[k];
    // force = f_n e_n + f_t e_t; moment about the hub centre = e e_r x force - m_n e_t + m_t e_n.
    const double fx = aero.f_n[k] * sb * c + aero.f_t[k] * s;
    const double fy = -aero.f_n[k] * sb * s + aero.f_t[k] * c;
    const double fz = -aero.f_n[k] * cb;
    F[0] += fx, F[1] += fy, F[2] += fz;
    M[0] += e * s * fz - aero.m_n[k] * s + aero.m_t[k] * sb * c;
    M[1] += e * c * fz - aero.m_n[k] * c - aero.m_t[k] * sb * s;
    M[2] += -e * (c * fy + s * fx) - aero.m_t[k] * cb;
  }
  aero.force_R_total = share * Vec3(F[0], F[1], F[2]);
  aero.moment_R_total = share * Vec3(M[0], M[1], M[2]);
  // Shaft torque: drag moments point along +z_R for a counter-clockwise rotor (rotation about -z_R).
  aero.torque_Nm = aero.moment_R_total.z();
  aero.thrust_coefficient = ct_norm > 0.0 ? -aero.force_R_total.z() / ct_norm : 0.0;
}

}  // namespace

HELIX_SIMD_CLONES
void rotor_aerodynamics(const RotorParams& rotor, const RotorTables& t, const Eigen::Vector3d& theta_rad,
                        const FlapState& flap, const double* inflow, const HubKinematics& kin,
                        double density_kg_m3, const RotorSpeed& speed, RotorAero& aero) {
  aerodynamics<AzimuthStations, Quads>(rotor, t, t.azimuth, t.state_azimuth.data(), theta_rad, flap, nullptr, inflow,
                                       kin, density_kg_m3, speed, aero);
}

HELIX_SIMD_CLONES
void blade_aerodynamics(const RotorParams& rotor, const RotorTables& t, const BladeStationsAt& stations,
                        const Eigen::Vector3d& theta_rad, const double* blade_flap, const double* inflow,
                        const HubKinematics& kin, double density_kg_m3, const RotorSpeed& speed, RotorAero& aero) {
  // Up to 4 blades (4 padded stations): the station sums in one 4-lane vector.
  if (t.azimuth_padded == 4) {
    aerodynamics<BladeStationsAt::Stations, LowQuad>(rotor, t, stations.stations, stations.state_azimuth.data(), theta_rad,
                                                  FlapState{}, blade_flap, inflow, kin, density_kg_m3, speed, aero);
  } else {
    aerodynamics<BladeStationsAt::Stations, Quads>(rotor, t, stations.stations, stations.state_azimuth.data(), theta_rad,
                                                   FlapState{}, blade_flap, inflow, kin, density_kg_m3, speed, aero);
  }
}

void rotor_aerodynamics(const RotorParams& rotor, const RotorTables& t, const Eigen::Vector3d& theta_rad,
                        const FlapState& flap, const double* inflow, const HubKinematics& kin,
                        double density_kg_m3, RotorAero& aero) {
  rotor_aerodynamics(rotor, t, theta_rad, flap, inflow, kin, density_kg_m3, RotorSpeed{rotor.nominal_speed_rad_s, 0.0},
                     aero);
}

double flap_frequency_ratio_squared(const RotorParams& rotor) {
  const BladeParams& b = rotor.blade;
  const double omega = rotor.nominal_speed_rad_s;
  return 1.0 + b.hinge_offset_m * b.first_moment_kgm / b.flap_inertia_kgm2 +
         b.flap_spring_Nm_per_rad / (b.flap_inertia_kgm2 * omega * omega);
}

double lock_number(const RotorParams& rotor, double density_kg_m3) {
  const BladeParams& b = rotor.blade;
  const double chord = 0.5 * (b.root_chord_m + b.tip_chord_m);
  const double r2 = rotor.radius_m * rotor.radius_m;
  return density_kg_m3 * b.airfoil.cl_alpha_per_rad * chord * r2 * r2 / b.flap_inertia_kgm2;
}

}  // namespace helix::model
