// Fast elementary functions for the blade-element inner loop. Written without branches (selects only) so
// that the compiler vectorizes a loop over azimuth stations that calls them (rotor.cpp).
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

namespace helix::model {

// Maximum error of fast_atan2 against std::atan2, rad (the series' own error is 2.7e-13, fast_polar).
inline constexpr double kFastAtan2MaxError_rad = 1e-9;

// Maximum relative error of fast_rsqrt against 1 / std::sqrt (measured over 2^-300 .. 2^300: 4.4e-16).
inline constexpr double kFastRsqrtMaxRelError = 1e-15;

// 1 / sqrt(x) for finite x > 0 from multiplications only (vectorizes without the divide / square-root
// unit): the bit-level seed of Lomont, "Fast inverse square root" (2003), magic constant for doubles,
// relative error < 3.5e-2, then four Newton steps y <- y (3/2 - x/2 y^2), each squaring the error
// (3.5e-2 -> 1.8e-3 -> 5e-6 -> 4e-11 -> ulp).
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

// How fast_polar forms norm and inv_norm: the square root and a division (the divide / square-root unit,
// correctly rounded), or fast_rsqrt (multiplications only, within kFastRsqrtMaxRelError). Which is faster
// depends on the vector width: RotorTables::polar_norm.
enum class PolarNorm { kSquareRoot, kNewton };

// Polar form of (x, y): returns atan2(y, x) in [-pi, pi] with |error| < kFastAtan2MaxError_rad and sets
// norm = sqrt(x^2 + y^2) and inv_norm = 1 / norm (0 when norm is 0): with kSquareRoot by one square root
// and a second division (the correctly rounded sqrt and reciprocal of the rounded x^2 + y^2, so within 2 ulp
// of std::hypot while x^2 + y^2 neither overflows nor underflows: |x|, |y| < 1e154), with kNewton by
// fast_rsqrt.
// Octant reduction to a = min/max in [0, 1], then atan(a) = pi/4 + atan((a - 1)/(a + 1)) for
// a > tan(pi/8), so the series runs on |t| <= tan(pi/8) = 0.4142 with t = num / den. Written for a short
// dependency chain (in the blade-element loop the element's latency, not the operation count, sets the
// time): the series' division and the norm run side by side, and the octant reduction is undone as one
// affine map computed while the series runs.
// Non-finite input gives NaN or infinity; (0, 0) gives angle 0, norm 0, inv_norm 0.
template <PolarNorm kNorm = PolarNorm::kSquareRoot>
inline double fast_polar(double y, double x, double& norm, double& inv_norm) {
  const double ax = std::abs(x), ay = std::abs(y);
  const double mx = ax > ay ? ax : ay, mn = ax > ay ? ay : ax;
  constexpr double kTanPi8 = 0.41421356237309504880;
  constexpr double kPi = std::numbers::pi;
  // mn / mx > tan(pi/8)  <=>  mn > tan(pi/8) mx (no division needed for the test).
  const bool upper = mn > kTanPi8 * mx;
  // num = upper ? mn - mx : mn and den = upper ? mn + mx : mx (1 for mx = 0), written as multiply-adds with
  // a 0/1 factor: with the selects GCC sinks the division into both arms and emits two dependent divisions.
  // m mx and m mn are exact, so the values are those of the selects.
  const double m = upper ? 1.0 : 0.0;
  const double num = mn - m * mx;
  const double den = (mx > 0.0 ? mx : 1.0) + m * mn;
  // The series argument by one division, so that the series does not wait for the norm (the two run side
  // by side); den > 0.
  const double t = num / den;
  const double norm2 = x * x + y * y;
  if constexpr (kNorm == PolarNorm::kSquareRoot) {
    norm = std::sqrt(norm2);
    const double rcp_any = 1.0 / (norm2 > 0.0 ? norm : 1.0);  // computed unconditionally: selects, no branch
    inv_norm = norm2 > 0.0 ? rcp_any : 0.0;
  } else {
    const double rcp_any = fast_rsqrt(norm2 > 0.0 ? norm2 : 1.0);  // the same, without the divide unit
    inv_norm = norm2 > 0.0 ? rcp_any : 0.0;
    norm = norm2 * inv_norm;
  }
  // The octant reduction undone as one affine map of the series value a = t p (computed while the series
  // runs, so the result is one multiply-add after it): atan2 = S a + B with
  //   r0 = base + a, r1 = (ay > ax) ? pi/2 - r0 : r0, r2 = (x < 0) ? pi - r1 : r1, r3 = (y < 0) ? -r2 : r2.
  const double s1 = ay > ax ? -1.0 : 1.0, o1 = ay > ax ? 0.5 * kPi : 0.0;
  const double s2 = x < 0.0 ? -1.0 : 1.0, o2 = x < 0.0 ? kPi : 0.0;
  const double s3 = y < 0.0 ? -1.0 : 1.0;
  const double base = upper ? 0.25 * kPi : 0.0;
  const double S = s1 * s2 * s3;
  const double B_any = S * base + s3 * (s2 * o1 + o2);
  const double B = (mx < std::numeric_limits<double>::infinity()) ? B_any : std::numeric_limits<double>::quiet_NaN();
  // atan t = t P(t^2) on |t| <= tan(pi/8): P of degree 7, the Chebyshev interpolant of atan(sqrt(u))/sqrt(u)
  // on [0, tan^2(pi/8)] (computed with mpmath.chebyfit at 40 digits, rounded to double); max error of
  // t P(t^2) against atan t measured at 20001 points: 2.7e-13. Estrin's scheme (short dependency chains).
  const double u = t * t, u2 = u * u, u4 = u2 * u2;
  const double p01 = 0.9999999999992447 - 0.33333333276922494 * u;
  const double p23 = 0.19999993053555815 - 0.14285386553752139 * u;
  const double p45 = 0.11103456908947464 - 0.08992552906150912 * u;
  const double p67 = 0.06974197686595265 - 0.03765510601291402 * u;
  const double p = (p01 + p23 * u2) + (p45 + p67 * u2) * u4;
  return (S * t) * p + B;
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
