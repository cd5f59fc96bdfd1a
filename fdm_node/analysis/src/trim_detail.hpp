// Pieces of the fuselage trim (trim.cpp) shared with the periodic trim of individual-blade rotors
// (periodic_trim.cpp). Internal to helix_analysis.
#pragma once

#include "helix/analysis/newton.hpp"
#include "helix/analysis/trim.hpp"

namespace helix::analysis::detail {

// The evaluation of trim: no body-acceleration terms in the rotor equations (paper eq. 22), the rotor speed
// held by its governor, no ground contact (a trim is of free flight).
model::EvalOptions trim_eval_options();

// The drive train at the governed steady state for the rotors' load torque at x (evaluated with eval).
void set_drive_train(const model::Model& m, const DerivativeFunction& f, model::StateVector& x, const model::Inputs& u,
                     const model::EvalOptions& eval = trim_eval_options());
// The same for a given load torque Q_L (N m; a periodic trim's revolution mean).
void set_drive_train_torque(const model::Model& m, model::StateVector& x, const model::Inputs& u, double load_torque_Nm);

// Fuselage trim variables (Theta, Phi, collective, lateral, longitudinal, pedal), eq. (16): applied to the
// body state and the controls; their scales; their start (from `start` or upright with mid-range controls).
void apply_variables(const VecX& v, const FlightCondition& fc, model::StateVector& x, model::Inputs& u);
VecX variable_scale(const model::Params& p);
VecX initial_variables(const model::Params& p, const TrimResult* start);

// A trim Newton's outcome into the result: the controls, Theta and Phi of its solution, the body residual
// there and the iteration counts (the final residual evaluation counted).
void take_newton_outcome(const NewtonResult& r, const VecX& body, const model::Inputs& u, double theta_rad,
                         double phi_rad, TrimResult& res);
// The fuselage Newton's (variables in initial_variables' order): its outcome, the Jacobian and the names of
// the free variables.
void take_newton_result(const NewtonResult& r, const VecX& body, const model::Inputs& u, TrimResult& res);

// Power required against power available at the trim (not converged, with the reason, when it exceeds).
void check_power(const model::Model& m, const model::Inputs& u, TrimResult& res);

}  // namespace helix::analysis::detail
