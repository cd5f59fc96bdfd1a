// Full-range static airfoil: small-AoA polar inside [alpha_min, alpha_max]; outside, Leishman's flat-plate-like
// large-AoA model (Leishman, Principles of Helicopter Aerodynamics, 2nd ed., eq. 7.109: cl = A sin
// 2(alpha - alpha_0), A = 1.175 "for an arbitrary airfoil"; drag and moment of the same fully separated,
// plate-like flow; centre of pressure moving to mid-chord at 90 deg):
//   a' = alpha - alpha_l0
//   cl = A sin(2 a'),  cd = D + E cos(2 a'),  cm = B sin(a') + C sin(2 a')
// with A = cl_A, D = cd_D, E = cd_E, B = cm_B, C = cm_C. A flat plate has cn = cd_90 sin(alpha), i.e.
// cl = (cd_90/2) sin 2 alpha and cd = (cd_90/2)(1 - cos 2 alpha): A ~ -E ~ cd_90/2 and D - E = cd at 90 deg
// (Puma: 1.175, -1.05, 2.185). cl is odd and pi-periodic, cd even and pi-periodic in a', so reversed flow
// (|a'| > 90 deg) is a plate flown backwards; cm is odd in a'.
// The cm form is this project's reading of the config's two moment constants (the stored excerpt of Leishman
// gives the lift formula and the centre-of-pressure behaviour, not a moment formula): at 90 deg cm = B, the
// quarter-chord moment of a plate with its centre of pressure at mid-chord (-cn/4 ~ -0.5), C shapes it between.
#include "helix/model/airfoil.hpp"

#include <cmath>
#include <numbers>

namespace helix::model {

namespace {

// Wraps an angle to (-pi, pi].
double wrap_pi(double a) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  if (a > -std::numbers::pi && a <= std::numbers::pi) return a;
  a = std::fmod(a, two_pi);
  if (a > std::numbers::pi) a -= two_pi;
  if (a <= -std::numbers::pi) a += two_pi;
  return a;
}

}  // namespace

AirfoilKernel make_airfoil_kernel(const AirfoilParams& p) {
  AirfoilKernel k;
  k.cl_alpha = p.cl_alpha_per_rad;
  k.alpha_l0 = p.alpha_l0_rad;
  k.cd0 = p.cd0;
  k.cd1 = p.cd1_per_rad;
  k.cd2 = p.cd2_per_rad2;
  k.cm0 = p.cm0;
  k.cl_A = p.cl_A;
  k.cm_B = p.cm_B;
  k.cm_C = p.cm_C;
  k.cd_D = p.cd_D;
  k.cd_E = p.cd_E;
  k.alpha_min = p.alpha_min_rad;
  k.alpha_max = p.alpha_max_rad;
  k.cos_l0 = std::cos(p.alpha_l0_rad);
  k.sin_l0 = std::sin(p.alpha_l0_rad);
  return k;
}

AirfoilCoefficients airfoil_coefficients(const AirfoilParams& params, double alpha_rad) {
  const double a = wrap_pi(alpha_rad);
  return airfoil_evaluate(make_airfoil_kernel(params), a, std::sin(a), std::cos(a));
}

}  // namespace helix::model
