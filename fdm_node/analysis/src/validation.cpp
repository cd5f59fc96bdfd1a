// Linear models against a reference set (validation.hpp).
#include "helix/analysis/validation.hpp"

#include "helix/common/input_file.hpp"

#include <nlohmann/json.hpp>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace helix::analysis {
namespace {

constexpr double kKnot_mps = 1852.0 / 3600.0;
const std::vector<std::string> kStateNames{"u", "w", "q", "theta", "v", "p", "phi", "r"};
const std::vector<std::string> kInputNames{"theta_0", "theta_1s", "theta_1c", "theta_0T"};

// Where a reference file is wrong: "file:line: path: message", the line of the first occurrence of the
// quoted key in the text (0 when it does not occur).
[[noreturn]] void fail(const std::string& file, const std::string& text, const std::string& key,
                       const std::string& path, const std::string& message) {
  int line = 0;
  if (const std::size_t at = key.empty() ? std::string::npos : text.find("\"" + key + "\""); at != std::string::npos) {
    line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
  }
  throw std::invalid_argument(file + ":" + std::to_string(line) + ": " + path + ": " + message);
}

// A rows x cols matrix of numbers from a JSON array of arrays.
MatX matrix(const nlohmann::json& j, int rows, int cols, const std::string& file, const std::string& text,
            const std::string& key, const std::string& path) {
  if (!j.is_array() || static_cast<int>(j.size()) != rows) {
    fail(file, text, key, path, "expected " + std::to_string(rows) + " rows");
  }
  MatX m(rows, cols);
  for (int r = 0; r < rows; ++r) {
    const nlohmann::json& row = j[static_cast<std::size_t>(r)];
    if (!row.is_array() || static_cast<int>(row.size()) != cols) {
      fail(file, text, key, path + "[" + std::to_string(r) + "]", "expected " + std::to_string(cols) + " numbers");
    }
    for (int c = 0; c < cols; ++c) {
      const nlohmann::json& v = row[static_cast<std::size_t>(c)];
      if (!v.is_number() || !std::isfinite(v.get<double>())) {
        fail(file, text, key, path + "[" + std::to_string(r) + "][" + std::to_string(c) + "]", "not a finite number");
      }
      m(r, c) = v.get<double>();
    }
  }
  return m;
}

// A list of names, each one of `allowed`, none twice.
std::vector<std::string> names(const nlohmann::json& j, const std::vector<std::string>& allowed,
                               const std::string& file, const std::string& text, const std::string& key) {
  if (!j.is_array() || j.empty()) fail(file, text, key, "meta/" + key, "expected a list of names");
  std::vector<std::string> out;
  for (const nlohmann::json& n : j) {
    if (!n.is_string() || std::find(allowed.begin(), allowed.end(), n.get<std::string>()) == allowed.end()) {
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "" : " ") + a;
      fail(file, text, key, "meta/" + key, "unknown name " + n.dump() + " (expected some of: " + list + ")");
    }
    if (std::find(out.begin(), out.end(), n.get<std::string>()) != out.end()) {
      fail(file, text, key, "meta/" + key, "name " + n.dump() + " twice");
    }
    out.push_back(n.get<std::string>());
  }
  return out;
}

// Index of `name` in `list` (-1 when absent).
int index_of(const std::vector<std::string>& list, const std::string& name) {
  const auto it = std::find(list.begin(), list.end(), name);
  return it == list.end() ? -1 : static_cast<int>(it - list.begin());
}

// The letter of a force or moment row: X Y Z for u v w, L M N for p q r; "" for a kinematic row.
std::string row_letter(const std::string& state) {
  static const std::vector<std::pair<std::string, std::string>> letters{{"u", "X"}, {"v", "Y"}, {"w", "Z"},
                                                                       {"p", "L"}, {"q", "M"}, {"r", "N"}};
  for (const auto& [s, l] : letters)
    if (s == state) return l;
  return "";
}

// Helix's linear model in the reference's states and inputs, with the reference's tail-collective sign.
void convert(const LinearModel& lm, const model::Model& m, const ReferenceSet& ref, ValidationPoint& p) {
  const int n = static_cast<int>(ref.states.size()), k = static_cast<int>(ref.inputs.size());
  p.A = MatX::Zero(n, n);
  p.B = MatX::Zero(n, k);
  std::vector<int> si(static_cast<std::size_t>(n)), ii(static_cast<std::size_t>(k));
  for (int r = 0; r < n; ++r) si[static_cast<std::size_t>(r)] = index_of(lm.states, ref.states[static_cast<std::size_t>(r)]);
  for (int c = 0; c < k; ++c) ii[static_cast<std::size_t>(c)] = index_of(lm.inputs, ref.inputs[static_cast<std::size_t>(c)]);
  for (int c = 0; c < k; ++c) {
    if (ii[static_cast<std::size_t>(c)] < 0) {
      throw std::invalid_argument("the configuration's linear model has no input " + ref.inputs[static_cast<std::size_t>(c)] +
                                  " (blade inputs need one main and one tail rotor)" + (lm.note.empty() ? "" : ": " + lm.note));
    }
  }
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) p.A(r, c) = lm.A(si[static_cast<std::size_t>(r)], si[static_cast<std::size_t>(c)]);
    for (int c = 0; c < k; ++c) p.B(r, c) = lm.B(si[static_cast<std::size_t>(r)], ii[static_cast<std::size_t>(c)]);
  }
  // Helix's theta_0T gives thrust along the tail rotor's thrust axis; Padfield's gives +Y.
  const int t = index_of(ref.inputs, "theta_0T");
  if (t >= 0 && ref.tail_collective_positive_side_force && !m.params.tail_rotors.empty()) {
    if (m.params.tail_rotors.front().thrust_axis_B.y() < 0.0) p.B.col(t) *= -1.0;
  }
}

void compare(const ReferenceSet& ref, ValidationPoint& p) {
  const ReferenceModel& rm = *p.reference;
  const int n = static_cast<int>(ref.states.size()), k = static_cast<int>(ref.inputs.size());
  auto add = [&](const std::string& row, const std::string& col, bool input, double h, double r) {
    DerivativeComparison d{derivative_name(row, col, input), h, r, false};
    d.key = std::find_if(kKeyDerivatives.begin(), kKeyDerivatives.end(), [&](const char* s) { return d.name == s; }) !=
            kKeyDerivatives.end();
    if (d.key) {
      ++p.key_total;
      p.key_agree += d.agrees();
    }
    p.derivatives.push_back(d);
  };
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) add(ref.states[static_cast<std::size_t>(r)], ref.states[static_cast<std::size_t>(c)], false, p.A(r, c), rm.A(r, c));
    for (int c = 0; c < k; ++c) add(ref.states[static_cast<std::size_t>(r)], ref.inputs[static_cast<std::size_t>(c)], true, p.B(r, c), rm.B(r, c));
  }
  // Modes: eigenvalues paired one to one; one entry per reference eigenvalue with imag >= 0.
  Eigen::EigenSolver<MatX> er(rm.A), eh(p.A, false);
  const Eigen::VectorXcd lr = er.eigenvalues(), lh = eh.eigenvalues();
  const std::vector<int> pair = pair_eigenvalues(lr, lh);
  for (Eigen::Index i = 0; i < lr.size(); ++i) {
    if (lr[i].imag() < 0.0) continue;
    ModePair mp;
    mp.reference = lr[i];
    mp.helix = lh[pair[static_cast<std::size_t>(i)]];
    if (mp.helix.imag() < 0.0) mp.helix = std::conj(mp.helix);
    mp.mode = mode_name(lr[i], er.eigenvectors().col(i), ref.states, p.airspeed_kt * kKnot_mps);
    const double tol = std::max(kEigenvalueAbsTolerance_rad_s, kEigenvalueRelTolerance * std::abs(mp.reference));
    mp.matched = std::abs(mp.helix - mp.reference) <= tol && (mp.helix.real() < 0.0) == (mp.reference.real() < 0.0);
    if (!mp.matched) mp.closest_substitutions = closest_substitutions(p.A, rm.A, mp.helix, mp.reference,
                                                                       kSubstitutionsShown, ref.states);
    ++p.modes_total;
    p.modes_matched += mp.matched;
    p.modes.push_back(mp);
  }
}

}  // namespace

bool DerivativeComparison::agrees() const {
  return same_sign() && std::abs(ratio() - 1.0) <= kKeyDerivativeTolerance;
}

std::string derivative_name(const std::string& row_state, const std::string& column, bool input) {
  const std::string letter = row_letter(row_state);
  if (letter.empty()) return row_state + "_dot_" + column;  // kinematic row
  return letter + (input ? "_" : "") + column;
}

ReferenceSet read_reference(const std::string& path) {
  std::string text;
  const std::string problem = io::read_input_file(path, text);
  if (!problem.empty()) throw std::invalid_argument(path + ": " + problem);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    const std::size_t at = std::min<std::size_t>(e.byte, text.size());
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
    throw std::invalid_argument(path + ":" + std::to_string(line) + ": json: not valid JSON");
  }
  ReferenceSet ref;
  ref.file = path;
  if (!j.is_object() || !j.contains("meta") || !j["meta"].is_object()) fail(path, text, "meta", "meta", "missing object");
  const nlohmann::json& meta = j["meta"];
  ref.source = meta.value("source", "");
  if (!meta.contains("state_order")) fail(path, text, "meta", "meta/state_order", "missing");
  if (!meta.contains("input_order")) fail(path, text, "meta", "meta/input_order", "missing");
  ref.states = names(meta["state_order"], kStateNames, path, text, "state_order");
  ref.inputs = names(meta["input_order"], kInputNames, path, text, "input_order");
  ref.tail_collective_positive_side_force = meta.value("tail_collective_positive_side_force", false);
  if (meta.contains("altitude_m")) {
    if (!meta["altitude_m"].is_number()) fail(path, text, "altitude_m", "meta/altitude_m", "not a number");
    ref.altitude_m = meta["altitude_m"].get<double>();
  }
  if (!meta.contains("airspeeds_kt") || !meta["airspeeds_kt"].is_array() || meta["airspeeds_kt"].empty()) {
    fail(path, text, "meta", "meta/airspeeds_kt", "missing list of the reference airspeeds");
  }
  if (!j.contains("models") || !j["models"].is_object()) fail(path, text, "models", "models", "missing object");
  const int n = static_cast<int>(ref.states.size()), k = static_cast<int>(ref.inputs.size());
  for (const nlohmann::json& v : meta["airspeeds_kt"]) {
    if (!v.is_number() || !(v.get<double>() >= 0.0)) fail(path, text, "airspeeds_kt", "meta/airspeeds_kt", "airspeed " + v.dump() + " is not a number >= 0");
    const double kt = v.get<double>();
    std::ostringstream key;
    key << kt;
    if (!j["models"].contains(key.str())) fail(path, text, "airspeeds_kt", "models", "no model for airspeed " + key.str() + " kt");
    const nlohmann::json& mj = j["models"][key.str()];
    if (!mj.contains("A") || !mj.contains("B")) fail(path, text, key.str(), "models/" + key.str(), "needs A and B");
    ReferenceModel rm;
    rm.airspeed_kt = kt;
    rm.A = matrix(mj["A"], n, n, path, text, key.str(), "models/" + key.str() + "/A");
    rm.B = matrix(mj["B"], n, k, path, text, key.str(), "models/" + key.str() + "/B");
    ref.models.push_back(std::move(rm));
  }
  std::sort(ref.models.begin(), ref.models.end(), [](const auto& a, const auto& b) { return a.airspeed_kt < b.airspeed_kt; });
  return ref;
}

ValidationPoint validate_point(const model::Model& m, const ReferenceSet& ref, std::size_t index) {
  ValidationPoint p;
  p.reference = &ref.models.at(index);
  p.airspeed_kt = p.reference->airspeed_kt;
  FlightCondition fc;
  fc.airspeed_mps = p.airspeed_kt * kKnot_mps;
  fc.altitude_m = ref.altitude_m;
  p.trim = trim(m, fc);
  p.converged = p.trim.converged;
  if (!p.converged) {
    p.message = p.trim.message;
    return p;
  }
  convert(linearize(m, p.trim), m, ref, p);
  compare(ref, p);
  return p;
}

std::vector<int> pair_eigenvalues(const Eigen::VectorXcd& reference, const Eigen::VectorXcd& helix) {
  const int n = static_cast<int>(reference.size());
  std::vector<int> best(static_cast<std::size_t>(n), 0);
  if (helix.size() != reference.size() || n == 0) return best;
  auto cost = [&](const std::vector<int>& perm) {
    double c = 0.0;
    for (int i = 0; i < n; ++i) c += std::abs(reference[i] - helix[perm[static_cast<std::size_t>(i)]]);
    return c;
  };
  std::vector<int> perm(static_cast<std::size_t>(n));
  std::iota(perm.begin(), perm.end(), 0);
  if (n <= 9) {
    // Exhaustive: 9! = 362880 assignments at most.
    double best_cost = cost(perm);
    best = perm;
    while (std::next_permutation(perm.begin(), perm.end())) {
      const double c = cost(perm);
      if (c < best_cost) best_cost = c, best = perm;
    }
    return best;
  }
  // Greedy: the closest remaining pair first.
  std::vector<bool> used_r(static_cast<std::size_t>(n), false), used_h(static_cast<std::size_t>(n), false);
  for (int step = 0; step < n; ++step) {
    double d = INFINITY;
    int bi = 0, bj = 0;
    for (int i = 0; i < n; ++i)
      for (int jj = 0; jj < n; ++jj)
        if (!used_r[static_cast<std::size_t>(i)] && !used_h[static_cast<std::size_t>(jj)] && std::abs(reference[i] - helix[jj]) < d)
          d = std::abs(reference[i] - helix[jj]), bi = i, bj = jj;
    used_r[static_cast<std::size_t>(bi)] = used_h[static_cast<std::size_t>(bj)] = true;
    best[static_cast<std::size_t>(bi)] = bj;
  }
  return best;
}

std::vector<Substitution> closest_substitutions(const MatX& A_helix, const MatX& A_reference,
                                                std::complex<double> helix, std::complex<double> reference,
                                                int count, const std::vector<std::string>& states) {
  std::vector<Substitution> all;
  const Eigen::Index n = A_helix.rows();
  if (A_reference.rows() != n || A_reference.cols() != n || static_cast<Eigen::Index>(states.size()) != n) return all;
  for (Eigen::Index r = 0; r < n; ++r) {
    for (Eigen::Index c = 0; c < n; ++c) {
      if (A_helix(r, c) == A_reference(r, c)) continue;
      MatX A = A_helix;
      A(r, c) = A_reference(r, c);
      const Eigen::VectorXcd e = Eigen::EigenSolver<MatX>(A, false).eigenvalues();
      Eigen::Index k = 0;
      for (Eigen::Index i = 1; i < e.size(); ++i) {
        if (std::abs(e[i] - helix) < std::abs(e[k] - helix)) k = i;
      }
      Substitution s;
      s.derivative = derivative_name(states[static_cast<std::size_t>(r)], states[static_cast<std::size_t>(c)], false);
      s.helix = e[k].imag() < 0.0 ? std::conj(e[k]) : e[k];
      s.distance = std::abs(s.helix - reference);
      all.push_back(s);
    }
  }
  std::stable_sort(all.begin(), all.end(), [](const Substitution& a, const Substitution& b) { return a.distance < b.distance; });
  if (static_cast<int>(all.size()) > count) all.resize(static_cast<std::size_t>(std::max(count, 0)));
  return all;
}

std::string mode_name(std::complex<double> lambda, const Eigen::VectorXcd& vector,
                      const std::vector<std::string>& states, double airspeed_mps) {
  // Participation per state: |component|, velocities divided by max(V, 10 m/s) to compare with the angles
  // and rates. The longitudinal and lateral shares and the largest state name the mode; slow oscillations
  // are the phugoid (hover: the hover oscillation) whatever their coupling.
  const double v_scale = std::max(airspeed_mps, 10.0);
  double lon = 0.0, lat = 0.0, best = -1.0;
  std::string dominant;
  for (std::size_t i = 0; i < states.size(); ++i) {
    const std::string& s = states[i];
    const double a = std::abs(vector[static_cast<Eigen::Index>(i)]) / (s == "u" || s == "v" || s == "w" ? v_scale : 1.0);
    (s == "u" || s == "w" || s == "q" || s == "theta" ? lon : lat) += a;
    if (a > best) best = a, dominant = s;
  }
  const bool hover = airspeed_mps < 5.0, lateral = lat > lon;
  const double size = std::abs(lambda);
  if (lambda.imag() > 1e-9) {
    if (size < 0.35 || (hover && size < 0.7)) return hover ? "hover oscillation" : "phugoid";
    if (lateral) return hover ? "lateral oscillation" : "Dutch roll";
    return hover ? "longitudinal oscillation" : "pitch oscillation";
  }
  if (dominant == "w") return "heave subsidence";
  if (dominant == "q") return "pitch subsidence";
  if (dominant == "p" || (lateral && size > 0.8)) return "roll subsidence";
  if (dominant == "u") return "speed subsidence";
  if (lateral) return hover ? "yaw subsidence" : "spiral";
  return "longitudinal subsidence";
}

}  // namespace helix::analysis
