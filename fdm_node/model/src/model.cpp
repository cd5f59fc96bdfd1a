// The model's entry points: make_model (layout, derived tables), derivatives (assembly of all loads and
// state derivatives about the CG), make_state, euler_angles (model.hpp).
//
// Assembly (DESIGN.md §2): rotor aerodynamics once from the state; then the flap equations and rigid body
// twice: pass 1 with zero body acceleration in the flap equations; the flap accelerations and hub loads are
// affine in the body acceleration, so pass 1 also yields their exact slopes and the coupled body
// acceleration follows from one small solve; pass 2 updates the flap accelerations linearly (and the rotor
// loads, when they are output); the rotor equations depend on x_dot_body, paper eq. 21. With
// EvalOptions::rotor_body_acceleration_coupling = false (trim, paper eq. 22) pass 2 is skipped. Between stage 1
// and the other components, each rotor's wake as they see it (rotor_wake.hpp), when one of them is in a wake.
// Between stage 1 and pass 1: the ground contacts (their loads join the tail rotors', stabilizers' and
// fuselages') and the drive train, whose rotor acceleration the flap equations of pass 1 need.
#include "helix/model/model.hpp"

#include "helix/model/atmosphere.hpp"
#include "helix/model/drive_train.hpp"
#include "helix/model/fuselage.hpp"
#include "helix/model/ground_contact.hpp"
#include "helix/model/inflow.hpp"
#include "helix/model/mixing.hpp"
#include "helix/model/rigid_body.hpp"
#include "helix/model/rotor.hpp"
#include "helix/model/rotor_wake.hpp"
#include "helix/model/stabilizer.hpp"
#include "helix/model/tail_rotor.hpp"
#include "dense_solve.hpp"
#include "simd_clones.hpp"

#include <cmath>
#include <cstddef>
#include <cstring>
#include <new>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

namespace helix::model {
namespace {

// Body motion seen by every component, body axes (the state's; the body accelerations enter through the
// coupled solve, not here). specific_force_B: EvalOptions::cg_specific_force_B when it applies, else null.
struct BodyMotion {
  Vec3 v_B, omega_B, wind_B, g_B;
  const Vec3* specific_force_B = nullptr;
};

// Velocity of a body point (relative to the CG r_B) relative to the air.
inline Vec3 air_velocity(const BodyMotion& m, const Vec3& r_B) { return m.v_B + m.omega_B.cross(r_B) - m.wind_B; }

// Hub kinematics in the rotor's computational frame (rotor.hpp: mirror image for a clockwise rotor), for
// zero body acceleration (pass 1; the terms in v_dot, omega_dot are RotorBodyMaps::accel_to_hub).
HubKinematics hub_kinematics(const RotorParams& rotor, bool mirrored, const Vec3& r_B, const BodyMotion& m) {
  const Mat3 R_HB = rotor.hub.R_BF.transpose();
  // Specific force of the hub point without them: the CG's, omega x v - g (or the one held), plus the hub's
  // centripetal acceleration about the CG, omega x (omega x r).
  const Vec3 centripetal = m.omega_B.cross(m.omega_B.cross(r_B));
  const Vec3 f_B = m.specific_force_B ? Vec3(*m.specific_force_B + centripetal)
                                      : Vec3(m.omega_B.cross(m.v_B) + centripetal - m.g_B);
  HubKinematics k;
  k.v_air_R = mirror_polar(R_HB * air_velocity(m, r_B), mirrored);
  k.omega_R = mirror_axial(R_HB * m.omega_B, mirrored);
  k.omega_dot_R = Vec3::Zero();
  k.specific_force_R = mirror_polar(R_HB * f_B, mirrored);
  return k;
}

// Fixed storage for up to N objects of T, of which only the model's own (index < rotor count) are ever
// constructed, by make(): the default member initializers of these types zero every field, which for
// kMaxRotors of each cost about 7 % of a Pitt-Peters evaluation (`rep stos` in the profile).
template <class T, int N>
class Slots {
  static_assert(std::is_trivially_destructible_v<T>, "slots are never destroyed");

 public:
  template <class... Args>
  T& make(int i, Args&&... args) {
    return *::new (static_cast<void*>(raw_ + static_cast<std::size_t>(i) * sizeof(T))) T(std::forward<Args>(args)...);
  }
  // Default-initialized: T() would value-initialize, which zero-fills the whole object before the member
  // initializers (RotorAero's 4.9 KB of station arrays, `rep stos`: ~1.5 % of an evaluation).
  T& make(int i) { return *::new (static_cast<void*>(raw_ + static_cast<std::size_t>(i) * sizeof(T))) T; }
  T& operator[](int i) { return *std::launder(reinterpret_cast<T*>(raw_ + static_cast<std::size_t>(i) * sizeof(T))); }
  const T& operator[](int i) const {
    return *std::launder(reinterpret_cast<const T*>(raw_ + static_cast<std::size_t>(i) * sizeof(T)));
  }

 private:
  alignas(T) std::byte raw_[static_cast<std::size_t>(N) * sizeof(T)];
};

// Everything one evaluation keeps between the passes (fixed size, on the stack).
struct Workspace {
  std::array<RotorSpeed, kMaxRotors> speed;       // main rotors' speed and acceleration
  std::array<double, kMaxTailRotors> tail_speed;  // tail rotors' speed
  std::array<double, kMaxTailRotors> tail_torque;
  Slots<HubKinematics, kMaxRotors> kin;  // hub motion without body accelerations (pass 1)
  Slots<RotorAero, kMaxRotors> aero;
  Slots<RotorDynamics, kMaxRotors> dyn;        // multiblade rotors
  Slots<BladeStationsAt, kMaxRotors> blades;    // individual blades: this evaluation's stations
  Slots<BladeDynamics, kMaxRotors> blade_dyn;   // individual blades
  Slots<Loads, kMaxRotors> rotor_loads;
  std::array<Vec3, kMaxRotors> hub_force_R, hub_moment_R;  // each rotor's hub loads, frame R
  Slots<RotorWakeState, kMaxRotors> wake;  // when Model::uses_rotor_wake
  Loads stateless;  // tail rotors, stabilizers, fuselages, about the CG
};

// Flap dynamics of every rotor for the hub motion without body accelerations (w.kin, from rotor_aero_all);
// total loads about the CG into `total`.
void rotor_pass(const Model& model, const StateVector& x, Workspace& w, Loads& total) {
  const Params& p = model.params;
  total = w.stateless;
  for (int i = 0; i < model.layout.rotor_count; ++i) {
    const RotorParams& rotor = p.rotors[i];
    const RotorTables& t = model.rotor_tables[i];
    const Vec3 r_B = rotor.hub.p_BF_B - p.mass.cg_B;
    const std::size_t k = static_cast<std::size_t>(i);
    if (t.individual_blades > 0) {
      BladeDynamics& d = w.blade_dyn.make(i);
      blade_flap_dynamics(rotor, t, w.blades[i].stations, w.kin[i], w.aero[i], w.speed[i], d);
      w.hub_force_R[k] = d.force_R;
      w.hub_moment_R[k] = d.moment_R;
    } else {
      const int f = model.layout.rotors[i].flap;
      const FlapState flap{x.segment<3>(f), x.segment<3>(f + 3)};
      const RotorDynamics& d = w.dyn.make(i, rotor_flap_dynamics(rotor, t, flap, w.kin[i], w.aero[i], w.speed[i]));
      w.hub_force_R[k] = d.force_R;
      w.hub_moment_R[k] = d.moment_R;
    }
    // Reaction of the rest of the rotor side's acceleration (the blades' is in the flap dynamics): +I_h
    // Omega_dot along z_R (a rotor speeding up in its sense of rotation pushes the body the other way).
    w.hub_moment_R[k].z() += model.drive_train.hub_inertia_kgm2[k] * w.speed[i].omega_dot;
    // Back from the computational frame to body axes, moment about the CG.
    const Vec3 F_B = rotor.hub.R_BF * mirror_polar(w.hub_force_R[k], t.mirrored);
    const Vec3 M_B = rotor.hub.R_BF * mirror_axial(w.hub_moment_R[k], t.mirrored) + r_B.cross(F_B);
    w.rotor_loads.make(i, Loads{F_B, M_B});
    total.force_B += F_B;
    total.moment_B += M_B;
  }
}

// Height of rotor i's hub above the terrain below it (terrain.hpp).
double hub_height_above_ground(const Model& model, const StateVector& x, const Mat3& R_EB, const Environment& env,
                               int i) {
  const Vec3 r_B = model.params.rotors[i].hub.p_BF_B - model.params.mass.cg_B;
  const Vec3 p_E = x.segment<3>(StateLayout::kPosition) + R_EB * r_B;
  return height_above(ground_at(env, p_E.x(), p_E.y()), p_E);
}

// Inflow state derivatives with the induced inflow scaled by f = kappa k_G (rotor_wake.hpp): the inflow model
// runs on the momentum-theory inflow y = x / f, whose derivative is x_dot / f, so that the steady inflow is
// f times momentum theory's at the same thrust (its mass flow included).
void scaled_inflow_derivatives(const RotorParams& rotor, const RotorTables& t, const double* x, const double* tau,
                               const InflowKinematics& ik, double f, double* x_dot) {
  const int n = inflow_state_count(rotor.inflow);
  if (f == 1.0) {
    inflow_derivatives(rotor.inflow, x, tau, ik, rotor.nominal_speed_rad_s, x_dot, &t.peters_he);
    return;
  }
  std::array<double, kMaxInflowStates> y;
  for (int j = 0; j < n; ++j) y[static_cast<std::size_t>(j)] = x[j] / f;
  inflow_derivatives(rotor.inflow, y.data(), tau, ik, rotor.nominal_speed_rad_s, x_dot, &t.peters_he);
  for (int j = 0; j < n; ++j) x_dot[j] *= f;
}

// Disc-average induced inflow of rotor i (inflow_mean).
double mean_inflow(const Model& model, const StateVector& x, int i) {
  const StateLayout::RotorSlice& sl = model.layout.rotors[i];
  double lambda_0 = 0.0;
  for (int j = 0; j < sl.inflow_count; ++j) lambda_0 += model.inflow_mean_weights[i][static_cast<std::size_t>(j)] * x[sl.inflow + j];
  return lambda_0;
}

// Stage 1 of every rotor (state only) and its inflow state derivatives.
void rotor_aero_all(const Model& model, const StateVector& x, const Inputs& u, const BodyMotion& m, double rho,
                    const Mat3& R_EB, const Environment& env, Workspace& w, StateVector& x_dot, Outputs* out) {
  const Params& p = model.params;
  for (int i = 0; i < model.layout.rotor_count; ++i) {
    const RotorParams& rotor = p.rotors[i];
    const RotorTables& t = model.rotor_tables[i];
    const StateLayout::RotorSlice& sl = model.layout.rotors[i];
    const Vec3 r_B = rotor.hub.p_BF_B - p.mass.cg_B;
    const HubKinematics& kin = w.kin.make(i, hub_kinematics(rotor, t.mirrored, r_B, m));
    const Eigen::Vector3d theta = rotor_control_pitch(rotor, u.pilot);
    if (sl.blades > 0) {
      individual_blade_stations(t, x[sl.flap + 2 * sl.blades], w.blades.make(i));
      blade_aerodynamics(rotor, t, w.blades[i], theta, x.data() + sl.flap, x.data() + sl.inflow, kin, rho, w.speed[i],
                         w.aero.make(i));
    } else {
      const FlapState flap{x.segment<3>(sl.flap), x.segment<3>(sl.flap + 3)};
      rotor_aerodynamics(rotor, t, theta, flap, x.data() + sl.inflow, kin, rho, w.speed[i], w.aero.make(i));
    }
    // Inflow model (inflow.hpp): mu = hub velocity relative to the air / Omega R in the frame R.
    const InflowKinematics ik{kin.v_air_R.x() / t.tip_speed_mps, kin.v_air_R.y() / t.tip_speed_mps,
                              kin.v_air_R.z() / t.tip_speed_mps};
    double k_ground = 1.0;
    if (rotor.ground_effect == GroundEffectModel::CheesemanBennett) {
      k_ground = ground_effect_factor(hub_height_above_ground(model, x, R_EB, env, i), rotor.radius_m,
                                      std::sqrt(ik.mu_x * ik.mu_x + ik.mu_y * ik.mu_y),  // (fuselage_angles)
                                      mean_inflow(model, x, i) - ik.mu_z);
    }
    scaled_inflow_derivatives(rotor, t, x.data() + sl.inflow, w.aero[i].inflow_forcing.data(), ik,
                              rotor.induced_power_factor * k_ground, x_dot.data() + sl.inflow);
    if (out) {
      out->rotors[i].theta_rad = theta;
      out->rotors[i].torque_Nm = w.aero[i].torque_Nm;
      out->rotors[i].power_W = w.aero[i].torque_Nm * w.speed[i].omega_rad_s;
      out->rotors[i].ground_effect_factor = k_ground;
    }
  }
}

// The wake of every rotor as the other components see it (rotor_wake.hpp), from this evaluation's stage 1.
// Individual blades: the wake's 1/rev flap beta_1c, beta_1s = 2/N sum beta_k (cos, sin) psi_k (multiblade_flap)
// with the blades' azimuth cosines and sines of this evaluation's stations, not recomputed.
void rotor_wakes(const Model& model, const StateVector& x, double rho, Workspace& w) {
  for (int i = 0; i < model.layout.rotor_count; ++i) {
    const StateLayout::RotorSlice& sl = model.layout.rotors[i];
    double b1c = 0.0, b1s = 0.0;
    if (sl.blades > 0) {
      const BladeStationsAt::Stations& st = w.blades[i].stations;
      for (int k = 0; k < sl.blades; ++k) {
        b1c += x[sl.flap + k] * st.cos_psi[static_cast<std::size_t>(k)];
        b1s += x[sl.flap + k] * st.sin_psi[static_cast<std::size_t>(k)];
      }
      b1c *= 2.0 / sl.blades;
      b1s *= 2.0 / sl.blades;
    } else {
      b1c = x[sl.flap + 1];
      b1s = x[sl.flap + 2];
    }
    const RotorWakeInputs in{b1c, b1s, mean_inflow(model, x, i), w.kin[i].v_air_R, w.aero[i].torque_Nm, rho};
    w.wake.make(i, rotor_wake_state(model.params.rotors[i], model.rotor_tables[i].mirrored,
                                    model.rotor_tables[i].tip_speed_mps, in));
  }
}

// Velocity of the body point p_B (r_B from the CG) relative to the local air: the body motion, the wind and,
// when the component is in a rotor's wake, the wake's velocity there.
Vec3 local_air_velocity(const BodyMotion& m, const Workspace& w, const RotorWakeInteraction& wake, const Vec3& p_B,
                        const Vec3& r_B) {
  const Vec3 v = air_velocity(m, r_B);
  return wake.enabled ? Vec3(v - wake_air_velocity(w.wake[wake.rotor], p_B, wake.edge_width_m)) : v;
}

// Tail rotors, stabilizers and fuselages: loads about the CG, tail inflow derivatives.
void stateless_loads(const Model& model, const StateVector& x, const Inputs& u, const BodyMotion& m, double rho,
                     Workspace& w, StateVector& x_dot, Outputs* out) {
  const Params& p = model.params;
  w.stateless = Loads{};
  auto add = [&](const Vec3& F_B, const Vec3& M_ref_B, const Vec3& r_B, Loads* component) {
    const Loads l{F_B, M_ref_B + r_B.cross(F_B)};
    w.stateless.force_B += l.force_B;
    w.stateless.moment_B += l.moment_B;
    if (component) *component = l;
  };
  for (int i = 0; i < model.layout.tail_rotor_count; ++i) {
    const TailRotorParams& tr = p.tail_rotors[i];
    const Vec3 r_B = tr.frame.p_BF_B - p.mass.cg_B;
    const double theta0 = tail_rotor_collective(tr, u.pilot);
    const TailRotorResult res = tail_rotor_evaluate(tr, theta0, x[model.layout.tail_inflow[i]],
                                                    local_air_velocity(m, w, tr.wake, tr.frame.p_BF_B, r_B), rho,
                                                    w.tail_speed[static_cast<std::size_t>(i)]);
    x_dot[model.layout.tail_inflow[i]] = res.inflow_dot;
    w.tail_torque[static_cast<std::size_t>(i)] = res.torque_Nm;
    add(res.force_B, res.moment_B, r_B, out ? &out->tail_rotors[i].loads : nullptr);
    if (out) {
      out->tail_rotors[i].thrust_N = res.thrust_N;
      out->tail_rotors[i].torque_Nm = res.torque_Nm;
      out->tail_rotors[i].power_W = res.power_W;
      out->tail_rotors[i].theta_0_rad = theta0;
    }
  }
  for (std::size_t i = 0; i < p.stabilizers.size() && i < kMaxStabilizers; ++i) {
    const StabilizerParams& st = p.stabilizers[i];
    const Vec3 r_B = st.frame.p_BF_B - p.mass.cg_B;
    const SurfaceLoads l = stabilizer_loads(st, model.stabilizer_airfoils[i],
                                            local_air_velocity(m, w, st.wake, st.frame.p_BF_B, r_B), rho);
    add(l.force_B, l.moment_B, r_B, out ? &out->stabilizers[i] : nullptr);
  }
  for (std::size_t i = 0; i < p.fuselages.size() && i < kMaxFuselages; ++i) {
    const FuselageParams& fu = p.fuselages[i];
    const Vec3 r_B = fu.p_B - p.mass.cg_B;
    const SurfaceLoads l = fuselage_loads(fu, local_air_velocity(m, w, fu.wake, fu.p_B, r_B), rho);
    add(l.force_B, l.moment_B, r_B, out ? &out->fuselages[i] : nullptr);
  }
}

// Every rotor's speed this evaluation: the rotor speed state times the speed ratios, or the nominal speeds
// without the degree of freedom (accelerations zero until drive_train_pass).
void rotor_speeds(const Model& model, const StateVector& x, Workspace& w) {
  const Params& p = model.params;
  const DriveTrainModel& d = model.drive_train;
  const int rs = model.layout.rotor_speed;
  for (int i = 0; i < model.layout.rotor_count; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    w.speed[k] = RotorSpeed{rs >= 0 ? d.rotor_ratio[k] * x[rs] : p.rotors[k].nominal_speed_rad_s, 0.0};
  }
  for (int i = 0; i < model.layout.tail_rotor_count; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    w.tail_speed[k] = rs >= 0 ? d.tail_ratio[k] * x[rs] : p.tail_rotors[k].speed_rad_s;
  }
}

// Ground contact of every landing-gear point (ground_contact.hpp): loads about the CG into w.stateless,
// friction state derivatives; the CG's height above the terrain.
void ground_loads(const Model& model, const StateVector& x, const Inputs& u, const BodyMotion& m, const Mat3& R_EB,
                  const Environment& env, bool contact, Workspace& w, StateVector& x_dot, Outputs* out) {
  const Params& p = model.params;
  const Vec3 p_EG = x.segment<3>(StateLayout::kPosition);
  Loads ground;
  int on_ground = 0;
  for (int i = 0; i < model.layout.contact_count; ++i) {
    const ContactParams& c = p.ground.contacts[static_cast<std::size_t>(i)];
    const int zi = model.layout.contact[static_cast<std::size_t>(i)];
    const Vec3 r_B = c.p_B - p.mass.cg_B;
    const Vec3 p_E = p_EG + R_EB * r_B;
    // Without contact (EvalOptions::ground_contact): as far above the ground as it is.
    TerrainSample below = ground_at(env, p_E.x(), p_E.y());
    if (!contact) below.elevation_m = -INFINITY;
    const ContactResult res = contact_evaluate(c, below, p_E, R_EB * (m.v_B + m.omega_B.cross(r_B)), R_EB.col(0),
                                               x.data() + zi, u.brake);
    for (int j = 0; j < kContactStates; ++j) x_dot[zi + j] = res.z_dot[j];
    if (!res.in_contact) {
      if (out) out->contacts[static_cast<std::size_t>(i)] = ContactOutput{{}, 0.0, res.penetration_m, res.penetration_rate_mps, 0.0, false};
      continue;
    }
    const Vec3 F_B = R_EB.transpose() * res.force_E;
    const Loads l{F_B, r_B.cross(F_B)};
    ground.force_B += l.force_B;
    ground.moment_B += l.moment_B;
    ++on_ground;
    if (out) {
      out->contacts[static_cast<std::size_t>(i)] =
          ContactOutput{l, res.normal_N, res.penetration_m, res.penetration_rate_mps, res.slip_mps, true};
    }
  }
  w.stateless.force_B += ground.force_B;
  w.stateless.moment_B += ground.moment_B;
  if (out) {
    out->ground = ground;
    out->contacts_on_ground = on_ground;
    out->height_agl_m = height_above(ground_at(env, p_EG.x(), p_EG.y()), p_EG);
  }
}

// The drive train (drive_train.hpp): load torque of every rotor referred to the first main rotor's shaft,
// the rotor speed, engine and governor derivatives, and the rotors' accelerations for pass 1 (zero when the
// evaluation holds the rotor speed).
void drive_train_pass(const Model& model, const StateVector& x, const Inputs& u, const Atmosphere& atm,
                      const EvalOptions& options, Workspace& w, StateVector& x_dot, Outputs* out) {
  const Params& p = model.params;
  const DriveTrainModel& d = model.drive_train;
  const StateLayout& L = model.layout;
  if (L.rotor_count == 0) return;
  // Q_L = sum r_i (Q_i + l_i |Q_i|), every rotor at its speed ratio (the nominal ratios without the state).
  double load = 0.0;
  for (int i = 0; i < L.rotor_count; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    const double q = w.aero[i].torque_Nm, ratio = w.speed[k].omega_rad_s / w.speed[0].omega_rad_s;
    load += ratio * (q + p.rotors[k].transmission_loss * std::abs(q));
  }
  for (int i = 0; i < L.tail_rotor_count; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    const double q = w.tail_torque[k], ratio = w.tail_speed[k] / w.speed[0].omega_rad_s;
    load += ratio * (q + p.tail_rotors[k].transmission_loss * std::abs(q));
  }
  if (out) {
    out->rotor_speed_rad_s = w.speed[0].omega_rad_s;
    out->load_torque_Nm = load;
  }
  if (L.rotor_speed < 0) return;
  DriveTrainState s;
  s.omega_rad_s = x[L.rotor_speed];
  for (int k = 0; k < L.engine_count; ++k) s.engine_torque_Nm[static_cast<std::size_t>(k)] = x[L.engine_torque[static_cast<std::size_t>(k)]];
  s.governor_Nm = x[L.governor];
  const DriveTrainResult r = drive_train_evaluate(d, p.engines, s, load, atm.density_kg_m3 / kIsaSeaLevelDensity_kg_m3,
                                                  u.engines, u.governor_on);
  x_dot[L.rotor_speed] = r.omega_dot;
  for (int k = 0; k < L.engine_count; ++k) x_dot[L.engine_torque[static_cast<std::size_t>(k)]] = r.engine_torque_dot[static_cast<std::size_t>(k)];
  x_dot[L.governor] = r.governor_dot;
  if (!options.hold_rotor_speed) {
    for (int i = 0; i < L.rotor_count; ++i) w.speed[static_cast<std::size_t>(i)].omega_dot = d.rotor_ratio[static_cast<std::size_t>(i)] * r.omega_dot;
  }
  if (out) {
    out->rotor_speed_dot = r.omega_dot;
    out->engine_torque_Nm = r.transmitted_Nm;
    out->engine_power_W = r.power_W;
    out->power_available_W = r.power_available_W;
  }
}

using Mat6 = Eigen::Matrix<double, 6, 6>;

// Solves K y = b for a fixed-size K with the model's dense solver (dense_solve.hpp; K = I - (blade inertia
// terms) / (body inertia) is close to the identity, so the pivots are large).
template <int N>
Eigen::Matrix<double, N, 1> solve_small(Eigen::Matrix<double, N, N> K, Eigen::Matrix<double, N, 1> b) {
  detail::gauss_solve([&](int r, int c) -> double& { return K(r, c); }, b.data(), N);
  return b;
}

// Solves K y = b for a 3x3 K = I - (blade inertia terms) / (body inertia) by Cramer's rule (adjugate over
// determinant): K is diagonally dominant, within the blades' share of the body's inertia of the identity
// (Puma in forward flight: diagonal 0.97, 0.92, 0.70, off-diagonal below 0.005, condition number 1.4), so
// no pivoting is needed, and the nine cofactors are independent (one division instead of a chain of six).
Eigen::Vector3d solve_near_identity3(const Eigen::Matrix3d& K, const Eigen::Vector3d& b) {
  const Eigen::Vector3d c0 = K.col(1).cross(K.col(2)), c1 = K.col(2).cross(K.col(0)), c2 = K.col(0).cross(K.col(1));
  const double inv_det = 1.0 / K.col(0).dot(c0);
  return inv_det * Eigen::Vector3d(c0.dot(b), c1.dot(b), c2.dot(b));
}

// Pass 2 without re-evaluating the flap equations: flap accelerations and hub loads are affine in the
// body acceleration with the exact slopes of pass 1 (RotorDynamics), so the coupled body acceleration
// a = a0 + M^-1 D a, D = sum_i U_i V_i with U_i = hub_to_body_i loads_per_A_i (6x3) and
// V_i = A_per_accel_i accel_to_hub_i (3x6), follows from one small solve (M^-1 U_i = accel_per_hub_load_i
// loads_per_A_i). One rotor: D has rank 3, so by the Sherman-Morrison-Woodbury identity
// (I - M^-1 U V)^-1 a0 = a0 + M^-1 U (I3 - V M^-1 U)^-1 V a0 (Golub & Van Loan §2.1.4), a 3x3 solve whose
// solution y = V a is the flap acceleration change dA itself; several rotors: the 6x6 system
// (I - M^-1 D) a = a0, then dA_i = V_i a. The body accelerations are a: the rigid body re-evaluated with
// the updated loads gives a0 + M^-1 sum_i U_i dA_i = a (exact; no second pass). The rotor loads are
// updated only when they are output. Multiversioned (simd_clones.hpp) like the rotor loops: its small Eigen
// products in AVX2/AVX-512 made derivatives() 4-5 % faster (SSE2 otherwise).
// Rotors of individual blades take the same form with the N blade accelerations A = (beta_ddot_k) in the
// place of the three multiblade ones (BladeDynamics: U_i = hub_to_body_i loads_per_blade_i, V_i =
// blade_per_accel_i accel_to_hub_i): one such rotor alone by the Woodbury identity with an N x N solve, else
// in the 6x6 system.
using Vec6 = Eigen::Matrix<double, 6, 1>;
using BladeVector = Eigen::Matrix<double, kMaxIndividualBlades, 1>;

// L doubles as one GCC vector (simd_clones.hpp's Quad and Lanes), for the blade columns below. A member
// typedef, not std::conditional_t: a template argument would drop the vectors' aligned and may_alias attributes.
template <int L>
struct BladeColumn;
template <>
struct BladeColumn<4> {
  using type = Quad;
};
template <>
struct BladeColumn<8> {
  using type = Lanes;
};

// One individual-blade rotor alone (Woodbury, above) on the first L blade rows and columns of its slopes
// (L = 4 for up to 4 blades, else all 8: the rows and columns beyond N are zero, K the identity there, and the
// L x L system has the N x N one's solution); dB the blade acceleration change, a the coupled body
// acceleration. Written as loops over the column-major arrays and always inlined, so that all of it is
// compiled for the multiversioned caller's instruction set (Eigen's small products here are out-of-line
// functions compiled for the baseline, which cost about 10 % of an evaluation).
template <int L>
[[gnu::always_inline]] inline void solve_one_blade_rotor(const RotorBodyMaps& map, const BladeDynamics& d, const Vec6& a0,
                                                         BladeVector& dB, Vec6& a) {
  constexpr int R = kMaxIndividualBlades;
  const double* V = d.blade_per_accel.data();        // V(k, j) = V[j R + k]
  const double* U = d.loads_per_blade.data();        // U(j, k) = U[k 6 + j]
  const double* H = map.hub_load_to_hub_accel.data();  // H(i, j) = H[j 6 + i]
  const double* Q = map.accel_to_hub.data();
  const double* P = map.accel_per_hub_load.data();
  // Vectors over the L blades (V's columns are contiguous in k): V H, then K column by column, then y = V
  // (Q a0), as multiply-adds of whole columns.
  using Column = typename BladeColumn<L>::type;
  Column v[6];
  for (int j = 0; j < 6; ++j) std::memcpy(&v[j], V + j * R, sizeof(Column));
  Column vh[6];
  for (int c = 0; c < 6; ++c) {
    Column sum = v[0] * H[c * 6];
    for (int j = 1; j < 6; ++j) sum += v[j] * H[c * 6 + j];
    vh[c] = sum;
  }
  double K[L][L];
  for (int l = 0; l < L; ++l) {
    Column col = vh[0] * U[l * 6];
    for (int c = 1; c < 6; ++c) col += vh[c] * U[l * 6 + c];
    for (int k = 0; k < L; ++k) K[k][l] = (k == l ? 1.0 : 0.0) - col[k];
  }
  double hub_a0[6];
  for (int i = 0; i < 6; ++i) {
    double sum = 0.0;
    for (int j = 0; j < 6; ++j) sum += Q[j * 6 + i] * a0[j];
    hub_a0[i] = sum;
  }
  Column yv = v[0] * hub_a0[0];
  for (int j = 1; j < 6; ++j) yv += v[j] * hub_a0[j];
  double y[L];
  for (int k = 0; k < L; ++k) y[k] = yv[k];
  // All L rows: those beyond N are the identity with a zero right-hand side, so y is zero there. K is the
  // identity minus the blades' inertia coupling through the body (Puma, 4 blades: diagonal 0.83-0.95,
  // off-diagonal up to 0.155, every row diagonally dominant; individual_blade_test), so elimination without
  // row exchanges is stable; it unrolls at this constant size and stays in registers (the pivot search and
  // exchanges through memory cost about 5 % of an evaluation). A pivot below 1/2 (a body light against its
  // blades) falls back to partial pivoting.
  double Kp[L][L], yp[L];
  bool pivots_large = true;
  for (int k = 0; k < L; ++k) {
    for (int l = 0; l < L; ++l) Kp[k][l] = K[k][l];
    yp[k] = y[k];
  }
  double inv[L];  // 1 / pivot
  for (int k = 0; k < L; ++k) {
    pivots_large = pivots_large && std::abs(Kp[k][k]) >= 0.5;
    inv[k] = 1.0 / Kp[k][k];
    for (int i = k + 1; i < L; ++i) {
      const double f = Kp[i][k] * inv[k];
      for (int j = k + 1; j < L; ++j) Kp[i][j] -= f * Kp[k][j];
      yp[i] -= f * yp[k];
    }
  }
  if (pivots_large) {
    for (int i = L - 1; i >= 0; --i) {
      double sum = yp[i];
      for (int j = i + 1; j < L; ++j) sum -= Kp[i][j] * y[j];
      y[i] = sum * inv[i];
    }
  } else {
    detail::gauss_solve([&](int r, int c) -> double& { return K[r][c]; }, y, L);
  }
  double dL[6];
  for (int j = 0; j < 6; ++j) {
    double sum = 0.0;
    for (int k = 0; k < L; ++k) sum += U[k * 6 + j] * y[k];
    dL[j] = sum;
  }
  for (int i = 0; i < 6; ++i) {
    double sum = a0[i];
    for (int j = 0; j < 6; ++j) sum += P[j * 6 + i] * dL[j];
    a[i] = sum;
  }
  dB.setZero();
  for (int k = 0; k < L; ++k) dB[k] = y[k];
}

HELIX_SIMD_CLONES
void solve_coupled_acceleration(const Model& model, Workspace& w, BodyDerivatives& bd,
                                std::array<Eigen::Vector3d, kMaxRotors>& dA, std::array<BladeVector, kMaxRotors>& dB,
                                Vec6& a) {
  const std::array<RotorBodyMaps, kMaxRotors>& maps = model.rotor_body_maps;
  Vec6 a0;
  a0 << bd.v_dot_B, bd.omega_dot_B;
  const int blades0 = model.layout.rotors[0].blades;
  if (model.layout.rotor_count == 1 && blades0 == 0) {
    // V M^-1 U = A_per_accel (accel_to_hub accel_per_hub_load) loads_per_A, the middle factor precomputed.
    const Eigen::Matrix<double, 3, 6> VQ = w.dyn[0].A_per_accel * maps[0].hub_load_to_hub_accel;
    const Eigen::Matrix<double, 6, 1> hub_a0 = maps[0].accel_to_hub * a0;
    dA[0] = solve_near_identity3(Eigen::Matrix3d::Identity() - VQ * w.dyn[0].loads_per_A,
                                 w.dyn[0].A_per_accel * hub_a0);
    const Eigen::Matrix<double, 6, 1> dL = w.dyn[0].loads_per_A * dA[0];
    a = a0 + maps[0].accel_per_hub_load * dL;
  } else if (model.layout.rotor_count == 1) {
    // The same with N x N.
    if (blades0 <= 4) {
      solve_one_blade_rotor<4>(maps[0], w.blade_dyn[0], a0, dB[0], a);
    } else {
      solve_one_blade_rotor<kMaxIndividualBlades>(maps[0], w.blade_dyn[0], a0, dB[0], a);
    }
  } else {
    Mat6 D = Mat6::Zero();  // M^-1 d(rotor loads, body, about the CG) / d[v_dot_B; omega_dot_B]
    std::array<Eigen::Matrix<double, 3, 6>, kMaxRotors> V;
    std::array<Eigen::Matrix<double, kMaxIndividualBlades, 6>, kMaxRotors> VB;
    for (int i = 0; i < model.layout.rotor_count; ++i) {
      if (model.layout.rotors[i].blades > 0) {
        VB[i] = w.blade_dyn[i].blade_per_accel * maps[i].accel_to_hub;
        D += (maps[i].accel_per_hub_load * w.blade_dyn[i].loads_per_blade) * VB[i];
        continue;
      }
      V[i] = w.dyn[i].A_per_accel * maps[i].accel_to_hub;
      D += (maps[i].accel_per_hub_load * w.dyn[i].loads_per_A) * V[i];
    }
    a = solve_small<6>(Mat6::Identity() - D, a0);
    for (int i = 0; i < model.layout.rotor_count; ++i) {
      if (model.layout.rotors[i].blades > 0) {
        dB[i] = VB[i] * a;
      } else {
        dA[i] = V[i] * a;
      }
    }
  }
  bd.v_dot_B = a.head<3>();
  bd.omega_dot_B = a.tail<3>();
  for (int i = 0; i < model.layout.rotor_count; ++i) {
    if (model.layout.rotors[i].blades > 0) {
      w.blade_dyn[i].beta_ddot += dB[i];
    } else {
      w.dyn[i].beta_ddot += dA[i];
    }
  }
}

// The rotor loads of pass 2 (outputs only): loads_per_A dA (individual blades: loads_per_blade dB) added to
// each rotor's pass-1 loads.
void update_rotor_loads(const Model& model, const std::array<Eigen::Vector3d, kMaxRotors>& dA,
                        const std::array<BladeVector, kMaxRotors>& dB, Workspace& w, Loads& total) {
  total = w.stateless;
  for (int i = 0; i < model.layout.rotor_count; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    const Vec6 dL = model.layout.rotors[i].blades > 0
                        ? Vec6(w.blade_dyn[i].loads_per_blade * dB[i])
                        : Vec6(w.dyn[i].loads_per_A * dA[i]);
    w.hub_force_R[k] += dL.head<3>();
    w.hub_moment_R[k] += dL.tail<3>();
    Eigen::Matrix<double, 6, 1> l_R;
    l_R << w.hub_force_R[k], w.hub_moment_R[k];
    const Eigen::Matrix<double, 6, 1> l_B = model.rotor_body_maps[i].hub_to_body * l_R;
    w.rotor_loads[i] = {l_B.head<3>(), l_B.tail<3>()};
    total.force_B += w.rotor_loads[i].force_B;
    total.moment_B += w.rotor_loads[i].moment_B;
  }
}

// Rigid-body derivatives for total loads (C1's rigid_body.hpp).
BodyDerivatives body_pass(const Model& model, const StateVector& x, const Mat3& R_EB, const Loads& total) {
  const MassParams& mp = model.params.mass;
  return rigid_body_derivatives(mp.mass_kg, mp.inertia_kgm2, model.inertia_inv_kgm2, R_EB,
                                x.segment<4>(StateLayout::kQuaternion), x.segment<3>(StateLayout::kVelocity),
                                x.segment<3>(StateLayout::kRates), total.force_B, total.moment_B);
}

// Writes the body and flap derivatives and the outputs of the final pass.
void write_results(const Model& model, const StateVector& x, const BodyMotion& m, const Workspace& w,
                   const BodyDerivatives& bd, const Loads& total, const Atmosphere& atm, StateVector& x_dot,
                   Outputs* out) {
  x_dot.segment<3>(StateLayout::kPosition) = bd.p_dot_E;
  x_dot.segment<4>(StateLayout::kQuaternion) = bd.q_dot;
  x_dot.segment<3>(StateLayout::kVelocity) = bd.v_dot_B;
  x_dot.segment<3>(StateLayout::kRates) = bd.omega_dot_B;
  for (int i = 0; i < model.layout.rotor_count; ++i) {
    const StateLayout::RotorSlice& sl = model.layout.rotors[i];
    const int f = sl.flap, n = sl.blades;
    if (n > 0) {
      // Rotating frame: beta_k' = beta_dot_k, beta_dot_k' = beta_ddot_k, Psi' = Omega.
      for (int k = 0; k < n; ++k) {
        x_dot[f + k] = x[f + n + k];
        x_dot[f + n + k] = w.blade_dyn[i].beta_ddot[k];
      }
      x_dot[f + 2 * n] = w.speed[static_cast<std::size_t>(i)].omega_rad_s;
      continue;
    }
    x_dot.segment<3>(f) = x.segment<3>(f + 3);
    x_dot.segment<3>(f + 3) = w.dyn[i].beta_ddot;
  }
  if (!out) return;
  double power = 0.0, shaft = 0.0;
  for (int i = 0; i < model.layout.rotor_count; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    const RotorParams& rotor = model.params.rotors[k];
    const bool mirrored = model.rotor_tables[k].mirrored;
    out->rotors[i].loads = w.rotor_loads[i];
    out->rotors[i].thrust_N = -w.hub_force_R[k].z();
    out->rotors[i].hub_force_B = rotor.hub.R_BF * mirror_polar(w.hub_force_R[k], mirrored);
    out->rotors[i].hub_moment_B = rotor.hub.R_BF * mirror_axial(w.hub_moment_R[k], mirrored);
    power += out->rotors[i].power_W;
    shaft += (1.0 + model.params.rotors[i].transmission_loss) * out->rotors[i].power_W;
  }
  for (int i = 0; i < model.layout.tail_rotor_count; ++i) {
    power += out->tail_rotors[i].power_W;
    shaft += (1.0 + model.params.tail_rotors[i].transmission_loss) * out->tail_rotors[i].power_W;
  }
  out->shaft_power_W = shaft;
  out->total = total;
  out->accel_B = bd.v_dot_B + m.omega_B.cross(m.v_B);
  out->airspeed_mps = (m.v_B - m.wind_B).norm();
  out->altitude_m = -x[2];
  out->density_kg_m3 = atm.density_kg_m3;
  out->power_W = power;
}

}  // namespace

StateVector derivatives(const Model& model, const StateVector& x, const Inputs& u, const Environment& env,
                        double /*t*/, Outputs* out, const EvalOptions& options) {
  StateVector x_dot = StateVector::Zero(model.layout.size);
  // Atmosphere at the CG altitude, wind and gravity in body axes.
  const Atmosphere atm = isa(-x[2], env.isa_temperature_offset_K);
  const Mat3 R_EB = rotation_from_quaternion(x.segment<4>(StateLayout::kQuaternion));
  const BodyMotion m{x.segment<3>(StateLayout::kVelocity), x.segment<3>(StateLayout::kRates),
                     R_EB.transpose() * u.wind_E_mps, gravity_B(R_EB),
                     options.rotor_body_acceleration_coupling || !options.cg_specific_force_B
                         ? nullptr
                         : &*options.cg_specific_force_B};
  // Loads that depend on the state only; the drive train.
  Workspace w;
  rotor_speeds(model, x, w);
  rotor_aero_all(model, x, u, m, atm.density_kg_m3, R_EB, env, w, x_dot, out);
  if (model.uses_rotor_wake) rotor_wakes(model, x, atm.density_kg_m3, w);
  stateless_loads(model, x, u, m, atm.density_kg_m3, w, x_dot, out);
  if (model.layout.contact_count > 0 || out) ground_loads(model, x, u, m, R_EB, env, options.ground_contact, w, x_dot, out);
  drive_train_pass(model, x, u, atm, options, w, x_dot, out);
  // Pass 1: flap equations without body acceleration, rigid body.
  Loads total;
  rotor_pass(model, x, w, total);
  BodyDerivatives bd = body_pass(model, x, R_EB, total);
  // Pass 2: flap equations with the coupled body accelerations (paper eq. 21), solved exactly from pass 1.
  if (options.rotor_body_acceleration_coupling && model.layout.rotor_count > 0) {
    std::array<Eigen::Vector3d, kMaxRotors> dA;
    std::array<BladeVector, kMaxRotors> dB;
    Vec6 a;
    solve_coupled_acceleration(model, w, bd, dA, dB, a);
    if (out) update_rotor_loads(model, dA, dB, w, total);
  }
  write_results(model, x, m, w, bd, total, atm, x_dot, out);
  return x_dot;
}

}  // namespace helix::model
