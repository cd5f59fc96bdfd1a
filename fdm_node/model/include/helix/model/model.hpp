// The flight dynamics model's public contract (DESIGN.md §2): an immutable Model, a flat fixed-size state,
// and one pure function f(model, x, u, env, t) -> x_dot. Trim, linearization, offline simulation and the
// real-time node all call this same function; the one integrator (RK4) lives in integrator.hpp.
#pragma once

#include "helix/model/blade_geometry.hpp"
#include "helix/model/drive_train.hpp"
#include "helix/model/ground_contact.hpp"
#include "helix/model/params.hpp"
#include "helix/model/rotor.hpp"
#include "helix/model/terrain.hpp"

#include <array>
#include <optional>

namespace helix::model {

// Body 13 + per rotor (6 flap + inflow) + per tail rotor 1 + drive train (rotor speed, per engine torque,
// governor) + per contact point 2, at the limits of params.hpp.
// (individual blades: 2 N + 1 rotor states instead of 6).
inline constexpr int kMaxRotorFlapStates = 2 * kMaxIndividualBlades + 1 > 6 ? 2 * kMaxIndividualBlades + 1 : 6;
inline constexpr int kMaxStates = 13 + kMaxRotors * (kMaxRotorFlapStates + kMaxInflowStates) + kMaxTailRotors + 2 +
                                  kMaxEngines + kContactStates * kMaxContacts;

// Fixed capacity, dynamic size: stored inline, never allocates.
using StateVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxStates, 1>;

// Offsets of the named views into the flat state. Body states refer to the centre of gravity:
//   [0..2]  p_EG_E   NED position of the CG, m (z down; altitude = -z)
//   [3..6]  q_EB     attitude quaternion (w, x, y, z), body -> NED
//   [7..9]  v_B      CG velocity relative to the earth, body axes (u, v, w), m/s
//   [10..12] omega_B body rates (p, q, r), rad/s
// Per rotor: beta_0, beta_1c, beta_1s, then their time derivatives (non-rotating frame, rad and rad/s) -- or,
// for a rotor of individual blades (BladeModel::Individual), each blade's flap angle beta_k, then each blade's
// flap rate, then the rotor azimuth Psi (rad, of blade 0; blade k at Psi + 2 pi k / N) --
// then inflow states (uniform: lambda_0; Pitt-Peters: lambda_0, lambda_1c, lambda_1s; Peters-He: alpha_n^m,
// beta_n^m in the order documented in inflow.hpp). Per tail rotor: its uniform inflow ratio lambda_0T.
// With the rotor speed degree of freedom (drive_train.hpp): the first main rotor's speed Omega (rad/s), each
// engine's torque (N m, referred to that rotor's shaft), the governor's integral (N m). Per ground contact
// point: its bristle deflection (z1, z2) in the contact frame (ground_contact.hpp), m. The main rotors' inflow
// states are ratios to the NOMINAL tip speed (so that the inflow equations, dimensional momentum balances,
// do not change with the rotor speed; the flap states are those of the actual azimuth psi = int Omega dt).
// Rotor states use the rotor's own azimuth (psi from the tail in the direction of rotation): for a clockwise
// rotor they are the states of its counter-clockwise mirror image (rotor.hpp), so beta_1c > 0 always tilts
// the disc forward, and beta_1s > 0 raises the disc on the advancing side.
struct StateLayout {
  static constexpr int kPosition = 0;
  static constexpr int kQuaternion = 3;
  static constexpr int kVelocity = 7;
  static constexpr int kRates = 10;
  static constexpr int kBodySize = 13;
  struct RotorSlice {
    // Multiblade (blades = 0): 6 entries beta_0, beta_1c, beta_1s, beta_0_dot, beta_1c_dot, beta_1s_dot.
    // Individual blades (blades = N > 0): 2 N + 1 entries beta_k (k < N), beta_dot_k, Psi.
    int flap = 0;
    int inflow = 0;        // first inflow state
    int inflow_count = 0;
    int flap_count = 6;
    int blades = 0;
  };
  int size = kBodySize;
  int rotor_count = 0;
  std::array<RotorSlice, kMaxRotors> rotors{};
  int tail_rotor_count = 0;
  std::array<int, kMaxTailRotors> tail_inflow{};
  int rotor_speed = -1;  // -1: no rotor speed degree of freedom
  int engine_count = 0;  // engines with a torque state (0 without the rotor speed degree of freedom)
  std::array<int, kMaxEngines> engine_torque{};
  int governor = -1;
  int contact_count = 0;
  std::array<int, kMaxContacts> contact{};  // first of the kContactStates friction states
};

// The four pilot controls, in the units of the config's <metrics> ranges.
struct PilotControls {
  double collective = 0.0;
  double lateral_cyclic = 0.0;
  double longitudinal_cyclic = 0.0;
  double pedal = 0.0;
};

struct Inputs {
  PilotControls pilot;
  Vec3 wind_E_mps = Vec3::Zero();  // wind velocity in NED
  // Engine commands (drive_train.hpp): every engine running, the governor on, unless commanded otherwise.
  std::array<EngineControls, kMaxEngines> engines{};
  bool governor_on = true;
  double brake = 0.0;  // wheel brake command in [0, 1] (wheels with a brake)
};

// ISA atmosphere at the altitude -z of the state; a temperature offset for non-standard days. The ground
// (terrain.hpp) is `terrain` when given, else flat at ground_elevation_m (the altitude of the terrain).
struct Environment {
  double isa_temperature_offset_K = 0.0;
  double ground_elevation_m = 0.0;
  const Terrain* terrain = nullptr;
};

// The ground below the NED point (north, east) of an environment.
inline TerrainSample ground_at(const Environment& env, double north_m, double east_m) {
  return env.terrain != nullptr ? env.terrain->at(north_m, east_m) : TerrainSample{env.ground_elevation_m};
}

// Switches of one evaluation. Trim removes the body-acceleration terms from the rotor equations
// (paper eq. 22) and holds the rotor speed (its governor holds it: the rotor and body equations see no
// rotor acceleration; the drive-train rows are computed as always); everything else uses the full coupling.
// Free-flight analyses (trim, and the linear models and step checks about a trim in the air) leave the
// ground contact out: their trims are of free flight whatever the terrain (the contact points' friction
// states then relax as off the ground). Simulation and the node keep it.
//
// Without the coupling the rotor equations see the hub move with the CG's specific force (inertial
// acceleration minus gravity, body axes) of a steady state at this state, omega x v - g. A quasi-steady
// linear model holds its trim's instead (cg_specific_force_B): at a perturbed state the body's own
// acceleration v_dot cancels the change of omega x v - g (U r, -U q, g d theta) up to the change of the loads
// over the mass, so a rotor that saw it would respond to an acceleration the linear model does not have
// (docs/validation.md). Ignored with the coupling, whose rotor equations see the body's acceleration itself.
struct EvalOptions {
  bool rotor_body_acceleration_coupling = true;
  bool hold_rotor_speed = false;
  bool ground_contact = true;
  std::optional<Vec3> cg_specific_force_B;  // m/s^2, body axes
};

struct Loads {
  Vec3 force_B = Vec3::Zero();   // N, body axes
  Vec3 moment_B = Vec3::Zero();  // N m, about the CG, body axes
};

struct RotorOutput {
  Loads loads;
  // The hub's force and its moment about the hub centre, body axes (blade inertia included): for individual
  // blades the instantaneous loads, whose N/rev content is physical.
  Vec3 hub_force_B = Vec3::Zero();
  Vec3 hub_moment_B = Vec3::Zero();
  double thrust_N = 0.0;   // along -z_H
  double torque_Nm = 0.0;  // aerodynamic torque the shaft must supply
  double power_W = 0.0;
  double ground_effect_factor = 1.0;  // k_G of rotor_wake.hpp (1 out of ground effect)
  Eigen::Vector3d theta_rad = Eigen::Vector3d::Zero();  // theta_0, theta_1c, theta_1s after mixing
};

struct TailRotorOutput {
  Loads loads;
  double thrust_N = 0.0;
  double torque_Nm = 0.0;
  double power_W = 0.0;
  double theta_0_rad = 0.0;
};

struct ContactOutput {
  Loads loads;                  // on the aircraft, body axes, moment about the CG
  double normal_N = 0.0;
  double penetration_m = 0.0;   // negative: the height of the point above the ground
  double penetration_rate_mps = 0.0;
  double slip_mps = 0.0;
  bool in_contact = false;
};

// What one evaluation computed besides x_dot, for output only.
struct Outputs {
  std::array<RotorOutput, kMaxRotors> rotors{};
  std::array<TailRotorOutput, kMaxTailRotors> tail_rotors{};
  std::array<Loads, kMaxStabilizers> stabilizers{};
  std::array<Loads, kMaxFuselages> fuselages{};
  Loads total;                      // sum of all aerodynamic and ground loads (no gravity)
  Vec3 accel_B = Vec3::Zero();      // CG acceleration dv/dt + omega x v, body axes, m/s^2
  double airspeed_mps = 0.0;
  double altitude_m = 0.0;
  double density_kg_m3 = 0.0;
  double power_W = 0.0;             // all rotors and tail rotors
  double shaft_power_W = 0.0;       // engine shaft power: power_W plus each rotor's transmission loss
  // Ground: the contact points, their sum (also in `total`), the CG's height above the terrain below it.
  std::array<ContactOutput, kMaxContacts> contacts{};
  Loads ground;
  int contacts_on_ground = 0;
  double height_agl_m = 0.0;
  // Drive train: the first main rotor's speed (nominal without the degree of freedom), the engines' torque
  // through the freewheels (referred to that rotor's shaft) and power, the power the running engines have.
  double rotor_speed_rad_s = 0.0;
  double rotor_speed_dot = 0.0;
  double engine_torque_Nm = 0.0;
  double engine_power_W = 0.0;
  double power_available_W = 0.0;
  double load_torque_Nm = 0.0;      // Q_L of drive_train.hpp (also without the degree of freedom)
};

// Constant linear maps between body axes and a main rotor's computational frame R (rotor.hpp), derived once:
// accel_to_hub: [v_dot_B; omega_dot_B] -> [hub specific force; hub angular acceleration] in R (the terms of
// the hub acceleration that contain body accelerations: v_dot - r x omega_dot);
// hub_to_body: [force_R; moment_R] -> [force_B; moment_B about the CG];
// accel_per_hub_load: M^-1 hub_to_body with M = diag(m I3, J), the body acceleration per hub load;
// hub_load_to_hub_accel: accel_to_hub accel_per_hub_load.
struct RotorBodyMaps {
  Eigen::Matrix<double, 6, 6> accel_to_hub = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 6> hub_to_body = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 6> accel_per_hub_load = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 6> hub_load_to_hub_accel = Eigen::Matrix<double, 6, 6>::Zero();
};

// Immutable model: parameters plus what is derived from them once (layout, blade stations, ...).
struct Model {
  Params params;
  StateLayout layout;
  // Derived once by make_model (fixed size; read by derivatives(), which allocates nothing):
  std::array<RotorTables, kMaxRotors> rotor_tables{};                // blade and azimuth stations per rotor
  std::array<AirfoilKernel, kMaxStabilizers> stabilizer_airfoils{};  // finite-aspect-ratio lift slope
  Mat3 inertia_inv_kgm2 = Mat3::Identity();                          // inverse of params.mass.inertia_kgm2
  std::array<RotorBodyMaps, kMaxRotors> rotor_body_maps{};           // rotor-body acceleration coupling
  // Disc average of the induced inflow per state (inflow_mean of a unit state): lambda_0 = w . x_inflow.
  std::array<std::array<double, kMaxInflowStates>, kMaxRotors> inflow_mean_weights{};
  bool uses_rotor_wake = false;  // some component has an enabled RotorWakeInteraction
  DriveTrainModel drive_train;   // rotor speed, engines, governor (drive_train.hpp)
};

// Builds the model (layout and derived constants) from loaded parameters.
Model make_model(const Params& params);

// x_dot = f(model, x, u, env, t). Pure: no I/O, no clock, no hidden state, no allocation.
// When `out` is given it receives the component loads of this evaluation.
StateVector derivatives(const Model& model, const StateVector& x, const Inputs& u, const Environment& env,
                        double t, Outputs* out = nullptr, const EvalOptions& options = {});

// A state at rest: given NED position, attitude (Euler 3-2-1, rad), body velocity; rotor and inflow states
// zero except a hover-like inflow guess, the rotor at its nominal speed with the engines sharing a hover-like
// torque guess, the ground contacts unloaded. The starting point of trim and of simple tests.
StateVector make_state(const Model& model, const Vec3& p_E, double phi, double theta, double psi,
                       const Vec3& v_B, const Vec3& omega_B = Vec3::Zero());

// Whether the state is a crash on the ground (GroundReactionParams::crash): a contact point touching down
// faster than the sink-rate limit, a strut loaded beyond its max_load, pitch or roll beyond the limits with a
// contact on the ground; without contact points, the CG below the terrain. `out` is this state's (one
// derivatives() evaluation with outputs). When it is, writes the reason ("touchdown at 3.4 m/s on
// 'main_left' exceeds the sink-rate limit 3 m/s") into why[0 .. n) and returns true. Allocation-free.
bool ground_crash(const Model& model, const StateVector& x, const Outputs& out, char* why, std::size_t n);

// The multiblade flap coordinates (beta_0, beta_1c, beta_1s and their time derivatives, rad, rad/s) of main
// rotor i: the states themselves for a multiblade rotor; for individual blades their multiblade transform
// (Johnson, "Helicopter Theory" §8.4) beta_0 = 1/N sum beta_k, beta_1c = 2/N sum beta_k cos psi_k,
// beta_1s = 2/N sum beta_k sin psi_k (psi_k = Psi + 2 pi k / N), the rates its time derivatives at the rotor's
// speed omega_rad_s (d psi_k / dt).
FlapState multiblade_flap(const Model& model, const StateVector& x, int i, double omega_rad_s);

// Euler angles (phi, theta, psi) of the state's quaternion, rad.
Vec3 euler_angles(const StateVector& x);

// Blade pitch after mixing (theta_0, theta_1c, theta_1s), rad, of a rotor for given pilot controls.
Eigen::Vector3d mix_controls(const ControlMixing& mixing, const PilotControls& pilot);

}  // namespace helix::model
