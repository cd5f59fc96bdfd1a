// Stabilizer loads (stabilizer.hpp for the equations and sources).
#include "helix/model/stabilizer.hpp"

#include "helix/model/airfoil.hpp"
#include "helix/model/fast_math.hpp"

#include <cmath>
#include <numbers>

namespace helix::model {

double finite_wing_lift_slope(double section_slope_per_rad, double aspect_ratio) {
  if (!(aspect_ratio > 0.0)) return section_slope_per_rad;
  return section_slope_per_rad / (1.0 + section_slope_per_rad / (std::numbers::pi * aspect_ratio));
}

AirfoilParams finite_wing_airfoil(const StabilizerParams& stabilizer) {
  AirfoilParams a = stabilizer.airfoil;
  a.cl_alpha_per_rad = finite_wing_lift_slope(a.cl_alpha_per_rad, stabilizer.aspect_ratio);
  return a;
}

SurfaceLoads stabilizer_loads(const StabilizerParams& stab, const AirfoilKernel& airfoil, const Vec3& v_air_B,
                              double density_kg_m3) {
  SurfaceLoads out;
  // Local flow in the stabilizer frame (x chord, y span, z down-lift).
  const Vec3 v_S = stab.frame.R_BF.transpose() * v_air_B;
  // Angle of attack over the full range with U = |(v_x, v_z)| and 1/U (fast_polar: the blade elements'
  // atan2, within kFastAtan2MaxError_rad), and its sine and cosine from the flow direction.
  double u = 0.0, inv_u = 0.0;
  const double alpha = fast_polar(v_S.z(), v_S.x(), u, inv_u);
  if (!(u > 0.0)) return out;
  const double sin_a = v_S.z() * inv_u, cos_a = v_S.x() * inv_u;
  const AirfoilCoefficients c = airfoil_evaluate(airfoil, alpha, sin_a, cos_a);
  // Lift (v_z, 0, -v_x)/U and drag -(v_x, 0, v_z)/U directions; moment about the span axis.
  const double q_area = 0.5 * density_kg_m3 * u * u * stab.area_m2;
  const Vec3 lift_dir(sin_a, 0.0, -cos_a);
  const Vec3 drag_dir(-cos_a, 0.0, -sin_a);
  const Vec3 force_S = q_area * (c.cl * lift_dir + c.cd * drag_dir);
  const double chord = stab.aspect_ratio > 0.0 ? std::sqrt(stab.area_m2 / stab.aspect_ratio) : 0.0;
  const Vec3 moment_S(0.0, q_area * chord * c.cm, 0.0);
  out.force_B = stab.frame.R_BF * force_S;
  out.moment_B = stab.frame.R_BF * moment_S;
  return out;
}

}  // namespace helix::model
