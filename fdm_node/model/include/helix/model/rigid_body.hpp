// 6-DOF rigid body about the centre of gravity: Newton-Euler equations in body axes with the full inertia
// tensor, flat non-rotating earth, uniform gravity, quaternion attitude kinematics.
// Sources: Stevens, Lewis & Johnson, Aircraft Control and Simulation, 3rd ed., §1.7 (flat-earth
// 6-DOF equations), §1.8 (quaternions); Padfield, Helicopter Flight Dynamics, 2nd ed., §3.2.1 and App. 3A.
#pragma once

#include "helix/model/atmosphere.hpp"  // kStandardGravity_mps2 (acts along +z of NED)
#include "helix/model/params.hpp"

namespace helix::model {


// Time derivatives of the 13 body states (model.hpp StateLayout order).
struct BodyDerivatives {
  Vec3 p_dot_E = Vec3::Zero();                     // NED velocity of the CG, m/s
  Eigen::Vector4d q_dot = Eigen::Vector4d::Zero();  // d q_EB / dt, (w, x, y, z)
  Vec3 v_dot_B = Vec3::Zero();                     // d v_B / dt (body-axis components), m/s^2
  Vec3 omega_dot_B = Vec3::Zero();                 // d omega_B / dt, rad/s^2
};

// Quaternion q_EB: Hamilton convention, scalar first (w, x, y, z), rotating body-axis components into NED:
// v_E = R_EB(q) v_B. It need not be exactly unit: rotation_from_quaternion normalizes it.
//
// Newton-Euler about the CG (Stevens & Lewis §1.7; Padfield §3.2.1), body axes:
//   m (v_dot_B + omega_B x v_B) = force_B + m R_EB^T g_E
//   J omega_dot_B + omega_B x (J omega_B) = moment_B
// force_B / moment_B: all external loads except gravity (aerodynamic + rotor), moment about the CG.
// J is the inertia tensor about the CG in body axes (Ixz enters as the off-diagonal -Ixz), J_inv its inverse
// (precomputed by the caller: nothing is inverted here).
BodyDerivatives rigid_body_derivatives(double mass_kg, const Mat3& J, const Mat3& J_inv,
                                       const Eigen::Vector4d& q_EB, const Vec3& v_B, const Vec3& omega_B,
                                       const Vec3& force_B, const Vec3& moment_B);
// The same with R_EB = rotation_from_quaternion(q_EB) already at hand (derivatives() computes it once).
BodyDerivatives rigid_body_derivatives(double mass_kg, const Mat3& J, const Mat3& J_inv, const Mat3& R_EB,
                                       const Eigen::Vector4d& q_EB, const Vec3& v_B, const Vec3& omega_B,
                                       const Vec3& force_B, const Vec3& moment_B);

// Direction cosine matrix R_EB of a (not necessarily unit) quaternion: v_E = R_EB v_B.
Mat3 rotation_from_quaternion(const Eigen::Vector4d& q_EB);

// Gravity g_E = (0, 0, g) in body axes, R_EB^T g_E.
inline Vec3 gravity_B(const Mat3& R_EB) { return R_EB.transpose() * Vec3(0.0, 0.0, kStandardGravity_mps2); }

// q_EB of Euler angles 3-2-1 (yaw psi, then pitch theta, then roll phi), rad. Unit, w >= 0.
Eigen::Vector4d quaternion_from_euler(double phi, double theta, double psi);

// Euler angles (phi, theta, psi) 3-2-1 of q_EB, rad: phi, psi in (-pi, pi], theta in [-pi/2, pi/2].
Vec3 euler_from_quaternion(const Eigen::Vector4d& q_EB);

// Quaternion kinematics q_dot = 1/2 q (x) [0, omega_B] (Stevens & Lewis §1.8, Hamilton product).
Eigen::Vector4d quaternion_derivative(const Eigen::Vector4d& q_EB, const Vec3& omega_B);

}  // namespace helix::model
