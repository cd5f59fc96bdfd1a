// Modular trim of any configuration (paper §IV.A.3): the fuselage level drives the body accelerations
// (u_dot v_dot w_dot p_dot q_dot r_dot), eq. (17), to zero over (Theta Phi coll lat long pedal), eq. (16);
// for every fuselage evaluation the inner levels drive each rotor's flap and inflow derivatives, eq. (19),
// and each tail rotor's inflow derivative, eq. (20), to zero, with the body-acceleration terms removed
// from the rotor equations, eq. (22).
#pragma once

#include "helix/analysis/flight_condition.hpp"
#include "helix/analysis/newton.hpp"
#include "helix/model/model.hpp"

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace helix::analysis {

// f(x, u, options, out): the model's derivatives at fixed environment (tests may pass their own).
using DerivativeFunction = std::function<model::StateVector(const model::StateVector&, const model::Inputs&,
                                                            const model::EvalOptions&, model::Outputs*)>;

// model::derivatives bound to a model and environment (t = 0: the model is time-invariant).
DerivativeFunction model_derivatives(const model::Model& m, const model::Environment& env = {});

struct TrimOptions {
  int max_iterations = 40;
  // Body accelerations at trim below 1e-6 m/s^2 and rad/s^2: a drift of ~1e-5 m/s (or 1e-5 rad/s)
  // after 10 s, far below anything a simulation or linearization notices; Newton reaches it in a few steps.
  double tolerance = 1e-6;
  int rotor_max_iterations = 40;
  // Rotor residuals scaled by the rotor speed (beta rows by Omega, beta_dot rows by Omega^2, inflow rows by
  // Omega): 1e-10 leaves flap angles ~1e-10 rad from the exact rotor trim, so that the fuselage level's
  // finite differences see no noise from the inner solve.
  double rotor_tolerance = 1e-10;
  model::Environment env;
  // Periodic trim (configurations with individual-blade rotors, periodic_trim below): the rotor azimuth step
  // of the body-fixed RK4 march, rad (0.5 to 30 deg; 5 deg resolves the 4/rev loads of a 4-bladed rotor to
  // ~1e-3, docs/individual_blades.md), and the periodicity tolerance: the largest change of a rotor state
  // over one revolution (flap angles in rad, flap rates per Omega, inflow ratios), below which the rotor is
  // periodic. 1e-10 keeps the revolution-mean body accelerations ~1e-8 from their periodic value, far below
  // the fuselage level's finite differences and tolerance.
  double azimuth_step_rad = 5.0 * 3.14159265358979323846 / 180.0;
  double periodicity_tolerance = 1e-10;
  int max_revolutions = 400;  // per march to periodicity
};

// Azimuth steps periodic_trim accepts (TrimOptions::azimuth_step_rad), rad.
inline constexpr double kMinAzimuthStep_rad = 0.5 * 3.14159265358979323846 / 180.0;
inline constexpr double kMaxAzimuthStep_rad = 30.0 * 3.14159265358979323846 / 180.0;

// Cosine and sine amplitudes of harmonics 1 .. H of a periodic vector quantity sampled at the azimuth steps of
// one revolution: f(psi) = mean + sum_h (cos[h-1] cos h psi + sin[h-1] sin h psi) (discrete Fourier analysis,
// exact for harmonics below half the samples per revolution).
struct Harmonics3 {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> cos;
  std::vector<Eigen::Vector3d> sin;
};

// Per main rotor of a periodic trim.
struct PeriodicRotor {
  int blades = 0;                // 0: a multiblade rotor (its loads are steady; harmonics all zero)
  Harmonics3 hub_force_B;        // N, body axes, over the rotor azimuth Psi of blade 0 (the rotor's own azimuth)
  Harmonics3 hub_moment_B;       // N m, about the hub centre, body axes
  // Blade 0's flap over the revolution: beta_0, beta_1c, beta_1s (rad) of beta(psi) = beta_0 + beta_1c cos psi +
  // beta_1s sin psi + ..., and its 2/rev amplitudes (cos, sin).
  Eigen::Vector3d blade0_flap = Eigen::Vector3d::Zero();
  Eigen::Vector2d blade0_flap_2 = Eigen::Vector2d::Zero();
};

// What a periodic trim adds to a TrimResult.
struct PeriodicTrim {
  double azimuth_step_rad = 0.0;  // the step used: 2 pi / steps_per_revolution
  int steps_per_revolution = 0;
  int harmonics = 0;              // of the hub loads: 1 .. 2 N_max at least
  double periodicity = 0.0;       // change of the rotor states over the last revolution (scaled, see TrimOptions)
  int revolutions = 0;            // marched in all residual evaluations
  // Per-revolution change of the first march (from the blades set from the multiblade twin, or from the
  // warm start): the rotor's convergence to periodicity; and of the final march (from the last iterate).
  std::vector<double> first_revolution_changes;
  std::vector<double> revolution_changes;
  std::vector<PeriodicRotor> rotors;
  // The state at each azimuth step of the final revolution (state 0 = TrimResult::x, Psi = 0).
  std::vector<model::StateVector> revolution;
  std::string twin_message;       // the multiblade twin's trim report when it did not converge
  int twin_iterations = 0;
};

// Names of the fuselage trim variables, eq. (16), and residuals, eq. (17).
inline constexpr std::array<const char*, 6> kTrimVariableNames{"theta", "phi", "collective", "lateral_cyclic",
                                                               "longitudinal_cyclic", "pedal"};
inline constexpr std::array<const char*, 6> kTrimResidualNames{"u_dot", "v_dot", "w_dot",
                                                               "p_dot", "q_dot", "r_dot"};

struct TrimResult {
  bool converged = false;
  int iterations = 0;
  int evaluations = 0;                  // fuselage-level evaluations (each with its rotor trims)
  double residual_norm = 0.0;           // max |body acceleration|, m/s^2 or rad/s^2
  double rotor_residual = 0.0;          // max scaled rotor residual at the solution
  std::string message;                  // failure report ("" when converged) and notes
  std::vector<std::string> free_variables;  // trim variables that move no residual (held at their start)
  FlightCondition condition;
  double theta_rad = 0.0;
  double phi_rad = 0.0;
  model::StateVector x;                 // trimmed state (body and rotor states)
  model::Inputs u;                      // trimmed pilot controls
  model::Outputs outputs;               // loads, thrust, power at the trim
  Eigen::Matrix<double, 6, 1> body_residual = Eigen::Matrix<double, 6, 1>::Zero();
  // Engine power: what the rotors need through the drive train (Q_L Omega_n of drive_train.hpp) and what the
  // running engines have at this altitude and temperature (0 without engines). A trim that needs more than
  // there is does not converge: it says so.
  double power_required_W = 0.0;
  double power_available_W = 0.0;
  bool on_ground = false;               // a ground trim (ground_start.hpp): the ground contact is part of it
  MatX jacobian;                        // last fuselage Jacobian (warm start of the next sweep point)
  // Set for a configuration with individual-blade rotors (periodic_trim): x is the state at rotor azimuth
  // Psi = 0 of one revolution of the periodic solution, `outputs` its revolution means (loads, thrust,
  // torque, power), body_residual the revolution-mean body accelerations.
  std::optional<PeriodicTrim> periodic;
};

// Sets position, attitude, velocity and rates of x for the flight condition and (Theta, Phi), eq. (9)-(15).
void set_body_state(const FlightCondition& fc, double theta, double phi, model::StateVector& x);

// Inner levels: Newton on each rotor's (flap, inflow) slice and each tail rotor's inflow, Gauss-Seidel over
// the rotors, with the body states and controls fixed. Returns the max scaled rotor residual. The rotor
// equations see the CG's specific force of a steady state at x, or cg_specific_force_B when given
// (model::EvalOptions; the quasi-steady linear models hold their trim's).
struct RotorTrimCache {
  std::vector<MatX> jacobians;  // one per rotor and tail rotor, reused (chord Newton) across calls
};
double trim_rotor_states(const model::Model& m, const DerivativeFunction& f, model::StateVector& x,
                         const model::Inputs& u, const TrimOptions& options, RotorTrimCache* cache = nullptr,
                         const model::Vec3* cg_specific_force_B = nullptr);

// Whether some main rotor of the model has individual blades (StateLayout::RotorSlice::blades > 0).
bool has_individual_blades(const model::Model& m);

// The multiblade flap coordinates beta_0, beta_1c, beta_1s (rad) of main rotor k at the trim: the states of a
// multiblade rotor; for individual blades blade 0's Fourier coefficients over the periodic revolution.
Eigen::Vector3d trim_flap(const model::Model& m, const TrimResult& t, int k);

// Periodic trim of a configuration with individual-blade rotors (docs/individual_blades.md): (a) trims the
// multiblade twin (the same parameters with every rotor multiblade); (b) sets the blades from its multiblade
// flap at Psi = 0; (c) with the body held (trim evaluation options, body and drive-train derivatives zeroed)
// marches the rotor states with RK4 (model::rk4_generic on model::derivatives) revolution by revolution at
// TrimOptions::azimuth_step_rad until they change by less than periodicity_tolerance over one revolution;
// (d) Newton on the six fuselage variables drives the revolution-mean body accelerations to zero, every
// residual re-marching from the current rotor states. trim() calls it for such a model.
TrimResult periodic_trim(const model::Model& m, const FlightCondition& fc, const TrimOptions& options = {},
                         const TrimResult* start = nullptr);

// Full trim. `start` (a nearby trim, e.g. the previous sweep point) warm-starts attitude, controls, rotor
// states and the Jacobian; otherwise Theta = Phi = 0 (upright solution) and mid-range controls.
TrimResult trim(const model::Model& m, const FlightCondition& fc, const TrimOptions& options = {},
                const TrimResult* start = nullptr, const DerivativeFunction* f = nullptr);

}  // namespace helix::analysis
