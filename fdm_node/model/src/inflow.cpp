// Induced inflow models (conventions in inflow.hpp).
//  - Pitt & Peters, "Theoretical prediction of dynamic-inflow derivatives", Vertica 5(1), 1981, and Peters &
//    HaQuang, "Dynamic inflow for practical applications", JAHS 33(4), 1988: M x_dot/Omega + V L^-1 x = tau,
//    M = diag(8/(3 pi), 16/(45 pi), 16/(45 pi)), L from the wake skew X = tan(chi/2) (their eq. for [L]).
//  - Peters & He, "Correlation of measured induced velocities with a finite-state wake model", JAHS 36(3),
//    1991, and "Finite state induced flow models II: three-dimensional rotor disk", J. Aircraft 32(2), 1995:
//    K alpha_dot/Omega + V L^-1 alpha = tau/2 with the shape functions phi_n^m, K_n^m = (2/pi) H_n^m and the
//    Gamma_jn^rm coefficients of L (formulas below).
// Mass-flow parameters (Peters & HaQuang 1988): V_T = sqrt(mu^2 + lambda^2) for the mean (momentum) state,
// V_m = (mu^2 + lambda (lambda + lambda_m)) / V_T for all others; lambda = lambda_m - mu_z the total inflow.
#include "helix/model/inflow.hpp"

#include "dense_solve.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace helix::model {

namespace {

constexpr double kPi = std::numbers::pi;
// Keeps V_T > 0 at zero thrust in still air; relative effect (1e-9 / lambda)^2 ~ 1e-15 in any real state.
constexpr double kMassFlowFloor = 1e-9;
// Wake skew limited to 90 deg (edgewise flow): beyond it, X > 1 makes 2(1 - X^2) < 0 and L indefinite.
constexpr double kMaxSkew_rad = 0.5 * kPi;

struct Mode {
  int m = 0;          // harmonic
  int n = 1;          // radial index
  bool sine = false;  // sin(m psi) state
};

// Peters-He modes in the documented state order (inflow.hpp); at most kMaxInflowStates.
int peters_he_modes(const InflowParams& p, std::array<Mode, kMaxInflowStates>& modes) {
  int count = 0;
  for (int m = 0; m <= p.max_harmonic; ++m) {
    for (int sine = 0; sine <= (m > 0 ? 1 : 0); ++sine) {
      for (int n = m + 1; n <= p.max_radial_order && count < kMaxInflowStates; n += 2) {
        modes[count++] = Mode{m, n, sine == 1};
      }
    }
  }
  return count;
}

double ipow(double x, int k) {
  double v = 1.0;
  for (int i = 0; i < k; ++i) v *= x;
  return v;
}

// k!! with (-1)!! = 0!! = 1.
double double_factorial(int k) {
  double f = 1.0;
  for (int i = k; i > 1; i -= 2) f *= i;
  return f;
}

// H_n^m = (n+m-1)!! (n-m-1)!! / ((n+m)!! (n-m)!!)  (Peters & He 1991, normalization of the shape functions).
double H(int m, int n) {
  return double_factorial(n + m - 1) * double_factorial(n - m - 1) /
         (double_factorial(n + m) * double_factorial(n - m));
}

// Radial shape function phi_n^m(r) = sqrt((2n+1) H_n^m) sum_{q=m,m+2..n-1} r^q (-1)^((q-m)/2) (n+q)!! /
// ((q-m)!! (q+m)!! (n-q-1)!!)  (Peters & He 1991, shape functions). The coefficients follow from the first by the ratio
// c_(q+2) / c_q = -(n+q+2)(n-q-1) / ((q-m+2)(q+m+2)). With integral = true it returns instead
// int_0^1 phi r dr (each r^q replaced by 1/(q+2)).
double phi_radial(int m, int n, double r, bool integral = false) {
  double c = double_factorial(n + m) / (double_factorial(2 * m) * double_factorial(n - m - 1));
  double rq = integral ? 1.0 : ipow(r, m);
  const double r2 = r * r;
  double sum = 0.0;
  for (int q = m; q <= n - 1; q += 2) {
    sum += c * (integral ? 1.0 / (q + 2) : rq);
    c *= -static_cast<double>((n + q + 2) * (n - q - 1)) / static_cast<double>((q - m + 2) * (q + m + 2));
    rq *= r2;
  }
  return std::sqrt((2.0 * n + 1.0) * H(m, n)) * sum;
}

// Gamma_jn^rm: row (r, j), column (m, n)  (Peters & He 1995, L-matrix elements; cross-checked against two public implementations and by the hand-evaluated gains in tests/model_core/test_inflow.cpp), given
// sqrt(H_n^m) of the column (sh_col) and sqrt(H_j^r) of the row (sh_row).
double gamma_coefficient(int r, int j, int m, int n, double sh_row, double sh_col) {
  if ((r + m) % 2 != 0 && std::abs(n - j) != 1) return 0.0;
  const double hh = sh_row * sh_col;
  if ((r + m) % 2 == 0) {
    const double sign = ((n + j - 2 * r) / 2) % 2 == 0 ? 1.0 : -1.0;
    const double d = n - j;
    return sign * 2.0 * std::sqrt((2.0 * n + 1.0) * (2.0 * j + 1.0)) /
           (hh * (n + j) * (n + j + 2) * (d * d - 1.0));
  }
  const double sgn = r > m ? 1.0 : -1.0;
  return 0.5 * kPi * sgn / (hh * std::sqrt((2.0 * n + 1.0) * (2.0 * j + 1.0)));
}

// Structure of element L_(row, col) of the Peters-He L matrix in the wind frame (1995 paper):
// cos block L^0m = X^m Gamma, L^rm = [X^|m-r| + (-1)^min(r,m) X^(m+r)] Gamma; sin block with "-".
// Sets L = Gamma (X^pow_a + sign_b X^pow_b).
void peters_he_L_structure(const Mode& row, const Mode& col, double sh_row, double sh_col, double& gamma,
                           int& pow_a, int& pow_b, double& sign_b) {
  gamma = gamma_coefficient(row.m, row.n, col.m, col.n, sh_row, sh_col);
  pow_a = row.m == 0 ? col.m : std::abs(col.m - row.m);
  pow_b = col.m + row.m;
  const double s = std::min(row.m, col.m) % 2 == 0 ? 1.0 : -1.0;
  sign_b = row.m == 0 ? 0.0 : (row.sine ? -s : s);
}

// Wake geometry and mass flow of one evaluation.
struct Flow {
  double V_T = 0.0;       // mean-state mass flow
  double V_m = 0.0;       // mass flow of all other states
  double X = 0.0;         // tan(chi / 2)
  double cos_beta = 1.0;  // direction beta of the in-plane hub velocity from x_H towards y_H
  double sin_beta = 0.0;
};

// Flow parameters from the mean induced inflow lambda_m (Peters & HaQuang 1988). Wake skew
// chi = atan2(mu, lambda) in [0, pi], limited to kMaxSkew_rad = pi/2; without trigonometric calls:
// X = tan(chi/2) = sin chi / (1 + cos chi) = mu / (sqrt(mu^2 + lambda^2) + lambda) for lambda >= 0
// (chi <= pi/2), and tan(pi/4) = 1 for lambda < 0; beta = atan2(mu_y, mu_x) as its cosine and sine.
Flow flow_parameters(double lambda_m, const InflowKinematics& k) {
  static_assert(kMaxSkew_rad == 0.5 * kPi, "the closed form of X below assumes the pi/2 skew limit");
  Flow f;
  const double mu = std::sqrt(k.mu_x * k.mu_x + k.mu_y * k.mu_y);
  const double lambda = lambda_m - k.mu_z;
  f.V_T = std::sqrt(mu * mu + lambda * lambda + kMassFlowFloor * kMassFlowFloor);
  f.V_m = (mu * mu + lambda * (lambda + lambda_m)) / f.V_T;
  const double r = std::sqrt(mu * mu + lambda * lambda);
  f.X = lambda < 0.0 ? 1.0 : (r + lambda > 0.0 ? mu / (r + lambda) : 0.0);
  if (mu > 0.0) {
    f.cos_beta = k.mu_x / mu;
    f.sin_beta = k.mu_y / mu;
  }
  return f;
}

// Rotates one (cos, sin) coefficient pair of harmonic m from hub to wind axes (psi' = psi + beta), or back;
// (cos_mb, sin_mb) = (cos m beta, sin m beta).
void rotate_pair(double& c, double& s, double cos_mb, double sin_mb, bool to_wind) {
  const double sb = to_wind ? sin_mb : -sin_mb;
  const double c2 = c * cos_mb - s * sb;
  s = c * sb + s * cos_mb;
  c = c2;
}

void uniform_derivatives(const double* x, const double* tau, const InflowKinematics& kin, double omega,
                         double* x_dot) {
  // Dynamic momentum theory: (8/(3 pi)) lambda_0_dot / Omega + 2 V_T lambda_0 = C_T (Pitt-Peters row 1,
  // no skew coupling); steady state lambda_0 = C_T / (2 sqrt(mu^2 + lambda^2)) (Glauert).
  const Flow f = flow_parameters(x[0], kin);
  x_dot[0] = omega * (tau[0] - 2.0 * f.V_T * x[0]) / (8.0 / (3.0 * kPi));
}

void pitt_peters_derivatives(const double* x, const double* tau, const InflowKinematics& kin, double omega,
                             double* x_dot) {
  const Flow f = flow_parameters(x[0], kin);
  // States and forcing in wind axes (harmonic 1 rotated by beta).
  double xc = x[1], xs = x[2], tc = tau[1], ts = tau[2];
  rotate_pair(xc, xs, f.cos_beta, f.sin_beta, true);
  rotate_pair(tc, ts, f.cos_beta, f.sin_beta, true);
  // y = L^-1 x with L = [[1/2, -15pi/64 X, 0], [15pi/64 X, 2(1-X^2), 0], [0, 0, 2(1+X^2)]] in the order
  // (lambda_0, lambda_1c, lambda_1s) and forcing (C_T, C_1c, C_1s) = (C_T, -C_M, -C_L) of Peters & HaQuang.
  const double k = 15.0 * kPi / 64.0 * f.X;
  const double a = 0.5, b = -k, c = k, d = 2.0 * (1.0 - f.X * f.X);
  const double det = a * d - b * c;
  const double y0 = (d * x[0] - b * xc) / det;
  const double yc = (-c * x[0] + a * xc) / det;
  const double ys = xs / (2.0 * (1.0 + f.X * f.X));
  // M x_dot / Omega = tau - V y, M = diag(8/(3pi), 16/(45pi), 16/(45pi)), V = diag(V_T, V_m, V_m).
  const double m0 = 8.0 / (3.0 * kPi), m1 = 16.0 / (45.0 * kPi);
  double dc = omega * (tc - f.V_m * yc) / m1;
  double ds = omega * (ts - f.V_m * ys) / m1;
  rotate_pair(dc, ds, f.cos_beta, f.sin_beta, false);
  x_dot[0] = omega * (tau[0] - f.V_T * y0) / m0;
  x_dot[1] = dc;
  x_dot[2] = ds;
}

// Rotates every harmonic pair of a Peters-He vector (states or forcing) between hub and wind axes;
// cos_mb[m], sin_mb[m] = cos m beta, sin m beta.
void rotate_peters_he(const PetersHeTable& t, double* v, const double* cos_mb, const double* sin_mb, bool to_wind) {
  for (int i = 0; i < t.states; ++i) {
    const int j = t.sine_partner[i];
    if (j >= 0) rotate_pair(v[i], v[j], cos_mb[t.harmonic[i]], sin_mb[t.harmonic[i]], to_wind);
  }
}

// Overwrites y with L^-1 y for the Peters-He L matrix at skew parameter X (the cos and sin blocks do not
// couple: two smaller dense solves).
void solve_peters_he_L(const PetersHeTable& t, double X, double* y) {
  // Powers of X up to the largest exponent of the table (2 max_harmonic <= 2 kMaxInflowStates).
  std::array<double, 2 * kMaxInflowStates + 2> X_pow;
  X_pow[0] = 1.0;
  for (int k = 1; k <= t.max_power; ++k) X_pow[static_cast<std::size_t>(k)] = X_pow[static_cast<std::size_t>(k - 1)] * X;
  for (const PetersHeTable::Block& blk : t.blocks) {
    const int k = blk.size;
    if (k == 0) continue;
    // The block as a dense k x k matrix (row stride k; every entry written, so no initialisation).
    std::array<double, kMaxInflowStates * kMaxInflowStates> L;
    std::array<double, kMaxInflowStates> b;
    for (int a = 0; a < k; ++a) {
      b[static_cast<std::size_t>(a)] = y[blk.index[static_cast<std::size_t>(a)]];
      for (int c = 0; c < k; ++c) {
        const std::size_t e = static_cast<std::size_t>(a * kMaxInflowStates + c);
        L[static_cast<std::size_t>(a * k + c)] =
            blk.gamma[e] * (X_pow[static_cast<std::size_t>(blk.pow_a[e])] + blk.sign_b[e] * X_pow[static_cast<std::size_t>(blk.pow_b[e])]);
      }
    }
    detail::gauss_solve([&](int r, int c) -> double& { return L[static_cast<std::size_t>(r * k + c)]; }, b.data(), k);
    for (int a = 0; a < k; ++a) y[blk.index[static_cast<std::size_t>(a)]] = b[static_cast<std::size_t>(a)];
  }
}

void peters_he_derivatives(const PetersHeTable& tab, const double* x, const double* tau,
                           const InflowKinematics& kin, double omega, double* x_dot) {
  const int n = tab.states;
  if (n == 0) return;  // empty truncation (the config reader rejects it): nothing to integrate
  // Mean induced inflow of the momentum state: lambda_m = sqrt(3) alpha_1^0 (phi_1^0 = sqrt(3)).
  const Flow f = flow_parameters(std::sqrt(3.0) * x[0], kin);
  std::array<double, kMaxInflowStates> y{}, t{};
  std::copy(x, x + n, y.begin());
  std::copy(tau, tau + n, t.begin());
  // cos m beta, sin m beta by the angle-addition recursion (m <= number of states).
  std::array<double, kMaxInflowStates + 1> cos_mb{}, sin_mb{};
  cos_mb[0] = 1.0;
  for (int m = 1; m <= n; ++m) {
    cos_mb[m] = cos_mb[m - 1] * f.cos_beta - sin_mb[m - 1] * f.sin_beta;
    sin_mb[m] = sin_mb[m - 1] * f.cos_beta + cos_mb[m - 1] * f.sin_beta;
  }
  rotate_peters_he(tab, y.data(), cos_mb.data(), sin_mb.data(), true);
  rotate_peters_he(tab, t.data(), cos_mb.data(), sin_mb.data(), true);
  // y = L^-1 alpha (wind axes).
  solve_peters_he_L(tab, f.X, y.data());
  // K alpha_dot / Omega = tau / 2 - V y, K_n^m = (2/pi) H_n^m, V = V_T for (m, n) = (0, 1), V_m otherwise.
  for (int i = 0; i < n; ++i) {
    const double V = tab.momentum_state[i] ? f.V_T : f.V_m;
    t[i] = omega * (0.5 * t[i] - V * y[i]) / tab.apparent_mass[i];
  }
  rotate_peters_he(tab, t.data(), cos_mb.data(), sin_mb.data(), false);
  std::copy(t.begin(), t.begin() + n, x_dot);
}

}  // namespace

PetersHeTable make_peters_he_table(const InflowParams& p) {
  PetersHeTable t;
  if (p.kind != InflowKind::PetersHe) return t;
  std::array<Mode, kMaxInflowStates> modes{};
  const int n = peters_he_modes(p, modes);
  t.states = n;
  std::array<double, kMaxInflowStates> sqrt_H{};
  for (int i = 0; i < n; ++i) {
    sqrt_H[i] = std::sqrt(H(modes[i].m, modes[i].n));
    t.harmonic[i] = modes[i].m;
    t.apparent_mass[i] = 2.0 / kPi * sqrt_H[i] * sqrt_H[i];
    t.momentum_state[i] = modes[i].m == 0 && modes[i].n == 1;
    t.sine_partner[i] = -1;
    if (modes[i].m == 0 || modes[i].sine) continue;
    for (int j = i + 1; j < n; ++j) {  // the sine partner of (m, n)
      if (modes[j].sine && modes[j].m == modes[i].m && modes[j].n == modes[i].n) {
        t.sine_partner[i] = j;
        break;
      }
    }
  }
  for (int sine = 0; sine <= 1; ++sine) {
    PetersHeTable::Block& blk = t.blocks[sine];
    for (int i = 0; i < n; ++i) if (modes[i].sine == (sine == 1)) blk.index[blk.size++] = i;
    for (int a = 0; a < blk.size; ++a) {
      for (int c = 0; c < blk.size; ++c) {
        const std::size_t e = static_cast<std::size_t>(a * kMaxInflowStates + c);
        const int ra = blk.index[a], cc = blk.index[c];
        peters_he_L_structure(modes[ra], modes[cc], sqrt_H[ra], sqrt_H[cc], blk.gamma[e], blk.pow_a[e], blk.pow_b[e],
                              blk.sign_b[e]);
        t.max_power = std::max({t.max_power, blk.pow_a[e], blk.pow_b[e]});
      }
    }
  }
  return t;
}

int inflow_state_count(const InflowParams& params) {
  switch (params.kind) {
    case InflowKind::Uniform: return 1;
    case InflowKind::PittPeters: return 3;
    case InflowKind::PetersHe: {
      std::array<Mode, kMaxInflowStates> modes{};
      return peters_he_modes(params, modes);
    }
  }
  return 0;
}

void inflow_basis(const InflowParams& params, double r_bar, double psi, double* phi) {
  switch (params.kind) {
    case InflowKind::Uniform: phi[0] = 1.0; return;
    case InflowKind::PittPeters:
      phi[0] = 1.0;
      phi[1] = r_bar * std::cos(psi);
      phi[2] = r_bar * std::sin(psi);
      return;
    case InflowKind::PetersHe: {
      std::array<Mode, kMaxInflowStates> modes{};
      const int n = peters_he_modes(params, modes);
      // cos(m psi), sin(m psi) by the angle-addition recurrence (one sin/cos pair per call).
      std::array<double, kMaxInflowStates + 1> cos_m{}, sin_m{};
      const double c1 = std::cos(psi), s1 = std::sin(psi);
      cos_m[0] = 1.0;
      for (int m = 1; m <= std::min(params.max_harmonic, kMaxInflowStates); ++m) {
        cos_m[m] = cos_m[m - 1] * c1 - sin_m[m - 1] * s1;
        sin_m[m] = sin_m[m - 1] * c1 + cos_m[m - 1] * s1;
      }
      for (int i = 0; i < n; ++i) {
        const Mode& md = modes[i];
        phi[i] = phi_radial(md.m, md.n, r_bar) * (md.sine ? sin_m[md.m] : cos_m[md.m]);
      }
      return;
    }
  }
}

double inflow_at(const InflowParams& params, const double* x, double r_bar, double psi) {
  std::array<double, kMaxInflowStates> phi{};
  inflow_basis(params, r_bar, psi, phi.data());
  double lambda = 0.0;
  for (int i = 0; i < inflow_state_count(params); ++i) lambda += phi[static_cast<size_t>(i)] * x[i];
  return lambda;
}

double inflow_mean(const InflowParams& params, const double* x) {
  if (params.kind != InflowKind::PetersHe) return x[0];
  // (1/pi) int int lambda r dr dpsi = 2 sum_n alpha_n^0 int_0^1 phi_n^0 r dr (harmonics average out).
  std::array<Mode, kMaxInflowStates> modes{};
  const int n = peters_he_modes(params, modes);
  double mean = 0.0;
  for (int i = 0; i < n; ++i)
    if (modes[i].m == 0) mean += 2.0 * x[i] * phi_radial(0, modes[i].n, 0.0, true);
  return mean;
}

void peters_he_separable_basis(const InflowParams& params, double r_bar, int* harmonic, double* radial, double* forcing) {
  std::array<Mode, kMaxInflowStates> modes{};
  const int n = peters_he_modes(params, modes);
  for (int i = 0; i < n; ++i) {
    const Mode& md = modes[static_cast<std::size_t>(i)];
    harmonic[i] = md.m == 0 ? 0 : 2 * md.m - (md.sine ? 0 : 1);
    radial[i] = phi_radial(md.m, md.n, r_bar);
    forcing[i] = (md.m == 0 ? 0.5 : 1.0) * radial[i];  // the weights of inflow_forcing_add below
  }
}

void inflow_forcing_add(const InflowParams& params, double r_bar, double psi, double dCT, double* tau) {
  switch (params.kind) {
    case InflowKind::Uniform: tau[0] += dCT; return;
    case InflowKind::PittPeters:
      // Thrust and its first moments about the hub axes, signed like the basis (inflow.hpp).
      tau[0] += dCT;
      tau[1] += dCT * r_bar * std::cos(psi);
      tau[2] += dCT * r_bar * std::sin(psi);
      return;
    case InflowKind::PetersHe: {
      // Peters & He 1991, generalized pressure coefficients: tau_n^0 = 1/(2pi) sum_q int L_q phi_n^0 dr / (rho Omega^2 R^3),
      // tau_n^m = 1/pi sum_q int L_q phi_n^m cos/sin(m psi_q) dr / (...); one element's L dr_bar/(rho
      // Omega^2 R^3) equals pi dCT, hence the factors 1/2 and 1 below.
      std::array<double, kMaxInflowStates> phi{};
      inflow_basis(params, r_bar, psi, phi.data());
      std::array<Mode, kMaxInflowStates> modes{};
      const int n = peters_he_modes(params, modes);
      for (int i = 0; i < n; ++i) tau[i] += (modes[i].m == 0 ? 0.5 : 1.0) * dCT * phi[static_cast<size_t>(i)];
      return;
    }
  }
}

void inflow_derivatives(const InflowParams& params, const double* x, const double* tau,
                        const InflowKinematics& kin, double omega_rad_s, double* x_dot,
                        const PetersHeTable* peters_he) {
  switch (params.kind) {
    case InflowKind::Uniform: uniform_derivatives(x, tau, kin, omega_rad_s, x_dot); return;
    case InflowKind::PittPeters: pitt_peters_derivatives(x, tau, kin, omega_rad_s, x_dot); return;
    case InflowKind::PetersHe:
      if (peters_he) {
        peters_he_derivatives(*peters_he, x, tau, kin, omega_rad_s, x_dot);
      } else {
        peters_he_derivatives(make_peters_he_table(params), x, tau, kin, omega_rad_s, x_dot);
      }
      return;
  }
}

void inflow_hover_guess(const InflowParams& params, double CT, double* x) {
  const int n = inflow_state_count(params);
  if (n == 0) return;
  std::fill(x, x + n, 0.0);
  const double lambda_0 = std::sqrt(std::max(CT, 0.0) / 2.0);
  x[0] = params.kind == InflowKind::PetersHe ? lambda_0 / std::sqrt(3.0) : lambda_0;
}

}  // namespace helix::model
