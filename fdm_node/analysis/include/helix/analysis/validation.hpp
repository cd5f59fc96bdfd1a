// Validation of the linear models against a published reference set (helix-analyze validate;
// docs/validation.md): at each reference airspeed the configuration is trimmed straight and level and
// linearized (quasi-steady rotor, blade inputs), converted to the reference's states, inputs and sign
// conventions, and compared derivative by derivative and mode by mode.
#pragma once

#include "helix/analysis/linearize.hpp"

#include <array>
#include <complex>
#include <string>
#include <vector>

namespace helix::analysis {

// The derivatives a handling-qualities comparison looks at first (issue targets are stated on them).
inline constexpr std::array<const char*, 14> kKeyDerivatives{"Xu", "Zw", "Mu", "Mw", "Mq", "Yv", "Lv",
                                                             "Lp", "Nv", "Nr", "Z_theta_0", "M_theta_1s",
                                                             "L_theta_1c", "N_theta_0T"};
// A key derivative agrees when it has the reference's sign and lies within 25 % of it.
inline constexpr double kKeyDerivativeTolerance = 0.25;
// A reference eigenvalue is matched by its paired Helix eigenvalue when they are within 0.15 rad/s or 20 %
// of the reference's magnitude, whichever is larger, with the same sign of the real part (stability).
inline constexpr double kEigenvalueAbsTolerance_rad_s = 0.15;
inline constexpr double kEigenvalueRelTolerance = 0.20;

// One reference linear model.
struct ReferenceModel {
  double airspeed_kt = 0.0;
  MatX A;  // reference state order
  MatX B;  // reference state order x reference input order
};

// A reference file (JSON, format in docs/validation.md).
struct ReferenceSet {
  std::string file;
  std::string source;
  std::vector<std::string> states;  // names of LinearModel::states (u w q theta v p phi r), any order
  std::vector<std::string> inputs;  // names of the blade inputs (theta_0 theta_1s theta_1c theta_0T)
  // Padfield's convention: a positive tail-rotor collective gives a positive (starboard) side force.
  bool tail_collective_positive_side_force = false;
  double altitude_m = 0.0;
  std::vector<ReferenceModel> models;  // increasing airspeed
};

// Reads and checks a reference file. Throws std::invalid_argument "file:line: path: message" (line 0 when
// the place has no line) for an unreadable file, malformed JSON, unknown state or input names, a listed
// airspeed without a model, or matrices of the wrong size.
ReferenceSet read_reference(const std::string& path);

struct DerivativeComparison {
  std::string name;  // "Xu", "M_theta_1s", "theta_dot_q", ...
  double helix = 0.0;
  double reference = 0.0;
  bool key = false;
  double ratio() const { return reference != 0.0 ? helix / reference : 0.0; }
  bool same_sign() const { return (helix > 0.0) == (reference > 0.0) && (helix != 0.0) == (reference != 0.0); }
  bool agrees() const;  // same sign and |ratio - 1| <= kKeyDerivativeTolerance
};

// Helix's eigenvalue of a mode when one entry of Helix's A takes the reference's value (the others kept).
struct Substitution {
  std::string derivative;        // "Lp", "Mv", "theta_dot_r", ...
  std::complex<double> helix;    // the mode's eigenvalue then (imag >= 0)
  double distance = 0.0;         // |helix - reference eigenvalue|
};

struct ModePair {
  std::string mode;  // from the reference eigenvector: "phugoid", "Dutch roll", "roll subsidence", ...
  std::complex<double> reference;
  std::complex<double> helix;
  bool matched = false;
  // For an unmatched mode: the kSubstitutionsShown single substitutions that bring Helix's eigenvalue
  // closest to the reference's, closest first (which derivative differences separate the two).
  std::vector<Substitution> closest_substitutions;
};

// Substitutions listed per unmatched mode.
inline constexpr int kSubstitutionsShown = 3;

struct ValidationPoint {
  double airspeed_kt = 0.0;
  bool converged = false;
  std::string message;           // why the trim failed
  TrimResult trim;
  MatX A, B;                     // Helix's, in the reference's states, inputs and conventions
  const ReferenceModel* reference = nullptr;
  std::vector<DerivativeComparison> derivatives;  // every entry of A then B, row-major
  std::vector<ModePair> modes;   // one per reference eigenvalue with imag >= 0
  int key_agree = 0, key_total = 0;
  int modes_matched = 0, modes_total = 0;
};

// Trims, linearizes and compares at reference model `index`.
ValidationPoint validate_point(const model::Model& m, const ReferenceSet& ref, std::size_t index);

// Name of A(row, col) or B(row, col) in the reference's order: force and moment rows are X Y Z L M N
// (u v w p q r), kinematic rows theta_dot, phi_dot, ...; "Xu", "L_theta_1c", "phi_dot_p".
std::string derivative_name(const std::string& row_state, const std::string& column, bool input);

// Pairs two eigenvalue sets one to one, minimising the summed distance (exhaustive for up to 9, greedy
// beyond). Returns for each `reference` index the index into `helix`.
std::vector<int> pair_eigenvalues(const Eigen::VectorXcd& reference, const Eigen::VectorXcd& helix);

// For each entry (r, c) where A_helix and A_reference differ: A_helix with that entry replaced by the
// reference's, and the eigenvalue of it nearest to `helix` (the mode followed through the change; imag >= 0).
// Returns the `count` of them nearest to `reference`, nearest first, each named by derivative_name of its
// row's and column's state.
std::vector<Substitution> closest_substitutions(const MatX& A_helix, const MatX& A_reference,
                                                std::complex<double> helix, std::complex<double> reference,
                                                int count, const std::vector<std::string>& states);

// A mode name from an eigenvalue and its eigenvector over `states` (see ModePair), at airspeed V.
std::string mode_name(std::complex<double> lambda, const Eigen::VectorXcd& vector,
                      const std::vector<std::string>& states, double airspeed_mps);

}  // namespace helix::analysis
