// 6-DOF rigid body about the CG, flat earth (Stevens, Lewis & Johnson, Aircraft Control and Simulation,
// 3rd ed., §1.7-1.8; Padfield, Helicopter Flight Dynamics, 2nd ed., §3.2.1 and Appendix 3A).
#include "helix/model/rigid_body.hpp"

#include <algorithm>
#include <cmath>

namespace helix::model {

Mat3 rotation_from_quaternion(const Eigen::Vector4d& q_EB) {
  // DCM of a unit quaternion, Hamilton, scalar first (Stevens & Lewis §1.8, transposed to body -> NED).
  const Eigen::Vector4d q = q_EB / q_EB.norm();
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  Mat3 R;
  R << 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
       2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
       2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y);
  return R;
}

Eigen::Vector4d quaternion_from_euler(double phi, double theta, double psi) {
  // q = q_z(psi) (x) q_y(theta) (x) q_x(phi), the 3-2-1 sequence (Stevens & Lewis §1.8).
  const double cr = std::cos(0.5 * phi), sr = std::sin(0.5 * phi);
  const double cp = std::cos(0.5 * theta), sp = std::sin(0.5 * theta);
  const double cy = std::cos(0.5 * psi), sy = std::sin(0.5 * psi);
  Eigen::Vector4d q(cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
                    cr * cp * sy - sr * sp * cy);
  return q[0] < 0.0 ? Eigen::Vector4d(-q) : q;
}

Vec3 euler_from_quaternion(const Eigen::Vector4d& q_EB) {
  // Euler 3-2-1 from the DCM elements (Stevens & Lewis §1.3, in quaternion form).
  const Eigen::Vector4d q = q_EB / q_EB.norm();
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double phi = std::atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
  const double s = std::clamp(2 * (w * y - x * z), -1.0, 1.0);
  const double theta = std::asin(s);
  const double psi = std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
  return Vec3(phi, theta, psi);
}

Eigen::Vector4d quaternion_derivative(const Eigen::Vector4d& q_EB, const Vec3& omega_B) {
  // q_dot = 1/2 q (x) (0, omega_B) (Stevens & Lewis §1.8; Hamilton product, body rates).
  const double w = q_EB[0], x = q_EB[1], y = q_EB[2], z = q_EB[3];
  const double p = omega_B.x(), q = omega_B.y(), r = omega_B.z();
  return 0.5 * Eigen::Vector4d(-x * p - y * q - z * r, w * p + y * r - z * q, w * q + z * p - x * r,
                               w * r + x * q - y * p);
}

BodyDerivatives rigid_body_derivatives(double mass_kg, const Mat3& J, const Mat3& J_inv,
                                       const Eigen::Vector4d& q_EB, const Vec3& v_B, const Vec3& omega_B,
                                       const Vec3& force_B, const Vec3& moment_B) {
  return rigid_body_derivatives(mass_kg, J, J_inv, rotation_from_quaternion(q_EB), q_EB, v_B, omega_B, force_B,
                                moment_B);
}

BodyDerivatives rigid_body_derivatives(double mass_kg, const Mat3& J, const Mat3& J_inv, const Mat3& R_EB,
                                       const Eigen::Vector4d& q_EB, const Vec3& v_B, const Vec3& omega_B,
                                       const Vec3& force_B, const Vec3& moment_B) {
  BodyDerivatives d;
  // Position kinematics: p_dot_E = R_EB v_B (Stevens & Lewis §1.7, flat earth).
  d.p_dot_E = R_EB * v_B;
  // Attitude kinematics (quaternion_derivative).
  d.q_dot = quaternion_derivative(q_EB, omega_B);
  // Force equation in body axes with gravity g_E = (0, 0, g) (Padfield §3.2.1; Stevens & Lewis §1.7).
  const Vec3 g_B = gravity_B(R_EB);
  d.v_dot_B = force_B / mass_kg + g_B - omega_B.cross(v_B);
  // Moment equation with the full inertia tensor (Padfield §3.2.1 and App. 3A; Stevens & Lewis §1.7).
  d.omega_dot_B = J_inv * (moment_B - omega_B.cross(J * omega_B));
  return d;
}

}  // namespace helix::model
