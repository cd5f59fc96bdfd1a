// Rotor-model-agnostic induced inflow: uniform momentum (1 state), Pitt-Peters dynamic inflow (3 states),
// Peters-He finite-state inflow (configurable harmonics). Pure functions on caller-owned arrays.
//
// Conventions (the rotor model relies on them):
// - Standard rotor frame of a COUNTER-CLOCKWISE rotor seen from above (a clockwise rotor is mirrored by the
//   caller): hub axes x forward, y right, z down along the shaft. Azimuth psi is measured from the tail
//   (blade over the tail at psi = 0) in the direction of rotation; the blade station at r_bar = r/R lies at
//   (x, y) = r (-cos psi, sin psi). psi = 90 deg is the advancing side (right).
// - Inflow states are induced inflow ratios (velocity / (Omega R)), positive down through the disc.
//   lambda_i(r_bar, psi) = sum_j phi_j(r_bar, psi) x_j (inflow_basis).
// - State order:
//     Uniform:     [lambda_0]
//     PittPeters:  [lambda_0, lambda_1c, lambda_1s], basis 1, r_bar cos psi, r_bar sin psi
//                  (lambda_1c > 0: more downwash over the tail; lambda_1s > 0: more on the advancing side)
//     PetersHe:    for m = 0 .. max_harmonic: the cosine states alpha_n^m for n = m+1, m+3, ... <=
//                  max_radial_order (n ascending), then (m >= 1) the sine states beta_n^m in the same n
//                  order. Basis phi_n^m(r_bar) cos(m psi) / sin(m psi), phi_n^m normalized as in Peters & He
//                  (1991): int_0^1 phi_n^m phi_j^m sqrt(1 - r_bar^2) r_bar dr_bar = delta_nj.
//                  With max_harmonic 1, max_radial_order 2 the states are [alpha_1^0, alpha_2^1, beta_2^1]
//                  = [lambda_0, lambda_1c, lambda_1s] / [sqrt(3), sqrt(15/2), sqrt(15/2)]: same basis and same
//                  apparent masses as Pitt-Peters, but not the same L matrix (Peters-He's Galerkin values give
//                  steady lambda_0 = (9/16) C_T / V_T instead of 1/2, lambda_1c/lambda_0 = (2 pi/3) X instead of
//                  (15 pi/32) X, lambda_1s = (75/32) C_1s / V_m instead of 2; tests/model_core/test_inflow.cpp).
// - Forcing tau (inflow_forcing_add): the caller zeroes tau[0..n), then adds every blade element at every
//   azimuth station with its thrust share dCT = dT / (rho pi R^2 (Omega R)^2) (upward positive, already
//   divided by the number of azimuth stations and multiplied by the blade count). For Pitt-Peters tau =
//   [C_T, C_1c, C_1s] with C_1c = sum dCT r_bar cos psi, C_1s = sum dCT r_bar sin psi (the aerodynamic
//   moment coefficients about the hub, signed like the basis, so the L matrix is symmetric); for Peters-He
//   the generalized pressure coefficients tau_n^m of Peters & He (1991) (1/(2 pi) and 1/pi weights).
#pragma once

#include "helix/model/params.hpp"

#include <array>

namespace helix::model {

// Number of inflow states of the model (Uniform 1, PittPeters 3, PetersHe from the truncation).
// Independent of params.state_count (which the config reader fills with this same value).
int inflow_state_count(const InflowParams& params);

// Shape functions at (r_bar, psi): phi[0 .. inflow_state_count) so that lambda_i = sum phi[j] x[j].
void inflow_basis(const InflowParams& params, double r_bar, double psi, double* phi);

// Induced inflow ratio lambda_i(r_bar, psi) of the states x (convenience: basis dotted with x).
double inflow_at(const InflowParams& params, const double* x, double r_bar, double psi);

// Disc-area average of the induced inflow (1/pi) int int lambda_i r_bar dr_bar dpsi (the lambda_0 of
// momentum theory), for power and output.
double inflow_mean(const InflowParams& params, const double* x);

// Adds one blade element's thrust share dCT at (r_bar, psi) to the generalized forcing tau. Linear in dCT:
// the contribution is dCT times the contribution of dCT = 1, so a rotor model may tabulate it per station.
void inflow_forcing_add(const InflowParams& params, double r_bar, double psi, double dCT, double* tau);

// Hub velocity relative to the air in the hub frame above, divided by Omega R (forward flight mu_x > 0,
// sideslip to the right mu_y > 0, descending mu_z > 0).
struct InflowKinematics {
  double mu_x = 0.0;
  double mu_y = 0.0;
  double mu_z = 0.0;
};

// What the Peters-He model derives from its truncation alone (modes, normalizations, the Gamma coefficients
// of the L matrix and the powers of X they multiply, the pivot order of its elimination), built once by
// make_rotor_tables so that inflow_derivatives does not rebuild it on every call. Fixed size: no allocation.
inline constexpr int kMaxPivotOrders = 16;
struct PetersHeTable {
  int states = 0;
  int max_harmonic = 0;
  std::array<int, kMaxInflowStates> harmonic{};         // m of each state (inflow.hpp order)
  std::array<int, kMaxInflowStates> sine_partner{};     // index of the sin state of a cos pair with m >= 1, else -1
  std::array<double, kMaxInflowStates> inverse_apparent_mass{};  // 1 / K_n^m, K_n^m = (2/pi) H_n^m
  std::array<bool, kMaxInflowStates> momentum_state{};   // (m, n) = (0, 1), always state 0: mass flow V_T, else V_m
  int max_power = 0;                                      // 2 max_harmonic: the largest power of X below
  // The two uncoupled blocks (cos states, sin states): state indices (kMaxInflowStates beyond the block's
  // size: a zero entry of the solver's padded copy of the states), and per entry (row a, column c) of the
  // block L(a, c) = gamma (X^pow_a + sign_b X^pow_b), with gamma per entry, column-major at
  // [c kBlockStride + a] (zero beyond the block's size) so that a column is assembled in vector lanes, and
  // the powers and sign_b, which depend on the harmonics of row and column alone, per column harmonic m
  // and row at [m kBlockStride + a] (0, 0 and 0 beyond the block's size), so that the power terms of a
  // column harmonic are assembled in vector lanes too.
  // Pivoting without a search: partial pivoting (the row of the largest candidate at every step), evaluated
  // at 513 equally spaced X in [0, 1], chooses only a few row orders (at most 7 for every truncation the
  // config allows). Order r (order[r][step] = the pivot row of that step) applies for X below
  // order_limit[r], the midpoint between the last sample with that order and the first with the next one;
  // the last order up to X = 1. peters_he_pivot_ratio measures how close this stays to partial pivoting.
  struct Block {
    static constexpr int kBlockStride = 24;  // kMaxInflowStates rounded up to a multiple of 8
    static constexpr int kHarmonics = 6;     // m = 0 .. 5
    int size = 0;
    std::array<int, kBlockStride> index{};
    std::array<int, kMaxInflowStates> harmonic{};
    // 64-byte aligned: the solver reads them in vector lanes.
    alignas(64) std::array<double, kMaxInflowStates * kBlockStride> gamma{};
    alignas(64) std::array<int, kHarmonics * kBlockStride> pow_a{}, pow_b{};
    alignas(64) std::array<double, kHarmonics * kBlockStride> sign_b{};
    int orders = 0;
    std::array<double, kMaxPivotOrders> order_limit{};
    std::array<std::array<int, kMaxInflowStates>, kMaxPivotOrders> order{};
  };
  std::array<Block, 2> blocks;
};

// The table of a Peters-He model (states = 0 for the other models). Throws std::invalid_argument for a
// harmonic above 5 and std::logic_error if a block would need more than kMaxPivotOrders pivot orders.
PetersHeTable make_peters_he_table(const InflowParams& params);

// For tests: the smallest ratio |pivot| / (largest candidate in the pivot column) over the steps of both
// blocks' eliminations at skew parameter X in [0, 1], with the table's pivot order (1 is partial pivoting).
double peters_he_pivot_ratio(const PetersHeTable& table, double X);

// For tests: the Peters-He L matrix at skew parameter X in wind axes, row-major n x n in state order
// (n = table.states; the entries coupling a cos and a sin state are zero).
void peters_he_L(const PetersHeTable& table, double X, double* L);

// State derivatives of the inflow model: M x_dot / Omega + V L^-1 x = tau (Pitt & Peters 1981; Peters &
// HaQuang 1988; Peters & He 1991). Uniform: the first row of Pitt-Peters with no skew (apparent mass 8/(3 pi),
// mass flow V_T), i.e. dynamic momentum theory. Wake skew from the total inflow lambda = lambda_0 - mu_z
// through the disc and the in-plane advance ratio sqrt(mu_x^2 + mu_y^2); for mu_y != 0 the L matrix is
// applied in the axes of the in-plane flow (states and forcing rotated, then rotated back).
// omega_rad_s > 0 is the rotor speed. x, tau, x_dot: inflow_state_count entries each.
// peters_he: make_peters_he_table(params), which the model precomputes; nullptr builds it here on every
// call, pivot-order scan included (hundreds of eliminations): for one-off calls and tests only.
void inflow_derivatives(const InflowParams& params, const double* x, const double* tau,
                        const InflowKinematics& kin, double omega_rad_s, double* x_dot,
                        const PetersHeTable* peters_he = nullptr);

// Steady hover states for a thrust coefficient C_T > 0 in still air: uniform inflow sqrt(C_T / 2) in the
// mean state, all other states zero. A starting guess for trim and make_state.
void inflow_hover_guess(const InflowParams& params, double CT, double* x);

}  // namespace helix::model
