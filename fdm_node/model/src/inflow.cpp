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

#include "simd_clones.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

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
// L = Gamma (X^pow_a + sign_b X^pow_b): the powers and the sign depend on the harmonics alone.
void peters_he_L_structure(int m_row, int m_col, bool sine, int& pow_a, int& pow_b, double& sign_b) {
  pow_a = std::abs(m_col - m_row);  // = m_col for m_row = 0
  pow_b = m_col + m_row;
  const double s = std::min(m_row, m_col) % 2 == 0 ? 1.0 : -1.0;
  sign_b = m_row == 0 ? 0.0 : (sine ? -s : s);
}

// X^e for 0 <= e < 16 by its binary digits, from X, X^2, X^4, X^8 (selects and three multiplications). The
// largest power used is 2 max_harmonic = 10.
struct XBinaryPowers {
  double x1, x2, x4, x8;
};
inline XBinaryPowers x_binary_powers(double X) {
  const double x2 = X * X, x4 = x2 * x2;
  return {X, x2, x4, x4 * x4};
}
inline double x_power(const XBinaryPowers& b, int e) {
  return ((e & 1) ? b.x1 : 1.0) * ((e & 2) ? b.x2 : 1.0) * (((e & 4) ? b.x4 : 1.0) * ((e & 8) ? b.x8 : 1.0));
}

// Powers X^0 .. X^max_power (the same values as x_power); 16 entries, two vectors of Lanes for the solver.
using XPowers = std::array<double, 2 * kLanes>;
static_assert(2 * (PetersHeTable::Block::kHarmonics - 1) < 2 * kLanes);
void x_powers(int max_power, double X, XPowers& p) {
  const XBinaryPowers b = x_binary_powers(X);
  for (int k = 0; k <= max_power; ++k) p[static_cast<std::size_t>(k)] = x_power(b, k);
}

// Entry (row a, column c) of a block at the powers p.
inline double block_entry(const PetersHeTable::Block& blk, int a, int c, const XPowers& p) {
  using B = PetersHeTable::Block;
  const std::size_t h = static_cast<std::size_t>(blk.harmonic[static_cast<std::size_t>(c)] * B::kBlockStride + a);
  return blk.gamma[static_cast<std::size_t>(c * B::kBlockStride + a)] *
         (p[static_cast<std::size_t>(blk.pow_a[h])] + blk.sign_b[h] * p[static_cast<std::size_t>(blk.pow_b[h])]);
}

// Wake geometry and mass flow of one evaluation.
struct Flow {
  double V_T = 0.0;       // mean-state mass flow
  double V_m = 0.0;       // mass flow of all other states
  double X = 0.0;         // tan(chi / 2)
  double cos_beta = 1.0;  // direction beta of the in-plane hub velocity from x_H towards y_H
  double sin_beta = 0.0;
};

// Flow parameters from the mean induced inflow lambda_m (Peters & HaQuang 1988). Wake skew chi: the angle
// between the wake and the disc normal on the side the flow leaves the disc, chi = atan2(mu, |lambda|) in
// [0, kMaxSkew_rad = pi/2]: below the disc for lambda > 0, above it for lambda < 0 (flow up through the disc:
// negative thrust in hover, the windmill-brake state), so that a rotor in still air has an axial wake (X = 0)
// on either side of zero thrust and X is continuous through lambda = 0 at mu > 0 (X = 1, edgewise). Without
// trigonometric calls: X = tan(chi/2) = sin chi / (1 + cos chi) = mu / (sqrt(mu^2 + lambda^2) + |lambda|);
// beta = atan2(mu_y, mu_x) as its cosine and sine.
Flow flow_parameters(double lambda_m, const InflowKinematics& k) {
  static_assert(kMaxSkew_rad == 0.5 * kPi, "the closed form of X below assumes the pi/2 skew limit");
  Flow f;
  const double mu = std::sqrt(k.mu_x * k.mu_x + k.mu_y * k.mu_y);
  const double lambda = lambda_m - k.mu_z;
  f.V_T = std::sqrt(mu * mu + lambda * lambda + kMassFlowFloor * kMassFlowFloor);
  f.V_m = (mu * mu + lambda * (lambda + lambda_m)) / f.V_T;
  const double r = std::sqrt(mu * mu + lambda * lambda);
  f.X = r + std::abs(lambda) > 0.0 ? mu / (r + std::abs(lambda)) : 0.0;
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

// One step k of Gauss-Jordan elimination with pivot row p (no search: the table's order) on a W-padded
// column-major system (A[c][row]; rows at and beyond n are zero): column k is eliminated from every row
// but row p.
template <int W>
[[gnu::always_inline]] inline void gauss_jordan_step(double (*A)[W], double* b, int n, int k, int p) {
  const double inv = 1.0 / A[k][p];
  alignas(64) double f[W];
#pragma omp simd
  for (int l = 0; l < W; ++l) f[l] = l == p ? 0.0 : A[k][l] * inv;
  for (int j = k + 1; j < n; ++j) {
    const double a = A[j][p];
#pragma omp simd
    for (int l = 0; l < W; ++l) A[j][l] -= f[l] * a;
  }
  const double bp = b[p];
#pragma omp simd
  for (int l = 0; l < W; ++l) b[l] -= f[l] * bp;
}

// The row order of a block at X (PetersHeTable::Block).
inline const std::array<int, kMaxInflowStates>& pivot_order(const PetersHeTable::Block& blk, double X) {
  int r = 0;
  while (r + 1 < blk.orders && X >= blk.order_limit[static_cast<std::size_t>(r)]) ++r;
  return blk.order[static_cast<std::size_t>(r)];
}

// Overwrites y with L^-1 y for the Peters-He L matrix at skew parameter X. The cos and sin blocks do not
// couple: two systems, assembled column-major and padded to W lanes, solved by Gauss-Jordan elimination
// (Golub & Van Loan, "Matrix Computations" 4th ed. §3.2.11) with the pivot rows of the table's order. Its
// cost is the chain of one division per step; the two blocks' steps are interleaved so that their chains
// overlap. y: kMaxInflowStates + 1 entries, the last one zero (read by the padding rows).
template <int W>
[[gnu::always_inline]] inline void solve_peters_he_L(const PetersHeTable& t, double X, double* y) {
  constexpr int kStride = PetersHeTable::Block::kBlockStride;
  static_assert(W <= kStride);
  static_assert(W % kLanes == 0);
  alignas(64) XPowers powers;  // the values peters_he_L and the pivot tabulation use
  x_powers(2 * kLanes - 1, X, powers);
  [[maybe_unused]] const Lanes powers_lo = *reinterpret_cast<const Lanes*>(powers.data());
  [[maybe_unused]] const Lanes powers_hi = *reinterpret_cast<const Lanes*>(powers.data() + kLanes);
  alignas(64) double A[2][W][W];
  alignas(64) double b[2][W];
  for (int s = 0; s < 2; ++s) {
    const PetersHeTable::Block& blk = t.blocks[static_cast<std::size_t>(s)];
    // F[m][a] = X^pow_a + sign_b X^pow_b of row a and a column of harmonic m, in vector lanes over the rows,
    // the powers picked from the two vectors of X^0 .. X^15 by lane index (one vpermt2pd each with AVX-512;
    // selecting them by the bits of the exponent in every lane cost 2.5 times as much at W = 8);
    // then column c is its gamma times F of its harmonic (gamma is zero in the padding rows).
    alignas(64) double F[PetersHeTable::Block::kHarmonics][W];
    for (int m = 0; m <= t.max_harmonic; ++m) {
      const int* pa = blk.pow_a.data() + m * kStride;
      const int* pb = blk.pow_b.data() + m * kStride;
      const double* sb = blk.sign_b.data() + m * kStride;
      for (int a0 = 0; a0 < W; a0 += kLanes) {
#if defined(__clang__)
        // (clang has no shuffle by run-time lane indices: the same picks, lane by lane)
        for (int i = a0; i < a0 + kLanes; ++i)
          F[m][i] = powers[static_cast<std::size_t>(pa[i])] + sb[i] * powers[static_cast<std::size_t>(pb[i])];
#else
        const LaneIndex ia = __builtin_convertvector(*reinterpret_cast<const LaneExponents*>(pa + a0), LaneIndex);
        const LaneIndex ib = __builtin_convertvector(*reinterpret_cast<const LaneExponents*>(pb + a0), LaneIndex);
        *reinterpret_cast<Lanes*>(&F[m][a0]) = __builtin_shuffle(powers_lo, powers_hi, ia) +
                                               *reinterpret_cast<const Lanes*>(sb + a0) * __builtin_shuffle(powers_lo, powers_hi, ib);
#endif
      }
    }
    for (int c = 0; c < blk.size; ++c) {
      const double* g = blk.gamma.data() + c * kStride;
      const double* f = F[blk.harmonic[static_cast<std::size_t>(c)]];
#pragma omp simd
      for (int a = 0; a < W; ++a) A[s][c][a] = g[a] * f[a];
    }
    for (int a = 0; a < W; ++a) b[s][a] = y[blk.index[static_cast<std::size_t>(a)]];
  }
  const PetersHeTable::Block& b0 = t.blocks[0];
  const PetersHeTable::Block& b1 = t.blocks[1];
  const std::array<int, kMaxInflowStates>& o0 = pivot_order(b0, X);
  const std::array<int, kMaxInflowStates>& o1 = pivot_order(b1, X);
  for (int k = 0; k < std::max(b0.size, b1.size); ++k) {
    if (k < b0.size) gauss_jordan_step<W>(A[0], b[0], b0.size, k, o0[static_cast<std::size_t>(k)]);
    if (k < b1.size) gauss_jordan_step<W>(A[1], b[1], b1.size, k, o1[static_cast<std::size_t>(k)]);
  }
  // Pivot row o[c] now holds only column c: y_c = b(o[c]) / A(o[c], c) (columns are the block's states).
  for (int c = 0; c < b0.size; ++c) {
    const int r = o0[static_cast<std::size_t>(c)];
    y[b0.index[static_cast<std::size_t>(c)]] = b[0][r] / A[0][c][r];
  }
  for (int c = 0; c < b1.size; ++c) {
    const int r = o1[static_cast<std::size_t>(c)];
    y[b1.index[static_cast<std::size_t>(c)]] = b[1][r] / A[1][c][r];
  }
}

HELIX_SIMD_CLONES
void peters_he_derivatives(const PetersHeTable& tab, const double* x, const double* tau,
                           const InflowKinematics& kin, double omega, double* x_dot) {
  const int n = tab.states;
  if (n == 0) return;  // empty truncation (the config reader rejects it): nothing to integrate
  // Mean induced inflow of the momentum state: lambda_m = sqrt(3) alpha_1^0 (phi_1^0 = sqrt(3)).
  const Flow f = flow_parameters(std::sqrt(3.0) * x[0], kin);
  std::array<double, kMaxInflowStates + 1> y;  // + 1: the zero entry the padding rows of the blocks read
  std::array<double, kMaxInflowStates> t;
  y[kMaxInflowStates] = 0.0;
  std::copy(x, x + n, y.begin());
  std::copy(tau, tau + n, t.begin());
  // cos m beta, sin m beta by the angle-addition recursion.
  std::array<double, kMaxInflowStates + 1> cos_mb, sin_mb;
  cos_mb[0] = 1.0;
  sin_mb[0] = 0.0;
  for (int m = 1; m <= tab.max_harmonic; ++m) {
    cos_mb[m] = cos_mb[m - 1] * f.cos_beta - sin_mb[m - 1] * f.sin_beta;
    sin_mb[m] = sin_mb[m - 1] * f.cos_beta + cos_mb[m - 1] * f.sin_beta;
  }
  rotate_peters_he(tab, y.data(), cos_mb.data(), sin_mb.data(), true);
  rotate_peters_he(tab, t.data(), cos_mb.data(), sin_mb.data(), true);
  // y = L^-1 alpha (wind axes).
  const int largest = std::max(tab.blocks[0].size, tab.blocks[1].size);
  if (largest <= 8) {
    solve_peters_he_L<8>(tab, f.X, y.data());
  } else if (largest <= 16) {
    solve_peters_he_L<16>(tab, f.X, y.data());
  } else {
    solve_peters_he_L<24>(tab, f.X, y.data());
  }
  // K alpha_dot / Omega = tau / 2 - V y, K_n^m = (2/pi) H_n^m, V = V_T for (m, n) = (0, 1), which is state
  // 0 (momentum_state), V_m otherwise.
  t[0] = omega * (0.5 * t[0] - f.V_T * y[0]) * tab.inverse_apparent_mass[0];
#pragma omp simd
  for (int i = 1; i < n; ++i) t[i] = omega * (0.5 * t[i] - f.V_m * y[i]) * tab.inverse_apparent_mass[i];
  rotate_peters_he(tab, t.data(), cos_mb.data(), sin_mb.data(), false);
  std::copy(t.begin(), t.begin() + n, x_dot);
}

// Gaussian elimination of a block at X with partial pivoting (Golub & Van Loan Alg. 3.4.1, on a scratch
// copy): returns in order the original row chosen as pivot at each step. With ratio != nullptr it
// instead takes the pivot rows from order and returns there the smallest |pivot| / (largest candidate of
// its column).
void block_pivoting(const PetersHeTable::Block& blk, int max_power, double X, std::array<int, kMaxInflowStates>& order,
                    double* ratio) {
  XPowers p;
  x_powers(max_power, X, p);
  const int k = blk.size;
  // Rows by original index; done[r]: row r has been a pivot row.
  std::array<std::array<double, kMaxInflowStates>, kMaxInflowStates> L{};
  std::array<bool, kMaxInflowStates> done{};
  for (int a = 0; a < k; ++a) {
    for (int c = 0; c < k; ++c) L[static_cast<std::size_t>(a)][static_cast<std::size_t>(c)] = block_entry(blk, a, c, p);
  }
  if (ratio) *ratio = 1.0;
  for (int c = 0; c < k; ++c) {
    const auto at = [&](int r) { return std::abs(L[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)]); };
    int best = -1;
    for (int r = 0; r < k; ++r) {
      if (!done[static_cast<std::size_t>(r)] && (best < 0 || at(r) > at(best))) best = r;
    }
    int piv = best;
    if (ratio) {
      piv = order[static_cast<std::size_t>(c)];
      if (at(best) > 0.0) *ratio = std::min(*ratio, at(piv) / at(best));
    } else {
      order[static_cast<std::size_t>(c)] = piv;
    }
    done[static_cast<std::size_t>(piv)] = true;
    const double pivot = L[static_cast<std::size_t>(piv)][static_cast<std::size_t>(c)];
    if (pivot == 0.0) continue;
    for (int r = 0; r < k; ++r) {
      if (done[static_cast<std::size_t>(r)]) continue;
      const double m = L[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] / pivot;
      for (int j = c; j < k; ++j) L[static_cast<std::size_t>(r)][static_cast<std::size_t>(j)] -= m * L[static_cast<std::size_t>(piv)][static_cast<std::size_t>(j)];
    }
  }
}

// The pivot orders of a block (PetersHeTable::Block) from partial pivoting at 513 samples of X in [0, 1].
void tabulate_pivot_orders(PetersHeTable::Block& blk, int max_power) {
  constexpr int kSamples = 512;
  blk.orders = 0;
  std::array<int, kMaxInflowStates> order{}, previous{};
  for (int g = 0; g <= kSamples; ++g) {
    block_pivoting(blk, max_power, static_cast<double>(g) / kSamples, order, nullptr);
    if (g > 0 && order == previous) continue;
    if (blk.orders == kMaxPivotOrders) {
      throw std::logic_error("Peters-He L block of " + std::to_string(blk.size) + " states needs more than " +
                             std::to_string(kMaxPivotOrders) + " pivot orders");
    }
    if (g > 0) blk.order_limit[static_cast<std::size_t>(blk.orders - 1)] = (g - 0.5) / kSamples;
    blk.order[static_cast<std::size_t>(blk.orders++)] = order;
    previous = order;
  }
  blk.order_limit[static_cast<std::size_t>(blk.orders - 1)] = 1.0;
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
    t.max_harmonic = std::max(t.max_harmonic, modes[i].m);
    t.inverse_apparent_mass[i] = 1.0 / (2.0 / kPi * sqrt_H[i] * sqrt_H[i]);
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
  for (int i = 0; i < n; ++i) {
    if (t.momentum_state[i] != (i == 0)) {  // peters_he_derivatives reads the mean inflow from state 0
      throw std::logic_error("Peters-He: the state (m, n) = (0, 1) must come first");
    }
  }
  if (t.max_harmonic >= PetersHeTable::Block::kHarmonics) {
    throw std::invalid_argument("Peters-He: max_harmonic " + std::to_string(t.max_harmonic) + " exceeds " +
                                std::to_string(PetersHeTable::Block::kHarmonics - 1));
  }
  for (int sine = 0; sine <= 1; ++sine) {
    PetersHeTable::Block& blk = t.blocks[sine];
    for (int i = 0; i < n; ++i) {
      if (modes[i].sine != (sine == 1)) continue;
      blk.harmonic[static_cast<std::size_t>(blk.size)] = modes[i].m;
      blk.index[static_cast<std::size_t>(blk.size++)] = i;
    }
    for (int a = 0; a < blk.size; ++a) {
      for (int c = 0; c < blk.size; ++c) {
        const int ra = blk.index[a], cc = blk.index[c];
        blk.gamma[static_cast<std::size_t>(c * PetersHeTable::Block::kBlockStride + a)] =
            gamma_coefficient(modes[ra].m, modes[ra].n, modes[cc].m, modes[cc].n, sqrt_H[ra], sqrt_H[cc]);
      }
    }
    for (int mc = 0; mc < PetersHeTable::Block::kHarmonics; ++mc) {
      for (int a = 0; a < blk.size; ++a) {
        const std::size_t h = static_cast<std::size_t>(mc * PetersHeTable::Block::kBlockStride + a);
        peters_he_L_structure(blk.harmonic[static_cast<std::size_t>(a)], mc, sine == 1, blk.pow_a[h], blk.pow_b[h],
                              blk.sign_b[h]);
      }
    }
    for (int a = blk.size; a < PetersHeTable::Block::kBlockStride; ++a) {
      blk.index[static_cast<std::size_t>(a)] = kMaxInflowStates;  // the zero entry of the padded states
    }
  }
  t.max_power = 2 * t.max_harmonic;
  for (PetersHeTable::Block& blk : t.blocks) {
    if (blk.size > 0) tabulate_pivot_orders(blk, t.max_power);
  }
  return t;
}

void peters_he_L(const PetersHeTable& table, double X, double* L) {
  const int n = table.states;
  std::fill(L, L + n * n, 0.0);
  XPowers p;
  x_powers(table.max_power, X, p);
  for (const PetersHeTable::Block& blk : table.blocks) {
    for (int a = 0; a < blk.size; ++a) {
      for (int c = 0; c < blk.size; ++c) L[blk.index[a] * n + blk.index[c]] = block_entry(blk, a, c, p);
    }
  }
}

double peters_he_pivot_ratio(const PetersHeTable& table, double X) {
  double ratio = 1.0;
  for (const PetersHeTable::Block& blk : table.blocks) {
    if (blk.size == 0) continue;
    std::array<int, kMaxInflowStates> order = pivot_order(blk, X);
    double r = 1.0;
    block_pivoting(blk, table.max_power, X, order, &r);
    ratio = std::min(ratio, r);
  }
  return ratio;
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
