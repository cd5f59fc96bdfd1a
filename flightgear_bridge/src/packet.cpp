#include "helix/flightgear/packet.hpp"

#include <cmath>

namespace helix::flightgear {
namespace {

// Euler angle rates from body rates, 3-2-1 angles (Stevens, Lewis & Johnson (1.4-4); Padfield (3.41)).
void euler_rates(const helix_VehicleState& s, float& phidot, float& thetadot, float& psidot) noexcept {
  const double sphi = std::sin(s.phi_rad), cphi = std::cos(s.phi_rad);
  const double ctheta = std::cos(s.theta_rad), ttheta = std::tan(s.theta_rad);
  const double qr = s.q_radps * sphi + s.r_radps * cphi;
  phidot = static_cast<float>(s.p_radps + qr * ttheta);
  thetadot = static_cast<float>(s.q_radps * cphi - s.r_radps * sphi);
  psidot = static_cast<float>(std::abs(ctheta) > 1e-9 ? qr / ctheta : 0.0);
}

// NED velocity v_E = R_EB v_B with R_EB the 3-2-1 direction cosine matrix (Stevens & Lewis (1.3-20)).
void ned_velocity(const helix_VehicleState& s, double v_E[3]) noexcept {
  const double sf = std::sin(s.phi_rad), cf = std::cos(s.phi_rad);
  const double st = std::sin(s.theta_rad), ct = std::cos(s.theta_rad);
  const double sp = std::sin(s.psi_rad), cp = std::cos(s.psi_rad);
  const double u = s.u_mps, v = s.v_mps, w = s.w_mps;
  v_E[0] = ct * cp * u + (sf * st * cp - cf * sp) * v + (cf * st * cp + sf * sp) * w;
  v_E[1] = ct * sp * u + (sf * st * sp + cf * cp) * v + (cf * st * sp - sf * cp) * w;
  v_E[2] = -st * u + sf * ct * v + cf * ct * w;
}

}  // namespace

NetFdm make_packet(const helix_VehicleState& s, const GeodeticOrigin& origin, uint32_t unix_time) noexcept {
  NetFdm p{};
  p.version = kNetFdmVersion;
  // Position: flat-earth NED about the origin -> geodetic; AGL: the FDM's height above its ground.
  const Geodetic g = ned_to_geodetic(origin, s.x_n_m, s.y_e_m, s.z_d_m);
  p.longitude = g.longitude_rad, p.latitude = g.latitude_rad, p.altitude = g.altitude_m;
  p.agl = static_cast<float>(s.height_agl_m);
  p.phi = static_cast<float>(s.phi_rad), p.theta = static_cast<float>(s.theta_rad);
  p.psi = static_cast<float>(s.psi_rad);
  // Aerodynamic angles from the body velocity (no wind on the wire: air-relative = inertial).
  const double speed = std::sqrt(s.u_mps * s.u_mps + s.v_mps * s.v_mps + s.w_mps * s.w_mps);
  p.alpha = static_cast<float>(std::atan2(s.w_mps, s.u_mps));
  p.beta = static_cast<float>(speed > 1e-6 ? std::asin(s.v_mps / speed) : 0.0);
  euler_rates(s, p.phidot, p.thetadot, p.psidot);
  // Speeds: calibrated airspeed taken as the true airspeed (low altitude), kt; velocities ft/s.
  p.vcas = static_cast<float>(s.airspeed_mps * kKnotsPerMps);
  double v_E[3];
  ned_velocity(s, v_E);
  p.v_north = static_cast<float>(v_E[0] * kFeetPerMetre);
  p.v_east = static_cast<float>(v_E[1] * kFeetPerMetre);
  p.v_down = static_cast<float>(v_E[2] * kFeetPerMetre);
  p.climb_rate = static_cast<float>(-v_E[2] * kFeetPerMetre);
  p.v_wind_body_north = static_cast<float>(s.u_mps * kFeetPerMetre);
  p.v_wind_body_east = static_cast<float>(s.v_mps * kFeetPerMetre);
  p.v_wind_body_down = static_cast<float>(s.w_mps * kFeetPerMetre);
  // Accelerations at the CG (the pilot station offset is not on the wire), ft/s^2.
  p.A_X_pilot = static_cast<float>(s.ax_mps2 * kFeetPerMetre);
  p.A_Y_pilot = static_cast<float>(s.ay_mps2 * kFeetPerMetre);
  p.A_Z_pilot = static_cast<float>(s.az_mps2 * kFeetPerMetre);
  // One running engine whose rpm is the main rotor's (FlightGear: /engines/engine[0]/rpm, which the Helix
  // model's rotors spin with); no tanks or wheels; environment.
  p.num_engines = 1;
  p.eng_state[0] = 2;  // FlightGear: 0 off, 1 cranking, 2 running
  p.rpm[0] = static_cast<float>(s.rotor_speed_radps * kRpmPerRadps);
  p.cur_time = unix_time;
  p.visibility = 20000.0f;
  return p;
}

}  // namespace helix::flightgear
