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

// Per-station values summed by rotor_flap_dynamics (rows of its station table), each weighted by the
// station's weight (0 at the padding stations):
//   kBdd: beta_ddot(psi_k) of the flap equation without body accelerations (summed with 1, cos, sin);
//   kU1..kU5: the stations' parts of the slope d beta_ddot(psi_k) / d[f_hub; omega_dot] (summed with 1, cos, sin);
//   kFx..kMz: the hub load of the station without its beta_ddot term (summed with 1).
enum StationRow { kBdd, kU1, kU2, kU3, kU4, kU5, kFx, kFy, kFz, kMx, kMy, kMz, kStationRows };
// The sums: rows kBdd..kU5 with 1, cos psi and sin psi (three sums each), the loads with 1.
constexpr int kWeighted = 3 * (kU5 + 1);
constexpr int kSums = kWeighted + (kStationRows - kFx);
constexpr int kSumVectors = (kSums + kAzimuthLanes - 1) / kAzimuthLanes;

// Blade data of one station's flap equation (an individual blade's differences applied).
struct BladeInertia {
  double e, S, I, m, K, C, precone;
};

// Motion of the azimuth frame: body rates, their derivative, w_az = w - Omega e_z and its inertial derivative.
struct FrameMotion {
  V3 w, w_dot, w_az, w_az_dot, f_hub;
};

// One station's flap equation without body accelerations (bdd) and its hub load without its beta_ddot
// term, frame R (the terms of rotor_flap_dynamics' comment and of the file header).
struct StationFlap {
  double bdd;
  // Force and moment as scalars: GCC 12 does not vectorize rotor_flap_dynamics' station loop when they are
  // V3 members copied out of the call.
  double fx, fy, fz, mx, my, mz;
};
[[gnu::always_inline]] inline StationFlap station_flap(double c, double s, double cb, double sb, double beta,
                                                       double beta_dot, double f_n, double f_t, double m_n,
                                                       double m_t, const FrameMotion& fm, const BladeInertia& b) {
  const V3 e_r{-c, s, 0.0}, e_t{s, c, 0.0};
  const V3 e_b{-cb * c, cb * s, -sb}, e_n{sb * c, -sb * s, -cb};
  // Blade: w_bl = w_az - beta_dot e_t; its derivative without beta_ddot: w_az' - beta_dot w_az x e_t.
  const V3 w_bl = fm.w_az - beta_dot * e_t;
  const V3 w_bl_dot_0 = fm.w_az_dot - beta_dot * cross(fm.w_az, e_t);
  // e_b'' = w_bl' x e_b + w_bl x (w_bl x e_b); that of a blade frozen to the body.
  const V3 e_b_ddot_0 = cross(w_bl_dot_0, e_b) + cross(w_bl, cross(w_bl, e_b));
  const V3 e_b_ddot_rigid = cross(fm.w_dot, e_b) + cross(fm.w, cross(fm.w, e_b));
  // Hinge point p_h = e e_r, fixed in the azimuth frame: its acceleration, and that of the body point.
  const V3 p_h = b.e * e_r;
  const V3 a_rot = cross(fm.w_az_dot, p_h) + cross(fm.w_az, cross(fm.w_az, p_h));
  const V3 a_rigid = cross(fm.w_dot, p_h) + cross(fm.w, cross(fm.w, p_h));
  const V3 f_hinge = fm.f_hub + a_rot;
  // Flap equation (file header); (e_b x v).(-e_t) = v.e_n, aero moment about -e_t is m_n.
  const double m_spring = b.K * (beta - b.precone) + b.C * beta_dot;
  const double bdd = (m_n - b.S * dot(f_hinge, e_n) - b.I * dot(e_b_ddot_0, e_n) - m_spring) / b.I;
  // Hub load of the station without its beta_ddot term: e_b'' - e_b''_rigid and the hinge acceleration
  // relative to the rigid-body motion.
  const V3 d = e_b_ddot_0 - e_b_ddot_rigid;
  const V3 a_rel = a_rot - a_rigid;
  const V3 f_aero = f_n * e_n + f_t * e_t;
  const V3 m_aero = m_t * e_n - m_n * e_t;
  const V3 force = f_aero - b.m * a_rel - b.S * d;
  const V3 moment = cross(p_h, force) + m_aero - b.S * cross(e_b, a_rel) - b.I * cross(e_b, d);
  return {bdd, force.x, force.y, force.z, moment.x, moment.y, moment.z};
}

FrameMotion frame_motion(const HubKinematics& kin, const RotorSpeed& speed) {
  const V3 w = v3(kin.omega_R), w_dot = v3(kin.omega_dot_R), f_hub = v3(kin.specific_force_R);
  const double omega = speed.omega_rad_s, omega_dot = speed.omega_dot;
  // Azimuth frame: w_az = w - Omega e_z, w_az' = w_dot - Omega w x e_z - Omega_dot e_z (inertial derivative).
  return {w, w_dot, {w.x, w.y, w.z - omega}, {w_dot.x - omega * w.y, w_dot.y + omega * w.x, w_dot.z - omega_dot}, f_hub};
}

}  // namespace

// One pass over the padded stations: the flap equation at each station, its slope with respect to the hub
// acceleration and the station's hub load without its beta_ddot term, into a table; then the sums over the
// stations (vectorized over stations) and their lane sums (vectorized over the sums).
// Multiblade projection (A0, Ac, As) = (mean, 2/N sum cos, 2/N sum sin) of beta_ddot(psi_k) (Johnson §8.4).
// Slope: d beta_ddot / d f_hub = -(S/I) e_n, d beta_ddot / d omega_dot = -(S/I) (p_h x e_n) + e_t (flap
// equation terms -S/I f_hinge.e_n with f_hinge = f_hub + omega_dot x p_h + ..., and
// -(e_b x (omega_dot x e_b)).(-e_t) = omega_dot.e_t); in components, with kappa = S/I and p_h = e e_r,
//   dk = (-kappa sb c, kappa sb s, kappa cb, s (1 + kappa e cb), c (1 + kappa e cb), 0)
// (e_n = (sb c, -sb s, -cb), p_h x e_n = e (-s cb, -c cb, 0)), whence the rows kU1..kU5.
// Hub loads = aero minus the inertia of the blade motion relative to the body, with the projected
// beta_ddot(psi_k) = A0 + Ac cos psi + As sin psi. They are affine in beta_ddot(psi_k), with slope the force
// q_f = -S e_n at the hinge and the moment about the hub centre q_m = p_h x q_f + I e_t (hinge moment
// -I e_b x e_n = I e_t), i.e. I times the slope dk of beta_ddot(psi_k) above. So the loads are the sum of the
// stations' loads without the beta_ddot term plus I (A0 g + Ac gc + As gs), with g, gc, gs the sums of dk
// weighted by 1, cos psi, sin psi: loads_per_A = share I (g, gc, gs), and no second pass over the stations.
HELIX_SIMD_CLONES
RotorDynamics rotor_flap_dynamics(const RotorParams& rotor, const RotorTables& t, const FlapState& flap,
                                  const HubKinematics& kin, const RotorAero& aero, const RotorSpeed& speed) {
  const AzimuthStations& az = t.azimuth;
  const BladeParams& b = rotor.blade;
  const double omega = speed.omega_rad_s, omega_dot = speed.omega_dot;
  const double e = b.hinge_offset_m;
  const double S = b.first_moment_kgm, I = b.flap_inertia_kgm2;
  const double kappa = S / I;
  const int n = az.count;
  const int kp = t.azimuth_padded;
  const double share = static_cast<double>(rotor.blades) / n;
  const FrameMotion fm = frame_motion(kin, speed);
  const BladeInertia bi{e, S, I, b.mass_kg, b.flap_spring_Nm_per_rad, b.flap_damping_Nms_per_rad, b.precone_rad};
  alignas(64) double row[kStationRows][kMaxAzimuthStations];
  // GCC ivdep, not omp simd: GCC 12 does not vectorize this loop under omp simd ("no vectype"). Vectorized
  // over the stations (tests/model/check_vectorized.py).
#pragma GCC ivdep
  for (int k = 0; k < kp; ++k) {
    const double c = az.cos_psi[k], s = az.sin_psi[k], cb = aero.cos_beta[k], sb = aero.sin_beta[k];
    const double wk = az.weight[k];
    const StationFlap sf = station_flap(c, s, cb, sb, aero.beta[k], aero.beta_dot[k], aero.f_n[k], aero.f_t[k],
                                        aero.m_n[k], aero.m_t[k], fm, bi);
    const double kcb = 1.0 + kappa * e * cb;
    row[kBdd][k] = wk * sf.bdd;
    row[kU1][k] = wk * (sb * c);
    row[kU2][k] = wk * (sb * s);
    row[kU3][k] = wk * cb;
    row[kU4][k] = wk * (s * kcb);
    row[kU5][k] = wk * (c * kcb);
    row[kFx][k] = wk * sf.fx, row[kFy][k] = wk * sf.fy, row[kFz][k] = wk * sf.fz;
    row[kMx][k] = wk * sf.mx, row[kMy][k] = wk * sf.my, row[kMz][k] = wk * sf.mz;
  }
  // Sums over the stations in vector lanes: sums[3 r + (0, 1, 2)] = rows r with 1, cos, sin (r <= kU5),
  // then the loads.
  Lanes sums[kSumVectors * kAzimuthLanes] = {};
  for (int k0 = 0; k0 < kp; k0 += kAzimuthLanes) {
    const Lanes c = *reinterpret_cast<const Lanes*>(az.cos_psi.data() + k0);
    const Lanes s = *reinterpret_cast<const Lanes*>(az.sin_psi.data() + k0);
    for (int r = 0; r <= kU5; ++r) {
      const Lanes v = *reinterpret_cast<const Lanes*>(&row[r][k0]);
      sums[3 * r] += v;
      sums[3 * r + 1] += v * c;
      sums[3 * r + 2] += v * s;
    }
    for (int r = kFx; r < kStationRows; ++r) sums[kWeighted + r - kFx] += *reinterpret_cast<const Lanes*>(&row[r][k0]);
  }
  alignas(64) double total[kSumVectors * kAzimuthLanes];
  for (int q = 0; q < kSumVectors; ++q) lane_sums8(sums + q * kAzimuthLanes, total + q * kAzimuthLanes);
  const double inv_n = 1.0 / n;
  const Eigen::Vector3d A(total[3 * kBdd] * inv_n, 2.0 * total[3 * kBdd + 1] * inv_n, 2.0 * total[3 * kBdd + 2] * inv_n);
  // g, gc, gs (j = 0, 1, 2): sums of dk weighted by 1, cos psi, sin psi.
  double G[6][3];
  for (int j = 0; j < 3; ++j) {
    G[0][j] = -kappa * total[3 * kU1 + j];
    G[1][j] = kappa * total[3 * kU2 + j];
    G[2][j] = kappa * total[3 * kU3 + j];
    G[3][j] = total[3 * kU4 + j];
    G[4][j] = total[3 * kU5 + j];
    G[5][j] = 0.0;
  }
  RotorDynamics out;
  for (int i = 0; i < 6; ++i) {
    out.A_per_accel(0, i) = G[i][0] * inv_n;
    out.A_per_accel(1, i) = 2.0 * G[i][1] * inv_n;
    out.A_per_accel(2, i) = 2.0 * G[i][2] * inv_n;
    for (int j = 0; j < 3; ++j) out.loads_per_A(i, j) = share * I * G[i][j];
  }
  // Multiblade accelerations from beta_ddot(psi) = A0 + Ac cos psi + As sin psi (second derivative of
  // beta = b0 + b1c cos psi + b1s sin psi with psi_dot = Omega, psi_ddot = Omega_dot).
  const Eigen::Vector3d& bt = flap.beta;
  const Eigen::Vector3d& bd = flap.beta_dot;
  out.beta_ddot = {A[0], A[1] - 2.0 * omega * bd[2] - omega_dot * bt[2] + omega * omega * bt[1],
                   A[2] + 2.0 * omega * bd[1] + omega_dot * bt[1] + omega * omega * bt[2]};
  // Hub loads: the stations' loads without the beta_ddot term plus loads_per_A A.
  const Eigen::Matrix<double, 6, 1> with_A = out.loads_per_A * A;
  out.force_R = share * Vec3(total[kWeighted], total[kWeighted + 1], total[kWeighted + 2]) + with_A.head<3>();
  out.moment_R = share * Vec3(total[kWeighted + 3], total[kWeighted + 4], total[kWeighted + 5]) + with_A.tail<3>();
  return out;
}

// Individual blades: station_flap at each blade with its mass and spring factors; beta_ddot_k = bdd_k +
// dk_k . a_hub with the slope dk of rotor_flap_dynamics' comment (kappa = S/I is the same for a blade of
// scaled mass), and the hub load sum_k (load_k + I_k dk_k beta_ddot_k), so that loads_per_blade column k is
// I_k dk_k. One pass vectorized over the padded blade lanes (the padding lanes have zero weight), like the
// stations of rotor_flap_dynamics, then the sums over the lanes.
HELIX_SIMD_CLONES
void blade_flap_dynamics(const RotorParams& rotor, const RotorTables& t, const BladeStationsAt::Stations& az,
                         const HubKinematics& kin, const RotorAero& aero, const RotorSpeed& speed, BladeDynamics& out) {
  const BladeParams& b = rotor.blade;
  const double e = b.hinge_offset_m;
  const double kappa = b.first_moment_kgm / b.flap_inertia_kgm2;
  const FrameMotion fm = frame_motion(kin, speed);
  constexpr int kL = kAzimuthLanes;
  static_assert(kMaxIndividualBlades == kL, "BladeDynamics' blade rows are the padded lanes");
  // Per lane: beta_ddot without body accelerations, the slope dk (5 rows; the sixth is zero), the inertia
  // and the hub load with the beta_ddot term, all weighted (zero in the padding lanes).
  enum { kB, kD0, kD4 = kD0 + 4, kI, kL0, kRows = kL0 + 6 };
  alignas(64) double row[kRows][kL];
  // The padded lane count from the tables (4 for up to 4 blades, else kL), which is also what keeps GCC from
  // unrolling the loop instead of vectorizing it.
  const int kp = t.azimuth_padded;
  // Vectorized over the blades (tests/model/check_vectorized.py).
#pragma GCC ivdep
  for (int k = 0; k < kp; ++k) {
    const double f = t.blade_mass_factor[static_cast<std::size_t>(k)];
    const BladeInertia bi{e, f * b.first_moment_kgm, f * b.flap_inertia_kgm2, f * b.mass_kg,
                          t.blade_spring_factor[static_cast<std::size_t>(k)] * b.flap_spring_Nm_per_rad,
                          b.flap_damping_Nms_per_rad, b.precone_rad};
    const double c = az.cos_psi[k], s = az.sin_psi[k], cb = aero.cos_beta[k], sb = aero.sin_beta[k];
    const double w = az.weight[k];
    const StationFlap sf = station_flap(c, s, cb, sb, aero.beta[k], aero.beta_dot[k], aero.f_n[k], aero.f_t[k],
                                        aero.m_n[k], aero.m_t[k], fm, bi);
    const double kcb = 1.0 + kappa * e * cb;
    const double d0 = w * (-kappa * sb * c), d1 = w * (kappa * sb * s), d2 = w * (kappa * cb);
    const double d3 = w * (s * kcb), d4 = w * (c * kcb);
    const double bdd = w * sf.bdd;
    const double ib = bi.I * bdd;
    row[kB][k] = bdd;
    row[kD0][k] = d0, row[kD0 + 1][k] = d1, row[kD0 + 2][k] = d2, row[kD0 + 3][k] = d3, row[kD4][k] = d4;
    row[kI][k] = bi.I;
    row[kL0][k] = w * sf.fx + ib * d0, row[kL0 + 1][k] = w * sf.fy + ib * d1;
    row[kL0 + 2][k] = w * sf.fz + ib * d2, row[kL0 + 3][k] = w * sf.mx + ib * d3;
    row[kL0 + 4][k] = w * sf.my + ib * d4, row[kL0 + 5][k] = w * sf.mz;
  }
  // Sums over the lanes, and the rows into BladeDynamics (zero beyond kp: 4 padded blades).
  double sum[6] = {0, 0, 0, 0, 0, 0};
  for (int k = 0; k < kp; ++k) {
    for (int j = 0; j < 6; ++j) sum[j] += row[kL0 + j][k];
  }
  out.force_R = Vec3(sum[0], sum[1], sum[2]);
  out.moment_R = Vec3(sum[3], sum[4], sum[5]);
  out.beta_ddot.setZero();
  out.blade_per_accel.setZero();
  out.loads_per_blade.setZero();
  for (int k = 0; k < kp; ++k) {
    out.beta_ddot[k] = row[kB][k];
    for (int j = 0; j < 5; ++j) {
      out.blade_per_accel(k, j) = row[kD0 + j][k];
      out.loads_per_blade(j, k) = row[kI][k] * row[kD0 + j][k];
    }
  }
}

RotorDynamics rotor_flap_dynamics(const RotorParams& rotor, const RotorTables& t, const FlapState& flap,
                                  const HubKinematics& kin, const RotorAero& aero) {
  return rotor_flap_dynamics(rotor, t, flap, kin, aero, RotorSpeed{rotor.nominal_speed_rad_s, 0.0});
}

}  // namespace helix::model
