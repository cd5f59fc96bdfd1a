// Central-difference linearization with quasi-steady (re-trimmed) or full-order rotors, paper §IV.B.
#include "helix/analysis/linearize.hpp"

#include "helix/analysis/state_names.hpp"
#include "helix/model/rigid_body.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cstdio>
#include <numbers>
#include <optional>
#include <cmath>
#include <stdexcept>
#include <string>

namespace helix::analysis {
namespace {

using model::StateLayout;
using model::StateVector;

constexpr int kBodyStates = 9;
const char* const kBodyNames[kBodyStates] = {"u", "w", "q", "theta", "v", "p", "phi", "r", "psi"};
const char* const kBodyUnits[kBodyStates] = {"m/s", "m/s", "rad/s", "rad", "m/s", "rad/s", "rad", "rad/s", "rad"};

// Central-difference steps. Velocities 0.01 m/s, rates 1e-3 rad/s, angles 1e-3 rad: the truncation error
// ~(h/scale)^2 with nonlinearity scales ~10 m/s, 1 rad/s, 1 rad is ~1e-6 relative, and the re-trim noise
// (~1e-10 relative) divided by h stays below 1e-6 of the smallest derivatives of interest. Controls: 1e-3 of
// their range. Full-order rotor states: 1e-4 rad of flap, 1e-4 Omega rad/s of flap rate, 1e-5 of inflow.
constexpr double kVelocityStep = 0.01;
constexpr double kRateStep = 1e-3;
constexpr double kAngleStep = 1e-3;
constexpr double kControlStepFraction = 1e-3;

// Body part of the linear state from the full state: (u w q theta v p phi r psi).
Eigen::Matrix<double, kBodyStates, 1> body_of(const StateVector& x) {
  const Eigen::Vector4d q = x.segment<4>(StateLayout::kQuaternion);
  const Eigen::Quaterniond Q(q[0], q[1], q[2], q[3]);
  const Eigen::Matrix3d R = Q.normalized().toRotationMatrix();
  const double theta = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  const double phi = std::atan2(R(2, 1), R(2, 2));
  const double psi = std::atan2(R(1, 0), R(0, 0));
  Eigen::Matrix<double, kBodyStates, 1> y;
  y << x[7], x[9], x[11], theta, x[8], x[10], phi, x[12], psi;
  return y;
}

void apply_body(const Eigen::Matrix<double, kBodyStates, 1>& y, StateVector& x) {
  x[7] = y[0], x[9] = y[1], x[11] = y[2], x[8] = y[4], x[10] = y[5], x[12] = y[7];
  x.segment<4>(StateLayout::kQuaternion) = quaternion_from_euler(y[6], y[3], y[8]);
}

// Linear-state derivative: body accelerations from f, Euler rates from the kinematics (Padfield 3.44).
Eigen::Matrix<double, kBodyStates, 1> body_rates_of(const Eigen::Matrix<double, kBodyStates, 1>& y,
                                                    const StateVector& xdot) {
  const Eigen::Vector3d e = euler_rates(y[6], y[3], Eigen::Vector3d(y[5], y[2], y[7]));
  Eigen::Matrix<double, kBodyStates, 1> d;
  d << xdot[7], xdot[9], xdot[11], e[1], xdot[8], xdot[10], e[0], xdot[12], e[2];
  return d;
}

// Indices and step sizes of the states beyond the body's kept by the full-order model: rotors, inflow, drive
// train, and about a ground trim the CG height and the contacts' friction states.
struct RotorStates {
  std::vector<int> index;
  std::vector<double> step;
  std::vector<std::string> names;
  std::vector<std::string> units;
};

RotorStates rotor_states(const model::Model& m, bool on_ground) {
  RotorStates rs;
  const std::vector<StateEntry> entries = state_entries(m);
  auto add = [&](int index, double step) {
    rs.index.push_back(index);
    rs.step.push_back(step);
    rs.names.push_back(entries[static_cast<size_t>(index)].name);
    rs.units.push_back(entries[static_cast<size_t>(index)].unit);
  };
  for (int k = 0; k < m.layout.rotor_count; ++k) {
    const auto& sl = m.layout.rotors[static_cast<size_t>(k)];
    const auto& rp = m.params.rotors[static_cast<size_t>(k)];
    // Flap angles and rates (individual blades: each blade's, in the rotating frame; not the azimuth Psi,
    // which is the time of the periodic system, see linearize_periodic).
    const int angles = sl.blades > 0 ? sl.blades : 3;
    for (int i = 0; i < 2 * angles; ++i)
      add(sl.flap + i, i < angles ? 1e-4 : 1e-4 * std::max(1.0, rp.nominal_speed_rad_s));
    for (int i = 0; i < sl.inflow_count; ++i) add(sl.inflow + i, 1e-5);
  }
  for (int k = 0; k < m.layout.tail_rotor_count; ++k) add(m.layout.tail_inflow[static_cast<size_t>(k)], 1e-5);
  // Drive train: rotor speed (1e-4 of nominal), engine torques and the governor's integral (1e-4 of the
  // torque of the rated power at nominal speed).
  const model::StateLayout& L = m.layout;
  if (L.rotor_speed >= 0) {
    const double omega = m.drive_train.reference_speed_rad_s;
    double rated = 0.0;
    for (const model::EngineParams& e : m.params.engines) rated += e.max_power_W / omega;
    add(L.rotor_speed, 1e-4 * omega);
    for (int k = 0; k < L.engine_count; ++k) add(L.engine_torque[static_cast<size_t>(k)], 1e-4 * rated);
    add(L.governor, 1e-4 * rated);
  }
  // On the ground (a ground trim): the CG's height (the struts' springs) and the friction states (0.1 mm).
  if (on_ground && L.contact_count > 0) {
    add(StateLayout::kPosition + 2, 1e-4);
    for (int k = 0; k < L.contact_count; ++k)
      for (int j = 0; j < model::kContactStates; ++j) add(L.contact[static_cast<size_t>(k)] + j, 1e-4);
  }
  return rs;
}

double range_width(const model::Range& r) { return r.max > r.min ? r.max - r.min : 1.0; }

}  // namespace

namespace {

double& pilot_at(model::PilotControls& p, int i) {
  return i == 0 ? p.collective : i == 1 ? p.lateral_cyclic : i == 2 ? p.longitudinal_cyclic : p.pedal;
}

const model::Range& range_at(const model::ControlRanges& r, int i) {
  return i == 0 ? r.collective : i == 1 ? r.lateral_cyclic : i == 2 ? r.longitudinal_cyclic : r.pedal;
}

// The CG's specific force at a trim, body axes: omega x v - g (its body acceleration v_dot is zero).
model::Vec3 trim_specific_force(const StateVector& x) {
  const model::Mat3 R_EB = model::rotation_from_quaternion(x.segment<4>(StateLayout::kQuaternion));
  const model::Vec3 v = x.segment<3>(StateLayout::kVelocity), w = x.segment<3>(StateLayout::kRates);
  return w.cross(v) - model::gravity_B(R_EB);
}

// Linear-state derivative g(y, pilot) of the perturbed state: rotors re-trimmed (quasi-steady, with the
// trim's eq. (22) evaluation) or taken from y (full order, full coupling). Without the coupling the rotor
// equations see the trim's specific force at every perturbation (model::EvalOptions::cg_specific_force_B):
// the linear model's body acceleration cancels what a steady state's omega x v - g would add.
class Evaluator {
 public:
  // coupling: the rotor-body acceleration coupling of the evaluations (default: with the full-order rotor).
  Evaluator(const model::Model& m, const DerivativeFunction& f, const TrimResult& t, const LinearizeOptions& o,
            std::optional<bool> coupling = std::nullopt)
      : m_(m), f_(f), t_(t), o_(o), rotor_(rotor_states(m, t.on_ground)) {
    eval_.rotor_body_acceleration_coupling = coupling.value_or(o.full_order);
    eval_.ground_contact = t.on_ground;  // about a trim in the air: free flight
    if (!eval_.rotor_body_acceleration_coupling) eval_.cg_specific_force_B = trim_specific_force(t.x);
  }
  int size() const { return kBodyStates + (o_.full_order ? static_cast<int>(rotor_.index.size()) : 0); }
  const RotorStates& rotor() const { return rotor_; }

  VecX y0() const {
    VecX y(size());
    y.head<kBodyStates>() = body_of(t_.x);
    for (int i = kBodyStates; i < size(); ++i) y[i] = t_.x[rotor_.index[static_cast<size_t>(i - kBodyStates)]];
    return y;
  }

  VecX operator()(const VecX& y, const model::PilotControls& pilot) {
    StateVector x = t_.x;
    apply_body(y.head<kBodyStates>(), x);
    model::Inputs u = t_.u;
    u.pilot = pilot;
    for (int i = kBodyStates; i < size(); ++i) x[rotor_.index[static_cast<size_t>(i - kBodyStates)]] = y[i];
    if (!o_.full_order) {  // paper Fig. 5
      const model::Vec3* held = eval_.cg_specific_force_B ? &*eval_.cg_specific_force_B : nullptr;
      trim_rotor_states(m_, f_, x, u, o_.rotor, &cache_, held);
    }
    const StateVector xd = f_(x, u, eval_, nullptr);
    VecX d(size());
    d.head<kBodyStates>() = body_rates_of(y.head<kBodyStates>(), xd);
    for (int i = kBodyStates; i < size(); ++i) d[i] = xd[rotor_.index[static_cast<size_t>(i - kBodyStates)]];
    return d;
  }

 private:
  const model::Model& m_;
  const DerivativeFunction& f_;
  const TrimResult& t_;
  const LinearizeOptions& o_;
  RotorStates rotor_;
  model::EvalOptions eval_;
  RotorTrimCache cache_;
};

double state_step(const Evaluator& e, int i) {
  static constexpr double kBody[kBodyStates] = {kVelocityStep, kVelocityStep, kRateStep, kAngleStep, kVelocityStep,
                                                kRateStep,     kAngleStep,    kRateStep, kAngleStep};
  return i < kBodyStates ? kBody[i] : e.rotor().step[static_cast<size_t>(i - kBodyStates)];
}

// Blade-control map (theta_0, theta_1s, theta_1c, theta_0T) = G pilot + b of a main + tail rotor aircraft,
// from the mixing of eq. (1)-(2); G empty when the configuration does not have exactly that shape.
struct BladeMixing {
  MatX G;
  VecX b;
};
BladeMixing blade_mixing(const model::Params& p) {
  if (p.rotors.size() != 1 || p.tail_rotors.size() != 1) return {};
  BladeMixing mix{MatX(4, 4), VecX(4)};
  const auto& main = p.rotors[0].mixing;  // rows theta_0, theta_1c, theta_1s
  const auto& tail = p.tail_rotors[0].mixing;
  const int rows[3] = {0, 2, 1};
  for (int i = 0; i < 3; ++i) mix.G.row(i) = main.gain_rad.row(rows[i]), mix.b[i] = main.bias_rad[rows[i]];
  mix.G.row(3) = tail.gain_rad.row(0);
  mix.b[3] = tail.bias_rad[0];
  return mix;
}

// Named entries of A (stability derivatives) and B (control derivatives).
std::vector<std::pair<std::string, double>> name_derivatives(const LinearModel& lm) {
  const int rows[6] = {0, 1, 2, 4, 5, 7};
  const char* force[6] = {"X", "Z", "M", "Y", "L", "N"};
  const char* var[6] = {"u", "w", "q", "v", "p", "r"};
  std::vector<std::pair<std::string, double>> d;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) d.emplace_back(std::string(force[i]) + var[j], lm.A(rows[i], rows[j]));
  for (int i = 0; i < 6; ++i)
    for (size_t j = 0; j < lm.inputs.size(); ++j)
      d.emplace_back(std::string(force[i]) + "_" + lm.inputs[j], lm.B(rows[i], static_cast<Eigen::Index>(j)));
  return d;
}

}  // namespace

// Eigenvalues, largest real part first. Eigen's real Schur iteration can stop without converging (its
// default is 40 sweeps per row; it then leaves the output undefined): retry with 10x the sweeps, then with
// the complex Schur form, and throw rather than return unconverged values.
Eigen::VectorXcd sorted_eigenvalues(const MatX& A) {
  if (A.size() == 0) return {};
  Eigen::VectorXcd ev;
  Eigen::EigenSolver<MatX> es;
  es.compute(A, false);
  if (es.info() != Eigen::Success) {
    es.setMaxIterations(400 * A.rows());
    es.compute(A, false);
  }
  if (es.info() == Eigen::Success) {
    ev = es.eigenvalues();
  } else {
    Eigen::ComplexEigenSolver<Eigen::MatrixXcd> ces;
    ces.setMaxIterations(400 * A.rows());
    ces.compute(A.cast<std::complex<double>>(), false);
    if (ces.info() != Eigen::Success) {
      throw std::runtime_error("eigenvalues of the " + std::to_string(A.rows()) + "x" + std::to_string(A.cols()) +
                               " A matrix did not converge (real and complex Schur iterations)");
    }
    ev = ces.eigenvalues();
  }
  std::sort(ev.data(), ev.data() + ev.size(), [](const std::complex<double>& a, const std::complex<double>& b) {
    return a.real() != b.real() ? a.real() > b.real() : a.imag() > b.imag();
  });
  return ev;
}

MatX longitudinal_block(const MatX& A) { return A.block(0, 0, 4, 4); }
MatX lateral_block(const MatX& A) { return A.block(4, 4, 4, 4); }

namespace {

// The full- or reduced-order A and B (over the pilot controls) by central differences about the state of t.
struct Differences {
  MatX A;
  MatX B_pilot;
  VecX y0;
  std::vector<std::string> states, units;
  std::vector<double> scale;
};

Differences central_differences(const model::Model& m, const DerivativeFunction& f, const TrimResult& t,
                                const LinearizeOptions& o, std::optional<bool> coupling = std::nullopt) {
  Evaluator g(m, f, t, o, coupling);
  Differences d;
  const int n = g.size();
  for (int i = 0; i < kBodyStates; ++i) d.states.emplace_back(kBodyNames[i]), d.units.emplace_back(kBodyUnits[i]);
  if (o.full_order) {
    d.states.insert(d.states.end(), g.rotor().names.begin(), g.rotor().names.end());
    d.units.insert(d.units.end(), g.rotor().units.begin(), g.rotor().units.end());
  }
  for (int j = 0; j < n; ++j) d.scale.push_back(state_step(g, j));
  d.y0 = g.y0();
  // A: central differences over the states.
  d.A.resize(n, n);
  for (int j = 0; j < n; ++j) {
    const double h = state_step(g, j);
    VecX yp = d.y0, ym = d.y0;
    yp[j] += h;
    ym[j] -= h;
    d.A.col(j) = (g(yp, t.u.pilot) - g(ym, t.u.pilot)) / (2 * h);
  }
  d.B_pilot.resize(n, 4);
  for (int c = 0; c < 4; ++c) {
    const double h = kControlStepFraction * range_width(range_at(m.params.controls, c));
    model::PilotControls pp = t.u.pilot, pm = t.u.pilot;
    pilot_at(pp, c) += h;
    pilot_at(pm, c) -= h;
    d.B_pilot.col(c) = (g(d.y0, pp) - g(d.y0, pm)) / (2 * h);
  }
  return d;
}

// B over the pilot controls mapped (for main + tail rotor) to the blade controls, B_blade G = B_pilot; the
// eigenvalues and the named derivatives.
void finish(const model::Model& m, const TrimResult& t, const LinearizeOptions& o, const MatX& B_pilot, LinearModel& lm) {
  const BladeMixing mix = blade_mixing(m.params);
  const MatX& G = mix.G;
  const bool blade = !o.pilot_inputs && G.size() && Eigen::FullPivLU<MatX>(G).rank() == 4;
  const Eigen::Vector4d pilot0(t.u.pilot.collective, t.u.pilot.lateral_cyclic, t.u.pilot.longitudinal_cyclic,
                               t.u.pilot.pedal);
  if (blade) {
    lm.B = B_pilot * G.inverse();
    lm.G = G;
    lm.u0 = G * pilot0 + mix.b;
    lm.inputs = {"theta_0", "theta_1s", "theta_1c", "theta_0T"};
    lm.input_units.assign(4, "rad");
  } else {
    lm.B = B_pilot;
    lm.G = MatX::Identity(4, 4);
    lm.u0 = pilot0;
    lm.inputs = {"collective", "lateral_cyclic", "longitudinal_cyclic", "pedal"};
    lm.input_units.assign(4, "pilot");
    if (!o.pilot_inputs)
      lm.note = "blade-control inputs need one main rotor and one tail rotor with invertible mixing; "
                "inputs are the pilot controls";
  }
  lm.eigenvalues = sorted_eigenvalues(lm.A);
  lm.derivatives = name_derivatives(lm);
}

// Multiblade coordinates of an N-bladed rotor (Johnson, "Helicopter Theory" §8.4; Bir, "Multiblade coordinate
// transformation and its application to wind turbine analysis", AIAA 2008-1300): beta_k = beta_0 +
// sum_n (beta_nc cos n psi_k + beta_ns sin n psi_k) + beta_d (-1)^k, psi_k = Psi + 2 pi k / N, n = 1 .. (N-1)/2,
// beta_d for even N. L(Psi) maps the coordinates to the blades (N x N); its first and second derivatives in Psi.
struct MbcBasis {
  MatX L, dL, ddL;
  std::vector<std::string> names;
};

MbcBasis mbc_basis(int n, double psi) {
  MbcBasis b{MatX::Zero(n, n), MatX::Zero(n, n), MatX::Zero(n, n), {"beta_0"}};
  for (int h = 1; 2 * h < n; ++h) {
    b.names.push_back("beta_" + std::to_string(h) + "c");
    b.names.push_back("beta_" + std::to_string(h) + "s");
  }
  if (n % 2 == 0 && n > 1) b.names.push_back("beta_d");
  for (int k = 0; k < n; ++k) {
    const double a = psi + 2.0 * std::numbers::pi * k / n;
    int col = 0;
    b.L(k, col++) = 1.0;
    for (int h = 1; 2 * h < n; ++h) {
      const double c = std::cos(h * a), s = std::sin(h * a);
      b.L(k, col) = c, b.dL(k, col) = -h * s, b.ddL(k, col) = -h * h * c, ++col;
      b.L(k, col) = s, b.dL(k, col) = h * c, b.ddL(k, col) = -h * h * s, ++col;
    }
    if (n % 2 == 0 && n > 1) b.L(k, col) = (k % 2 == 0) ? 1.0 : -1.0;
  }
  return b;
}

// The azimuth states of the periodic trim at which linearize_periodic samples A(Psi): M equally spaced (M the
// smallest divisor of the samples per revolution that is at least 4 N_max, so that harmonics up to 2N of
// A(Psi) average out).
std::vector<int> sample_indices(const model::Model& m, const PeriodicTrim& p) {
  int max_blades = 1;
  for (int i = 0; i < m.layout.rotor_count; ++i) max_blades = std::max(max_blades, m.layout.rotors[static_cast<size_t>(i)].blades);
  const int n = static_cast<int>(p.revolution.size());
  int count = n;
  for (int c = 4 * max_blades; c <= n; ++c)
    if (n % c == 0) {
      count = c;
      break;
    }
  std::vector<int> idx;
  for (int j = 0; j < count; ++j) idx.push_back(j * (n / count));
  return idx;
}

}  // namespace

std::vector<LinearModel> linearize_azimuths(const model::Model& m, const TrimResult& t, const LinearizeOptions& o,
                                            const DerivativeFunction* f_in) {
  if (!t.periodic || t.periodic->revolution.empty())
    throw std::invalid_argument("linearize_azimuths needs a periodic trim (a configuration with individual blades)");
  const DerivativeFunction f = f_in ? *f_in : model_derivatives(m, o.rotor.env);
  LinearizeOptions full = o;
  full.full_order = true;
  std::vector<LinearModel> out;
  for (int j : sample_indices(m, *t.periodic)) {
    TrimResult tj = t;
    tj.x = t.periodic->revolution[static_cast<size_t>(j)];
    tj.periodic.reset();
    const Differences d = central_differences(m, f, tj, full);
    LinearModel lm;
    lm.states = d.states, lm.state_units = d.units, lm.state_scale = d.scale, lm.x0 = d.y0, lm.A = d.A;
    finish(m, tj, o, d.B_pilot, lm);
    out.push_back(std::move(lm));
  }
  return out;
}

namespace {

// Mean-over-a-revolution (time-invariant) linear model of a periodic trim: A(Psi), B(Psi) at M azimuths in
// individual blade coordinates z, transformed to multiblade coordinates w (z = T(Psi) w with
// T = [L 0; Omega L' L] for the angles and rates; w_dot = T^-1 (A T - T_dot) w + T^-1 B u, T_dot = Omega dT/dPsi
// = [Omega L' 0; Omega^2 L'' Omega L']), then averaged over the M azimuths (Johnson §8.4; Bir 2008). The
// reduced-order model residualizes every state beyond the body's (w_r = -A_rr^-1 (A_rb w_b + B_r u)) of the
// model evaluated without the rotor-body acceleration coupling (paper eq. 22): to first order the
// multiblade linear model's re-trimmed (quasi-steady) rotor, whose re-trim uses that evaluation.
LinearModel linearize_periodic(const model::Model& m, const TrimResult& t, const LinearizeOptions& o,
                               const DerivativeFunction* f) {
  const std::vector<int> idx = sample_indices(m, *t.periodic);
  LinearizeOptions full = o;
  full.full_order = true;
  const DerivativeFunction fd = f ? *f : model_derivatives(m, o.rotor.env);
  MatX A_mean, B_mean;
  VecX x_mean;
  std::vector<std::string> names, units;
  std::vector<double> scale;
  for (int j : idx) {
    TrimResult tj = t;
    tj.x = t.periodic->revolution[static_cast<size_t>(j)];
    tj.periodic.reset();
    const Differences d = central_differences(m, fd, tj, full, o.full_order);
    const Eigen::Index n = d.A.rows();
    MatX T = MatX::Identity(n, n), Tdot = MatX::Zero(n, n);
    if (names.empty()) names = d.states, units = d.units, scale = d.scale;
    // Each individual rotor's flap block: its first blade angle's position in the linear state.
    Eigen::Index pos = kBodyStates;
    for (int i = 0; i < m.layout.rotor_count; ++i) {
      const auto& sl = m.layout.rotors[static_cast<size_t>(i)];
      const int nb = sl.blades;
      if (nb > 0) {
        const double psi = tj.x[sl.flap + 2 * nb];
        const double omega = m.params.rotors[static_cast<size_t>(i)].nominal_speed_rad_s;
        const MbcBasis b = mbc_basis(nb, psi);
        T.block(pos, pos, nb, nb) = b.L;
        T.block(pos + nb, pos, nb, nb) = omega * b.dL;
        T.block(pos + nb, pos + nb, nb, nb) = b.L;
        Tdot.block(pos, pos, nb, nb) = omega * b.dL;
        Tdot.block(pos + nb, pos, nb, nb) = omega * omega * b.ddL;
        Tdot.block(pos + nb, pos + nb, nb, nb) = omega * b.dL;
        if (j == idx.front()) {
          const std::string suffix = "[" + m.params.rotors[static_cast<size_t>(i)].name + "]";
          for (int c = 0; c < nb; ++c) {
            names[static_cast<size_t>(pos + c)] = b.names[static_cast<size_t>(c)] + suffix;
            names[static_cast<size_t>(pos + nb + c)] = b.names[static_cast<size_t>(c)] + "_dot" + suffix;
          }
        }
        pos += 2 * nb;
      } else {
        pos += 6;
      }
      pos += sl.inflow_count;
    }
    const Eigen::PartialPivLU<MatX> Tlu(T);
    const MatX A = Tlu.solve(d.A * T - Tdot);
    const MatX B = Tlu.solve(d.B_pilot);
    const VecX x0 = Tlu.solve(d.y0);
    const double w = 1.0 / static_cast<double>(idx.size());
    if (A_mean.size() == 0) A_mean = MatX::Zero(n, n), B_mean = MatX::Zero(n, 4), x_mean = VecX::Zero(n);
    A_mean += w * A, B_mean += w * B, x_mean += w * x0;
  }
  LinearModel lm;
  char note[200];
  std::snprintf(note, sizeof note, "individual blades: mean over %d rotor azimuths of the multiblade-coordinate "
                "transform of A(Psi), B(Psi)%s", static_cast<int>(idx.size()),
                o.full_order ? "" : ", rotor, inflow and drive-train states residualized (quasi-static)");
  if (o.full_order) {
    lm.states = names, lm.state_units = units, lm.state_scale = scale;
    lm.A = A_mean, lm.x0 = x_mean;
    finish(m, t, o, B_mean, lm);
  } else {
    const Eigen::Index nb = kBodyStates, nr = A_mean.rows() - kBodyStates;
    const MatX Arr = A_mean.bottomRightCorner(nr, nr);
    const Eigen::FullPivLU<MatX> lu(Arr);
    if (!lu.isInvertible()) throw std::runtime_error("linearize: the rotor block of the periodic linear model is singular");
    const MatX X = lu.solve(A_mean.bottomLeftCorner(nr, nb));
    const MatX Y = lu.solve(B_mean.bottomRows(nr));
    lm.A = A_mean.topLeftCorner(nb, nb) - A_mean.topRightCorner(nb, nr) * X;
    const MatX B = B_mean.topRows(nb) - A_mean.topRightCorner(nb, nr) * Y;
    lm.states.assign(names.begin(), names.begin() + nb);
    lm.state_units.assign(units.begin(), units.begin() + nb);
    lm.state_scale.assign(scale.begin(), scale.begin() + nb);
    lm.x0 = x_mean.head(nb);
    finish(m, t, o, B, lm);
  }
  lm.note = note + (lm.note.empty() ? std::string() : "; " + lm.note);
  return lm;
}

}  // namespace

LinearModel linearize(const model::Model& m, const TrimResult& t, const LinearizeOptions& o,
                      const DerivativeFunction* f_in) {
  if (has_individual_blades(m)) {
    if (!t.periodic || t.periodic->revolution.empty())
      throw std::invalid_argument("linearize: a configuration with individual blades needs its periodic trim");
    return linearize_periodic(m, t, o, f_in);
  }
  const DerivativeFunction f = f_in ? *f_in : model_derivatives(m, o.rotor.env);
  const Differences d = central_differences(m, f, t, o);
  LinearModel lm;
  lm.states = d.states, lm.state_units = d.units, lm.state_scale = d.scale, lm.x0 = d.y0, lm.A = d.A;
  finish(m, t, o, d.B_pilot, lm);
  return lm;
}

}  // namespace helix::analysis
