// Full-range (+-180 deg) static airfoil model: the config's small-AoA polar inside [alpha_min, alpha_max],
// Leishman's flat-plate-like large-AoA model outside (Leishman, Principles of Helicopter Aerodynamics, 2nd ed.).
// Formulas and sources: airfoil.cpp. airfoil_coefficients is the reference entry point; the blade-element
// loop evaluates the same formulas through airfoil_evaluate (branchless, inline, so it vectorizes), or
// through airfoil_small_aoa for a vector of elements that are all inside the small-AoA range.
#pragma once

#include "helix/model/params.hpp"

namespace helix::model {

struct AirfoilCoefficients {
  double cl = 0.0;
  double cd = 0.0;
  double cm = 0.0;  // about the quarter chord, nose-up positive
};

// Width of the blend from the small-AoA polar into the large-AoA model beyond each range limit, rad.
// Inside [alpha_min, alpha_max] the small-AoA polar holds exactly; over the next kAirfoilBlendWidth_rad the
// coefficients move smoothly (C1 weight) to the large-AoA model, so they are continuous everywhere.
inline constexpr double kAirfoilBlendWidth_rad = 5.0 * 3.14159265358979323846 / 180.0;

// The airfoil's constants in the form airfoil_evaluate uses (make_airfoil_kernel, once per model).
struct AirfoilKernel {
  double cl_alpha = 0.0, alpha_l0 = 0.0, cd0 = 0.0, cd1 = 0.0, cd2 = 0.0, cm0 = 0.0;  // small AoA
  double cl_A = 0.0, cm_B = 0.0, cm_C = 0.0, cd_D = 0.0, cd_E = 0.0;                  // large AoA
  double alpha_min = 0.0, alpha_max = 0.0;
  double cos_l0 = 1.0, sin_l0 = 0.0;  // cos, sin of alpha_l0 (a' = alpha - alpha_l0 by rotation)
};

AirfoilKernel make_airfoil_kernel(const AirfoilParams& params);

// The small-AoA polar alone: linear lift, quadratic drag, constant moment. airfoil_evaluate equals it
// exactly wherever alpha_min < alpha < alpha_max (its blend weight is 0 there).
inline AirfoilCoefficients airfoil_small_aoa(const AirfoilKernel& k, double alpha) {
  return {k.cl_alpha * (alpha - k.alpha_l0), k.cd0 + alpha * (k.cd1 + k.cd2 * alpha), k.cm0};
}

// Coefficients at alpha in [-pi, pi] given also sin(alpha) and cos(alpha) (the large-AoA model needs only
// those, so no trigonometric call is made here). No branches: both models are evaluated and blended with
// the weight w = smoothstep(distance beyond the range / kAirfoilBlendWidth_rad), which is 0 inside.
inline AirfoilCoefficients airfoil_evaluate(const AirfoilKernel& k, double alpha, double sin_alpha,
                                            double cos_alpha) {
  // Small-AoA polar.
  const AirfoilCoefficients small = airfoil_small_aoa(k, alpha);
  const double cl_s = small.cl, cd_s = small.cd;
  // Large-AoA model in a' = alpha - alpha_l0: sin a', cos a' by rotation, then the double angle.
  const double s1 = sin_alpha * k.cos_l0 - cos_alpha * k.sin_l0;
  const double c1 = cos_alpha * k.cos_l0 + sin_alpha * k.sin_l0;
  const double s2 = 2.0 * s1 * c1, c2 = c1 * c1 - s1 * s1;
  const double cl_l = k.cl_A * s2, cd_l = k.cd_D + k.cd_E * c2, cm_l = k.cm_B * s1 + k.cm_C * s2;
  // Blend weight: distance beyond the nearer range limit as a fraction of the blend width, C1 smoothstep.
  const double over = alpha - k.alpha_max, under = k.alpha_min - alpha;
  double x = (over > under ? over : under) * (1.0 / kAirfoilBlendWidth_rad);
  x = x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x);
  const double w = x * x * (3.0 - 2.0 * x);
  return {cl_s + w * (cl_l - cl_s), cd_s + w * (cd_l - cd_s), k.cm0 + w * (cm_l - k.cm0)};
}

// Coefficients at angle of attack alpha_rad (any real value; wrapped to (-pi, pi]).
// Reversed flow (|alpha| > 90 deg) uses the large-AoA model, whose sin(2 alpha) / cos(2 alpha) terms are
// antisymmetric / symmetric about alpha = 0 and about +-90 deg (see airfoil.cpp for the formulas).
AirfoilCoefficients airfoil_coefficients(const AirfoilParams& params, double alpha_rad);

}  // namespace helix::model
