// Fast elementary functions for the blade-element inner loop. Written without branches (selects only) so
// that the compiler vectorizes a loop over azimuth stations that calls them (rotor.cpp).
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

namespace helix::model {

// Maximum error of fast_atan2 against std::atan2, rad (Taylor remainder t^21/21 at t = tan(pi/8) = 1.5e-10).
inline constexpr double kFastAtan2MaxError_rad = 1e-9;

// Maximum relative error of fast_rsqrt against 1 / std::sqrt (measured over 2^-300 .. 2^300: 4.4e-16).
inline constexpr double kFastRsqrtMaxRelError = 1e-15;

// 1 / sqrt(x) for finite x > 0 from multiplications only (vectorizes without a divide or square-root
// unit, which are the slow instructions of the blade-element loop): the bit-level seed of Lomont,
// "Fast inverse square root" (2003), magic constant for doubles, relative error < 3.5e-2, then four
// Newton steps y <- y (3/2 - x/2 y^2), each squaring the error (3.5e-2 -> 1.8e-3 -> 5e-6 -> 4e-11 -> ulp).
inline double fast_rsqrt(double x) {
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
  double y = std::bit_cast<double>(0x5FE6EB50C7B537A9ull - (bits >> 1));
  const double half_x = 0.5 * x;
  y = y * (1.5 - half_x * y * y);
  y = y * (1.5 - half_x * y * y);
  y = y * (1.5 - half_x * y * y);
  y = y * (1.5 - half_x * y * y);
  return y;
}

// Polar form of (x, y): returns atan2(y, x) in [-pi, pi] with |error| < kFastAtan2MaxError_rad and sets
// norm = sqrt(x^2 + y^2) and inv_norm = 1 / norm (0 when norm is 0), with one fast_rsqrt and no division.
// Octant reduction to a = min/max in [0, 1], then atan(a) = pi/4 + atan((a - 1)/(a + 1)) for
// a > tan(pi/8), so the series runs on |t| <= tan(pi/8) = 0.4142: atan t = sum (-1)^k t^(2k+1)/(2k+1),
// k = 0..9 (Abramowitz & Stegun 4.4.42). With t = num / den, one reciprocal serves all three results:
// r = 1 / (den norm) = rsqrt(den^2 (x^2 + y^2)), 1 / norm = den r, norm = (x^2 + y^2) / norm, t = num norm r.
// Non-finite input gives NaN or infinity; (0, 0) gives angle 0, norm 0, inv_norm 0.
inline double fast_polar(double y, double x, double& norm, double& inv_norm) {
  const double ax = std::abs(x), ay = std::abs(y);
  const double mx = ax > ay ? ax : ay, mn = ax > ay ? ay : ax;
  constexpr double kTanPi8 = 0.41421356237309504880;
  // mn / mx > tan(pi/8)  <=>  mn > tan(pi/8) mx (no division needed for the test).
  const bool upper = mn > kTanPi8 * mx;
  const double num = upper ? mn - mx : mn;
  const double den = upper ? mn + mx : (mx > 0.0 ? mx : 1.0);
  const double norm2 = x * x + y * y;
  const double q = den * den * norm2;
  const double rcp_any = fast_rsqrt(q > 0.0 ? q : 1.0);  // computed unconditionally: selects, no branch
  const double rcp = q > 0.0 ? rcp_any : 0.0;
  inv_norm = den * rcp;
  norm = norm2 * inv_norm;
  const double t = num * norm * rcp;
  const double base = upper ? 0.25 * std::numbers::pi : 0.0;
  // Alternating series up to t^19 as a polynomial in u = t^2, Estrin's scheme (short dependency chains).
  const double u = t * t, u2 = u * u, u4 = u2 * u2, u8 = u4 * u4;
  const double q01 = 1.0 - u * (1.0 / 3.0), q23 = 1.0 / 5.0 - u * (1.0 / 7.0), q45 = 1.0 / 9.0 - u * (1.0 / 11.0);
  const double q67 = 1.0 / 13.0 - u * (1.0 / 15.0), q89 = 1.0 / 17.0 - u * (1.0 / 19.0);
  const double p = (q01 + q23 * u2) + (q45 + q67 * u2) * u4 + q89 * u8;
  double r = base + t * p;
  // Undo the octant reduction.
  r = ay > ax ? 0.5 * std::numbers::pi - r : r;
  r = x < 0.0 ? std::numbers::pi - r : r;
  r = y < 0.0 ? -r : r;
  return (mx < std::numeric_limits<double>::infinity()) ? r : std::numeric_limits<double>::quiet_NaN();
}

// atan2(y, x) alone (same accuracy).
inline double fast_atan2(double y, double x) {
  double norm = 0.0, inv_norm = 0.0;
  return fast_polar(y, x, norm, inv_norm);
}

// Maximum error of fast_sincos for |a| <= kFastSincosRange_rad against std::sin / std::cos.
inline constexpr double kFastSincosMaxError = 1e-15;
inline constexpr double kFastSincosRange_rad = 1e4;

// sin a and cos a for |a| <= kFastSincosRange_rad (outside: NaN, so a wild state is caught, not hidden).
// Reduction a = n pi/2 + r with |r| <= pi/4 (Cody & Waite: pi/2 split into a 33-bit head and its tail, so
// n pi/2 is exact for |n| < 2^20), then the Taylor series sin r to r^17 and cos r to r^18 (remainder
// (pi/4)^19 / 19! < 1e-17), and the quadrant n mod 4 by selects.
inline void fast_sincos(double a, double& sin_a, double& cos_a) {
  constexpr double kTwoOverPi = 2.0 / std::numbers::pi;
  constexpr double kPiOver2Head = 1.5707963267341256;   // 33 significant bits of pi/2
  constexpr double kPiOver2Tail = 6.077100506506192e-11;  // pi/2 - head
  const double n = std::nearbyint(a * kTwoOverPi);
  const double r = (a - n * kPiOver2Head) - n * kPiOver2Tail;
  const double r2 = r * r;
  // Horner in r^2 (coefficients 1/k!).
  const double s = r * (1.0 + r2 * (-1.0 / 6 + r2 * (1.0 / 120 + r2 * (-1.0 / 5040 + r2 * (1.0 / 362880 +
                   r2 * (-1.0 / 39916800 + r2 * (1.0 / 6227020800 + r2 * (-1.0 / 1307674368000 +
                   r2 * (1.0 / 355687428096000)))))))));
  const double c = 1.0 + r2 * (-1.0 / 2 + r2 * (1.0 / 24 + r2 * (-1.0 / 720 + r2 * (1.0 / 40320 +
                   r2 * (-1.0 / 3628800 + r2 * (1.0 / 479001600 + r2 * (-1.0 / 87178291200 +
                   r2 * (1.0 / 20922789888000 + r2 * (-1.0 / 6402373705728000)))))))));
  // Quadrant q = n mod 4 in {0, 1, 2, 3}: (sin, cos) = (s, c), (c, -s), (-s, -c), (-c, s). Computed in
  // floating point (n is an exact integer), so no integer conversion is needed in a vector loop.
  const double q = n - 4.0 * std::floor(0.25 * n);
  const bool odd = q == 1.0 || q == 3.0;
  const double sq = odd ? c : s;
  const double cq = odd ? s : c;
  const bool in_range = std::abs(a) <= kFastSincosRange_rad;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  sin_a = in_range ? (q >= 2.0 ? -sq : sq) : nan;
  cos_a = in_range ? ((q == 1.0 || q == 2.0) ? -cq : cq) : nan;
}

}  // namespace helix::model
