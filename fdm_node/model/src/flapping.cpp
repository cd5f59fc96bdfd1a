// Main rotor, stage 2: rigid-blade flap dynamics on an offset hinge, multiblade projection, hub loads.
//
// Per blade (Padfield, "Helicopter Flight Dynamics" 2nd ed. §3.2.1 and App. 3A; Johnson, "Helicopter
// Theory" §5.x, §8.4), written without small-angle kinematic approximations: a rigid blade with mass m,
// first moment S_beta and inertia I_beta about its hinge at e e_r, direction e_b. An element at hinge
// distance s has inertial acceleration a(s) = a_hinge + s e_b'' (rigid body), so
//   int a dm = m a_hinge + S_beta e_b'',   int s e_b x a dm = S_beta e_b x a_hinge + I_beta e_b x e_b''.
// The moment balance about the hinge axis (-e_t) gives the flap equation
//   I_beta beta_ddot = M_aero - S_beta (e_b x f_hinge).(-e_t) - I_beta (e_b x e_b''|_{beta_ddot=0}).(-e_t)
//                      - K_beta (beta - beta_p) - C_beta beta_dot
// with f_hinge the hinge acceleration minus gravity. Expanding e_b'' reproduces the textbook terms:
// centrifugal stiffness I_beta Omega^2 (1 + e S_beta / I_beta) beta for small beta, the gyroscopic
// 2 Omega (p, q) 1/rev terms, the p_dot, q_dot terms and the hub-acceleration (incl. gravity) term.
// The blade's mass is part of the rigid-body mass, so the hub receives the aerodynamic loads minus only
// the inertial loads of the blade motion relative to the body (a - a_rigid_body).
// Every per-station quantity below is written in components (blade triad of rotor.hpp:
// e_r = (-c, s, 0), e_t = (s, c, 0), e_z = (0, 0, 1), e_b = cos b e_r - sin b e_z, e_n = -sin b e_r - cos b e_z)
// so that the loops over azimuth stations vectorize like the aerodynamics of rotor.cpp.
#include "helix/model/rotor.hpp"

#include "simd_clones.hpp"

namespace helix::model {
namespace {

// Small component vector for the vectorized loops (Eigen's Vector3d does not vectorize across stations).
struct V3 {
  double x, y, z;
};
inline V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 operator*(double k, V3 a) { return {k * a.x, k * a.y, k * a.z}; }
inline double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline V3 v3(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

using StationArray = std::array<double, kMaxAzimuthStations>;

// What the hub-load pass needs of each station's inertial kinematics.
struct StationInertia {
  alignas(64) StationArray d_x, d_y, d_z;  // e_b'' - e_b''_rigid without the beta_ddot term
  alignas(64) StationArray a_x, a_y, a_z;  // hinge acceleration relative to the rigid-body motion
};

}  // namespace

HELIX_SIMD_CLONES
RotorDynamics rotor_flap_dynamics(const RotorParams& rotor, const RotorTables& t, const FlapState& flap,
                                  const HubKinematics& kin, const RotorAero& aero) {
  const AzimuthStations& az = t.azimuth;
  const BladeParams& b = rotor.blade;
  const double omega = rotor.nominal_speed_rad_s;
  const double e = b.hinge_offset_m;
  const double S = b.first_moment_kgm, I = b.flap_inertia_kgm2, m = b.mass_kg;
  const double s_over_i = S / I;
  const int n = az.count;
  const double share = static_cast<double>(rotor.blades) / n;
  const V3 w = v3(kin.omega_R), w_dot = v3(kin.omega_dot_R), f_hub = v3(kin.specific_force_R);
  // Azimuth frame: w_az = w - Omega e_z, w_az' = w_dot - Omega w x e_z (inertial derivative).
  const V3 w_az{w.x, w.y, w.z - omega};
  const V3 w_az_dot{w_dot.x - omega * w.y, w_dot.y + omega * w.x, w_dot.z};
  StationInertia si;
  RotorDynamics out;
  // Pass 1: flap equation per station, projection (A0, Ac, As) = (mean, 2/N sum cos, 2/N sum sin) (Johnson
  // §8.4) and its slope with respect to [hub specific force; hub angular acceleration]:
  // d beta_ddot / d f_hub = -(S/I) e_n, d beta_ddot / d omega_dot = -(S/I) (p_h x e_n) + e_t (flap equation
  // terms -S/I f_hinge.e_n with f_hinge = f_hub + omega_dot x p_h + ..., and -(e_b x (omega_dot x e_b)).(-e_t)
  // = omega_dot.e_t).
  double A0 = 0.0, Ac = 0.0, As = 0.0;
  double g[6] = {0, 0, 0, 0, 0, 0}, gc[6] = {0, 0, 0, 0, 0, 0}, gs[6] = {0, 0, 0, 0, 0, 0};
#pragma omp simd reduction(+ : A0, Ac, As, g[:6], gc[:6], gs[:6])
  for (int k = 0; k < n; ++k) {
    const double c = az.cos_psi[k], s = az.sin_psi[k], cb = aero.cos_beta[k], sb = aero.sin_beta[k];
    const double beta = aero.beta[k], beta_dot = aero.beta_dot[k];
    const V3 e_r{-c, s, 0.0}, e_t{s, c, 0.0};
    const V3 e_b{-cb * c, cb * s, -sb}, e_n{sb * c, -sb * s, -cb};
    // Blade: w_bl = w_az - beta_dot e_t; its derivative without beta_ddot: w_az' - beta_dot w_az x e_t.
    const V3 w_bl = w_az - beta_dot * e_t;
    const V3 w_bl_dot_0 = w_az_dot - beta_dot * cross(w_az, e_t);
    // e_b'' = w_bl' x e_b + w_bl x (w_bl x e_b); that of a blade frozen to the body.
    const V3 e_b_ddot_0 = cross(w_bl_dot_0, e_b) + cross(w_bl, cross(w_bl, e_b));
    const V3 e_b_ddot_rigid = cross(w_dot, e_b) + cross(w, cross(w, e_b));
    // Hinge point p_h = e e_r, fixed in the azimuth frame: its acceleration, and that of the body point.
    const V3 p_h = e * e_r;
    const V3 a_rot = cross(w_az_dot, p_h) + cross(w_az, cross(w_az, p_h));
    const V3 a_rigid = cross(w_dot, p_h) + cross(w, cross(w, p_h));
    const V3 f_hinge = f_hub + a_rot;
    // Flap equation (file header); (e_b x v).(-e_t) = v.e_n, aero moment about -e_t is m_n.
    const double m_spring = b.flap_spring_Nm_per_rad * (beta - b.precone_rad) + b.flap_damping_Nms_per_rad * beta_dot;
    const double bdd = (aero.m_n[k] - S * dot(f_hinge, e_n) - I * dot(e_b_ddot_0, e_n) - m_spring) / I;
    const V3 d = e_b_ddot_0 - e_b_ddot_rigid;
    const V3 a_rel = a_rot - a_rigid;
    si.d_x[k] = d.x, si.d_y[k] = d.y, si.d_z[k] = d.z;
    si.a_x[k] = a_rel.x, si.a_y[k] = a_rel.y, si.a_z[k] = a_rel.z;
    A0 += bdd;
    Ac += bdd * c;
    As += bdd * s;
    const V3 dk_f = -s_over_i * e_n;
    const V3 dk_w = e_t - s_over_i * cross(p_h, e_n);
    const double dk[6] = {dk_f.x, dk_f.y, dk_f.z, dk_w.x, dk_w.y, dk_w.z};
    for (int i = 0; i < 6; ++i) {
      g[i] += dk[i];
      gc[i] += dk[i] * c;
      gs[i] += dk[i] * s;
    }
  }
  const double inv_n = 1.0 / n;
  const Eigen::Vector3d A(A0 * inv_n, 2.0 * Ac * inv_n, 2.0 * As * inv_n);
  for (int i = 0; i < 6; ++i) {
    out.A_per_accel(0, i) = g[i] * inv_n;
    out.A_per_accel(1, i) = 2.0 * gc[i] * inv_n;
    out.A_per_accel(2, i) = 2.0 * gs[i] * inv_n;
  }
  // Multiblade accelerations from beta_ddot(psi) = A0 + Ac cos psi + As sin psi (second derivative of
  // beta = b0 + b1c cos psi + b1s sin psi with psi = Omega t).
  const Eigen::Vector3d& bt = flap.beta;
  const Eigen::Vector3d& bd = flap.beta_dot;
  out.beta_ddot = {A[0], A[1] - 2.0 * omega * bd[2] + omega * omega * bt[1],
                   A[2] + 2.0 * omega * bd[1] + omega * omega * bt[2]};
  // Pass 2: hub loads = aero minus the inertia of the blade motion relative to the body, with the
  // projected beta_ddot(psi_k). Their slope with respect to (A0, Ac, As) needs no sums of its own:
  // d loads / d beta_ddot(psi_k) is the force q_f = -S e_n at the hinge and the moment about the hub centre
  // q_m = p_h x q_f + I e_t (hinge moment -I e_b x e_n = I e_t), i.e. I times the pass-1 slope
  // (dk_f, dk_w) = (-(S/I) e_n, e_t - (S/I) p_h x e_n) of beta_ddot(psi_k), so the sums over the stations
  // weighted by 1, cos psi, sin psi are I g, I gc, I gs.
  double F[3] = {0, 0, 0}, M[3] = {0, 0, 0};
#pragma omp simd reduction(+ : F[:3], M[:3])
  for (int k = 0; k < n; ++k) {
    const double c = az.cos_psi[k], s = az.sin_psi[k], cb = aero.cos_beta[k], sb = aero.sin_beta[k];
    const V3 e_r{-c, s, 0.0}, e_t{s, c, 0.0};
    const V3 e_b{-cb * c, cb * s, -sb}, e_n{sb * c, -sb * s, -cb};
    const double bdd = A[0] + A[1] * c + A[2] * s;
    const V3 d_e_b_ddot = V3{si.d_x[k], si.d_y[k], si.d_z[k]} + bdd * e_n;
    const V3 a_rel{si.a_x[k], si.a_y[k], si.a_z[k]};
    const V3 f_aero = aero.f_n[k] * e_n + aero.f_t[k] * e_t;
    const V3 m_aero = aero.m_t[k] * e_n - aero.m_n[k] * e_t;
    const V3 force = f_aero - m * a_rel - S * d_e_b_ddot;
    const V3 moment_hinge = m_aero - S * cross(e_b, a_rel) - I * cross(e_b, d_e_b_ddot);
    const V3 p_h = e * e_r;
    const V3 moment = cross(p_h, force) + moment_hinge;
    F[0] += force.x, F[1] += force.y, F[2] += force.z;
    M[0] += moment.x, M[1] += moment.y, M[2] += moment.z;
  }
  out.force_R = share * Vec3(F[0], F[1], F[2]);
  out.moment_R = share * Vec3(M[0], M[1], M[2]);
  for (int i = 0; i < 6; ++i) {
    out.loads_per_A(i, 0) = share * I * g[i];
    out.loads_per_A(i, 1) = share * I * gc[i];
    out.loads_per_A(i, 2) = share * I * gs[i];
  }
  return out;
}

}  // namespace helix::model
