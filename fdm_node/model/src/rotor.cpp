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

// Per-station arrays of the blade-element loop, padded to a multiple of kAzimuthLanes (padding entries are
// zero, which makes every load of a padding station exactly zero).
using StationArray = std::array<double, kMaxAzimuthStations>;

// Wraps an angle a in [-3 pi, 3 pi] into [-pi, pi] (NaN passes through); selects only.
inline double wrap_pi(double a) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  const double lo = a < -std::numbers::pi ? a + two_pi : a;
  return a > std::numbers::pi ? a - two_pi : lo;
}

// What the radial loop needs of one azimuth station k: element velocities at hinge distance s are
// U_T = a_T + s b_T and U_P = a_P + s b_P + lambda v_in (v_in = Omega R cos beta: lambda along e_n),
// the blade pitch theta with its sine and cosine, and cos beta for the thrust share.
struct StationKinematics {
  alignas(64) StationArray a_T, b_T, a_P, b_P, v_in, theta, sin_theta, cos_theta;
};

// Blade flap, frame and element velocity coefficients at every azimuth station (vectorized over k).
// Rigid-blade element velocity relative to the air (Johnson §5.1, vector form): hub velocity, rotation of
// the azimuth frame (body rates + shaft rotation) at the hinge, blade angular velocity (incl. flap rate)
// along the blade. U_T = v . e_t (positive in the direction of rotation), U_P = v . e_n (positive for air
// flowing down through the blade, i.e. blade moving up relative to the air). Frame: the blade triad of rotor.hpp
// (e_r = (-c, s, 0), e_t = (s, c, 0), e_b = cos beta e_r - sin beta e_z, e_n = -sin beta e_r - cos beta e_z),
// written out in components here so the loop vectorizes. Flap of the blade at azimuth psi from the multiblade
// coordinates (Johnson, "Helicopter Theory" §8.4): beta = b0 + b1c cos psi + b1s sin psi,
// beta_dot = b0' + (b1c' + Omega b1s) cos psi + (b1s' - Omega b1c) sin psi.
[[gnu::always_inline]] inline void station_kinematics(const RotorParams& rotor, const RotorTables& t, const Eigen::Vector3d& theta_rad,
                        const FlapState& flap, const HubKinematics& kin, StationKinematics& sk,
                        RotorAero& aero) {
  const AzimuthStations& az = t.azimuth;
  const double omega = rotor.nominal_speed_rad_s;
  const double e = rotor.blade.hinge_offset_m;
  const double b0 = flap.beta[0], b1c = flap.beta[1], b1s = flap.beta[2];
  const double bd0 = flap.beta_dot[0], bdc = flap.beta_dot[1] + omega * b1s, bds = flap.beta_dot[2] - omega * b1c;
  const double wx = kin.omega_R.x(), wy = kin.omega_R.y(), wz = kin.omega_R.z() - omega;  // w_az = w - Omega e_z
  const double vx = kin.v_air_R.x(), vy = kin.v_air_R.y(), vz = kin.v_air_R.z();
  const double th0 = theta_rad[0], th1c = theta_rad[1], th1s = theta_rad[2];
  const int nk = az.count;
#pragma omp simd
  for (int k = 0; k < t.azimuth_padded; ++k) {
    const double c = az.cos_psi[k], s = az.sin_psi[k];
    const double beta = b0 + b1c * c + b1s * s;
    const double beta_dot = bd0 + bdc * c + bds * s;
    double sb = 0.0, cb = 1.0;
    fast_sincos(beta, sb, cb);
    // e_t, e_b, e_n components (e_r = (-c, s, 0)).
    const double ebx = -cb * c, eby = cb * s, ebz = -sb;
    const double enx = sb * c, eny = -sb * s, enz = -cb;
    // Hinge velocity v + w_az x (e e_r); velocity per unit s (w_az - beta_dot e_t) x e_b.
    const double vhx = vx - wz * e * s, vhy = vy - wz * e * c, vhz = vz + e * (wx * s + wy * c);
    const double wbx = wx - beta_dot * s, wby = wy - beta_dot * c;
    const double vsx = wby * ebz - wz * eby, vsy = wz * ebx - wbx * ebz, vsz = wbx * eby - wby * ebx;
    const bool real = k < nk;  // padding stations: zero velocities -> zero loads
    sk.a_T[k] = real ? vhx * s + vhy * c : 0.0;
    sk.b_T[k] = real ? vsx * s + vsy * c : 0.0;
    sk.a_P[k] = real ? vhx * enx + vhy * eny + vhz * enz : 0.0;
    sk.b_P[k] = real ? vsx * enx + vsy * eny + vsz * enz : 0.0;
    sk.v_in[k] = real ? t.tip_speed_mps * cb : 0.0;
    // Blade pitch at this azimuth with pitch-flap (delta_3) coupling.
    const double theta = th0 + th1c * c + th1s * s - t.tan_delta3 * beta;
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
}

// One blade element at every azimuth station k of radial station j (vector lane k): its normal and
// tangential force. lambda: induced inflow ratio.
struct RadialStation {
  double s, q, twist, cos_twist, sin_twist;  // hinge distance, rho/2 c dr, built-in twist
};

struct ElementLoads {
  double f_n, f_t;
};

[[gnu::always_inline]] inline ElementLoads element(const AirfoilKernel& foil, const StationKinematics& sk,
                                                   const RadialStation& r, int k, double lambda) {
  const double u_t = sk.a_T[k] + r.s * sk.b_T[k];
  const double u_p = sk.a_P[k] + r.s * sk.b_P[k] + lambda * sk.v_in[k];
  // U, 1/U (0 for U = 0) and the inflow angle; fast_polar's angle agrees with std::atan2 to
  // kFastAtan2MaxError_rad, U and 1/U with sqrt to kFastRsqrtMaxRelError (fast_math.hpp).
  double u = 0.0, inv_u = 0.0;
  const double alpha = wrap_pi(sk.theta[k] + r.twist - fast_polar(u_p, u_t, u, inv_u));
  const double s_phi = u_p * inv_u, c_phi = u_t * inv_u;
  const double s_th = sk.sin_theta[k] * r.cos_twist + sk.cos_theta[k] * r.sin_twist;  // theta + twist
  const double c_th = sk.cos_theta[k] * r.cos_twist - sk.sin_theta[k] * r.sin_twist;
  const AirfoilCoefficients c = airfoil_evaluate(foil, alpha, s_th * c_phi - c_th * s_phi, c_th * c_phi + s_th * s_phi);
  const double q = r.q * u;
  return {q * (c.cl * u_t - c.cd * u_p), -q * (c.cl * u_p + c.cd * u_t)};
}

// All radial stations. N > 0: the inflow model's state count known at compile time (uniform 1,
// Pitt-Peters 3), with the tabulated basis; N = 0: Peters-He, any count, with the separable tables.
// KP > 0: the padded station count known at compile time (one or two registers of stations), else
// t.azimuth_padded. tau[i KP + k] accumulates the forcing of state i per station.
template <int N, int KP>
[[gnu::always_inline]] inline void radial_sweep(const RotorParams& rotor, const RotorTables& t, const StationKinematics& sk,
                                                const double* inflow, double density_kg_m3, double ct_scale,
                                                RotorAero& aero, double* tau) {
  const BladeStations& bl = t.blade;
  const int n = N > 0 ? N : t.inflow_states;
  const int kp = KP > 0 ? KP : t.azimuth_padded;
  alignas(64) StationArray lambda, d_ct;
  for (int j = 0; j < bl.count; ++j) {
    const RadialStation r{bl.r_m[j] - rotor.blade.hinge_offset_m, 0.5 * density_kg_m3 * bl.chord_m[j] * bl.dr_m[j],
                          bl.twist_rad[j], t.cos_twist[j], t.sin_twist[j]};
    // The tabulated basis and unit forcing of station j (uniform and Pitt-Peters only).
    const double* phi = N > 0 ? t.inflow_phi.data() + static_cast<std::size_t>(j * n * kp) : nullptr;
    const double* unit_tau = N > 0 ? t.inflow_tau.data() + static_cast<std::size_t>(j * n * kp) : nullptr;
    // Induced inflow ratio at (j, k): from the tabulated basis (N > 0), or from the separable Peters-He
    // basis, lambda = sum_h A_h(j) H_h(k) with A_h(j) = sum_{i: h_i = h} R_i(j) x_i (RotorTables).
    if constexpr (N > 0) {
#pragma omp simd
      for (int k = 0; k < kp; ++k) {
        double lam = 0.0;
        for (int i = 0; i < N; ++i) lam += phi[i * kp + k] * inflow[i];
        lambda[k] = lam;
      }
    } else {
      std::array<double, kMaxHarmonics> A{};
      for (int i = 0; i < n; ++i) {
        A[static_cast<std::size_t>(t.state_harmonic[static_cast<std::size_t>(i)])] +=
            t.radial_basis[static_cast<std::size_t>(i * bl.count + j)] * inflow[i];
      }
#pragma omp simd
      for (int k = 0; k < kp; ++k) lambda[k] = A[0] * t.azimuth_function[static_cast<std::size_t>(k)];
      for (int h = 1; h < t.harmonics; ++h) {
        const double a_h = A[static_cast<std::size_t>(h)];
        const double* H = t.azimuth_function.data() + static_cast<std::size_t>(h * kp);
#pragma omp simd
        for (int k = 0; k < kp; ++k) lambda[k] += a_h * H[k];
      }
    }
    // Element loads added to the station sums; the element's thrust share (upward, all blades, azimuth
    // mean) forces the inflow model.
#pragma omp simd
    for (int k = 0; k < kp; ++k) {
      const ElementLoads e = element(t.airfoil, sk, r, k, lambda[k]);
      aero.f_n[k] += e.f_n;
      aero.f_t[k] += e.f_t;
      aero.m_n[k] += r.s * e.f_n;
      aero.m_t[k] += r.s * e.f_t;
      d_ct[k] = ct_scale * e.f_n * aero.cos_beta[k];
    }
    if constexpr (N > 0) {
      for (int i = 0; i < N; ++i) {
#pragma omp simd
        for (int k = 0; k < kp; ++k) tau[i * kp + k] += d_ct[k] * unit_tau[i * kp + k];
      }
    } else {
      // Separable forcing: tau[i K + k] accumulates W_i(j) dCT(j, k); the azimuth function is applied once,
      // after the sweep.
      for (int i = 0; i < n; ++i) {
        const double w = t.radial_forcing[static_cast<std::size_t>(i * bl.count + j)];
#pragma omp simd
        for (int k = 0; k < kp; ++k) tau[i * kp + k] += d_ct[k] * w;
      }
    }
  }
}

// The sweep for the state count N with the padded station count known at compile time where it is one or
// two registers of stations.
template <int N>
[[gnu::always_inline]] inline void radial_sweep_dispatch(const RotorParams& rotor, const RotorTables& t, const StationKinematics& sk,
                           const double* inflow, double density_kg_m3, double ct_scale, RotorAero& aero, double* tau) {
  switch (t.azimuth_padded) {
    case kAzimuthLanes: radial_sweep<N, kAzimuthLanes>(rotor, t, sk, inflow, density_kg_m3, ct_scale, aero, tau); break;
    case 2 * kAzimuthLanes:
      radial_sweep<N, 2 * kAzimuthLanes>(rotor, t, sk, inflow, density_kg_m3, ct_scale, aero, tau);
      break;
    default: radial_sweep<N, 0>(rotor, t, sk, inflow, density_kg_m3, ct_scale, aero, tau); break;
  }
}

}  // namespace

// Radial loop outside, azimuth stations inside (one vector lane per station). Per element: inflow from the
// tabulated basis, U = sqrt(U_T^2 + U_P^2), inflow angle phi = atan2(U_P, U_T), angle of attack
// alpha = theta + twist - phi over the full range (Leishman §3.2), sin/cos alpha by angle addition from
// theta, twist and (U_T, U_P) / U, the airfoil (airfoil_evaluate), lift normal to and drag along the
// relative wind: dF = q (cl (U_T e_n - U_P e_t) - cd (U_T e_t + U_P e_n)) with q = rho/2 U c dr.
HELIX_SIMD_CLONES
void rotor_aerodynamics(const RotorParams& rotor, const RotorTables& t, const Eigen::Vector3d& theta_rad,
                        const FlapState& flap, const double* inflow, const HubKinematics& kin,
                        double density_kg_m3, RotorAero& aero) {
  const AzimuthStations& az = t.azimuth;
  const double e = rotor.blade.hinge_offset_m;
  const double share = static_cast<double>(rotor.blades) / az.count;  // blades per azimuth station
  const double ct_norm = density_kg_m3 * t.disc_area_m2 * t.tip_speed_mps * t.tip_speed_mps;
  const double ct_scale = ct_norm > 0.0 ? share / ct_norm : 0.0;
  const int n = t.inflow_states;
  const int kp = t.azimuth_padded;
  StationKinematics sk;
  station_kinematics(rotor, t, theta_rad, flap, kin, sk, aero);
  // Per-station sums over the blade: normal and tangential force, their moments about the hinge.
  for (int k = 0; k < kp; ++k) aero.f_n[k] = aero.f_t[k] = aero.m_n[k] = aero.m_t[k] = 0.0;
  alignas(64) std::array<double, kMaxInflowStates * kMaxAzimuthStations> tau;
  for (int i = 0; i < n * kp; ++i) tau[i] = 0.0;
  // Uniform and Pitt-Peters: the tabulated basis with the state count known at compile time; Peters-He
  // (any truncation, also one with 3 states): the separable tables.
  switch (t.harmonics > 0 ? 0 : n) {
    case 1: radial_sweep_dispatch<1>(rotor, t, sk, inflow, density_kg_m3, ct_scale, aero, tau.data()); break;
    case 3: radial_sweep_dispatch<3>(rotor, t, sk, inflow, density_kg_m3, ct_scale, aero, tau.data()); break;
    default: radial_sweep_dispatch<0>(rotor, t, sk, inflow, density_kg_m3, ct_scale, aero, tau.data()); break;
  }
  for (int i = 0; i < n; ++i) {
    // Peters-He (separable tables): the state's azimuth function applied here; padding stations have H = 0.
    const double* H = t.harmonics > 0 ? t.azimuth_function.data() +
                                            static_cast<std::size_t>(t.state_harmonic[static_cast<std::size_t>(i)] * kp)
                                      : nullptr;
    double sum = 0.0;
    for (int k = 0; k < kp; ++k) sum += H ? H[k] * tau[i * kp + k] : tau[i * kp + k];
    aero.inflow_forcing[i] = sum;
  }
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
