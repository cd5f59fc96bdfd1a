// Test fixture: SA-330 Puma parameters of the paper's Appendix A, built by hand (independent of the
// config reader). Frames resolved with R = Rz Ry Rx (docs/notation.md).
#pragma once

#include "helix/model/model.hpp"

#include <cmath>
#include <numbers>

namespace helix::model::test {

inline constexpr double kDeg = std::numbers::pi / 180.0;

inline Mat3 rot_x(double a) { return Eigen::AngleAxisd(a, Vec3::UnitX()).toRotationMatrix(); }
inline Mat3 rot_y(double a) { return Eigen::AngleAxisd(a, Vec3::UnitY()).toRotationMatrix(); }

// Leishman-style full-range airfoil of the Puma blade (Appendix A, small_aoa / large_aoa).
inline AirfoilParams puma_blade_airfoil() {
  AirfoilParams a;
  a.alpha_min_rad = -12.0 * kDeg;
  a.alpha_max_rad = 12.0 * kDeg;
  a.cl_alpha_per_rad = 5.7;
  a.alpha_l0_rad = 0.0;
  a.cd0 = 0.0077;
  a.cd1_per_rad = -0.0216;
  a.cd2_per_rad2 = 0.4;
  a.cm0 = 0.0;
  a.cl_A = 1.175;
  a.cm_B = -0.5;
  a.cm_C = 0.11;
  a.cd_D = 1.135;
  a.cd_E = -1.05;
  return a;
}

inline RotorParams puma_main_rotor() {
  RotorParams r;
  r.name = "main";
  r.direction = RotationDirection::Clockwise;
  r.blades = 4;
  r.orientation = "fixed";
  r.hinge_sequence = "l-f-p";
  r.swash_plate_phase_rad = 0.0;
  r.mixing.gain_rad(0, 0) = 25.0 * kDeg;
  r.mixing.gain_rad(1, 1) = 7.0 * kDeg;
  r.mixing.gain_rad(2, 2) = 15.0 * kDeg;
  r.nominal_speed_rad_s = 28.3;
  r.radius_m = 7.5;
  // nacelle origin, shaft rotation -5 deg about y, hub 1.184 m up the shaft.
  r.hub.R_BF = rot_y(-5.0 * kDeg);
  r.hub.p_BF_B = Vec3(0.546, 0.0, -2.186) + r.hub.R_BF * Vec3(0.0, 0.0, -1.184);
  BladeParams& b = r.blade;
  b.discretization = Discretization::EqualAnnuli;
  b.segments = 15;
  b.mass_kg = 68.0;
  b.first_moment_kgm = 256.0;
  b.flap_inertia_kgm2 = 1280.0;
  b.hinge_offset_m = 0.3;
  b.twist_rad = -8.0 * kDeg;
  b.root_chord_m = 0.54;
  b.tip_chord_m = 0.54;
  b.root_cutout_m = 1.45;
  b.flap_spring_Nm_per_rad = 33032.0;
  b.airfoil = puma_blade_airfoil();
  r.inflow.kind = InflowKind::PittPeters;
  r.inflow.max_harmonic = 1;
  r.inflow.max_radial_order = 2;
  r.inflow.state_count = 3;
  r.azimuth_stations = 8;  // the Pitt-Peters default (config/inflow_models.xml gives none)
  return r;
}

inline AirfoilParams fin_airfoil(double amin_deg, double amax_deg, double al0_deg) {
  AirfoilParams a = puma_blade_airfoil();
  a.alpha_min_rad = amin_deg * kDeg;
  a.alpha_max_rad = amax_deg * kDeg;
  a.cl_alpha_per_rad = 6.0;
  a.alpha_l0_rad = al0_deg * kDeg;
  a.cd0 = a.cd1_per_rad = a.cd2_per_rad2 = 0.0;
  return a;
}

inline Params puma_params() {
  Params p;
  // Mass: base inertia about the base CG, pilot point mass (parallel-axis theorem).
  MassParams& m = p.mass;
  m.base_mass_kg = 5805.0;
  m.base_cg_B = Vec3(0.5978, 0.0, -1.48782);
  m.base_inertia_kgm2 << 9638.0, 0.0, -2226.0, 0.0, 33240.0, 0.0, -2226.0, 0.0, 25889.0;
  m.point_masses.push_back({"Pilot", 85.0, Vec3(3.0, 1.0, -0.75)});
  m.mass_kg = 5805.0 + 85.0;
  m.cg_B = (5805.0 * m.base_cg_B + 85.0 * m.point_masses[0].p_B) / m.mass_kg;
  auto shift = [](double mass, const Vec3& d) { return mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose()); };
  m.inertia_kgm2 = m.base_inertia_kgm2 + shift(5805.0, m.base_cg_B - m.cg_B) + shift(85.0, m.point_masses[0].p_B - m.cg_B);
  p.eyepoint_B = Vec3(2.0, 1.0, -2.0);
  p.controls.collective = {0.0, 1.0};
  p.controls.lateral_cyclic = {-1.0, 1.0};
  p.controls.longitudinal_cyclic = {-1.0, 1.0};
  p.controls.pedal = {-1.0, 1.0};
  p.rotors.push_back(puma_main_rotor());
  // Tail rotor: pusher on the right, thrust to the left (balances the clockwise main rotor's torque).
  TailRotorParams t;
  t.name = "tail";
  t.blades = 5;
  t.radius_m = 1.56;
  t.chord_m = 0.18;
  t.speed_parent = "main";
  t.speed_ratio = 4.82;
  t.speed_rad_s = 4.82 * 28.3;
  t.blockage_parent = "vertical_fin";
  t.blockage_factor = 1.0 - 0.75 * 1.395 / (std::numbers::pi * 1.56 * 1.56);
  t.mixing.gain_rad(0, 0) = 10.0 * kDeg;
  t.mixing.gain_rad(0, 3) = 20.0 * kDeg;
  t.frame.p_BF_B = Vec3(-8.928, 0.63, -2.869);
  t.thrust_axis_B = -Vec3::UnitY();
  t.inflow_time_constant_s = 0.024;
  t.lift_curve_slope_per_rad = 5.7;
  p.tail_rotors.push_back(t);
  // Stabilizers: root translation, rotation about x, translation to the centre of pressure.
  StabilizerParams v;
  v.name = "vertical_fin";
  v.frame.R_BF = rot_x(270.0 * kDeg);
  v.frame.p_BF_B = Vec3(-8.563, 0.0, -1.460) + v.frame.R_BF * Vec3(0.0, 1.0, 0.0);
  v.area_m2 = 1.395;
  v.taper_ratio = 0.72;
  v.aspect_ratio = 4.4;
  v.airfoil = fin_airfoil(-10.0, 15.0, 1.0);
  p.stabilizers.push_back(v);
  StabilizerParams h;
  h.name = "horizontal_fin";
  h.frame.R_BF = rot_x(180.0 * kDeg);
  h.frame.p_BF_B = Vec3(-8.928, 0.0, -2.460) + h.frame.R_BF * Vec3(0.0, 0.5024, 0.0);
  h.area_m2 = 1.335;
  h.taper_ratio = 0.7;
  h.aspect_ratio = 4.5;
  h.airfoil = fin_airfoil(-15.0, 15.0, 0.0);
  p.stabilizers.push_back(h);
  FuselageParams f;
  f.name = "fus";
  f.p_B = Vec3(0.5978, 0.0, -1.48782);
  f.f0x_m2 = 1.8;
  f.f0y_m2 = 7.9;
  f.f0z_m2 = 5.0;
  f.K = 0.83;
  f.volume_m3 = 6.11;
  p.fuselages.push_back(f);
  return p;
}

// The Puma's engines and drive train of config/ground_and_engines.xml: two engines of 1175 kW, the rotor
// speed a state when `dof`.
inline void add_puma_engines(Params& p, bool dof) {
  EngineParams e;
  e.max_power_W = 1175e3;
  e.power_lapse_exponent = 0.7;
  e.idle_power_W = 60e3;
  e.time_constant_s = 0.2;
  e.inertia_kgm2 = 0.05;
  e.gear_ratio = 84.6;
  e.name = "left";
  p.engines.push_back(e);
  e.name = "right";
  p.engines.push_back(e);
  p.drive_train = {dof, 600.0, 1.0};
}

// The Puma's tricycle gear of config/ground_and_engines.xml (nose pair, braked mains).
inline void add_puma_gear(Params& p) {
  auto wheel = [&](const char* name, const Vec3& p_B, double k, double c, double max_load, bool brake) {
    ContactParams w;
    w.name = name;
    w.type = ContactType::Wheel;
    w.p_B = p_B;
    w.strut = {k, c, max_load};
    w.friction = {0.8, 0.5, 0.02, brake};
    p.ground.contacts.push_back(w);
  };
  wheel("nose_left", Vec3(3.85, -0.2, 0.9), 58000.0, 4700.0, 30000.0, false);
  wheel("nose_right", Vec3(3.85, 0.2, 0.9), 58000.0, 4700.0, 30000.0, false);
  wheel("main_left", Vec3(-0.2, -1.19, 0.9), 230000.0, 18600.0, 90000.0, true);
  wheel("main_right", Vec3(-0.2, 1.19, 0.9), 230000.0, 18600.0, 90000.0, true);
  p.ground.crash = {3.0, 20.0 * kDeg, 15.0 * kDeg};
}

}  // namespace helix::model::test
