// <tail_rotor> (propulsion), <stabilizer> and <fuselage> (aero_surfaces).
#include "readers.hpp"

#include <cmath>
#include <numbers>

namespace helix::config::detail {
namespace {

using units::Kind;

// Hub closer to the x-z plane than this has no defined "towards the plane" side (1 mm).
constexpr double kPlaneTolerance_m = 1e-3;

// <rot_speed parent="main" type="rotor" attribute="nom_rot_speed"> ratio </rot_speed>.
void resolve_speed(const Ctx& ctx, const xmlNode* node, const model::Params& params, model::TailRotorParams& t) {
  const xmlNode* rs = child(node, "rot_speed");
  t.speed_parent = attr(rs, "parent");
  t.speed_ratio = number(ctx, rs, text(rs));
  if (!check_limit(ctx, rs, "rot_speed ratio", t.speed_ratio, Limit::SpeedRatio)) t.speed_ratio = NAN;
  if (attr(rs, "type") != "rotor") ctx.error(rs, "rot_speed type = '" + attr(rs, "type") + "' must be 'rotor'");
  if (attr(rs, "attribute") != "nom_rot_speed") {
    ctx.error(rs, "rot_speed attribute = '" + attr(rs, "attribute") + "' must be 'nom_rot_speed'");
  }
  for (const model::RotorParams& r : params.rotors) {
    if (r.name == t.speed_parent) {
      t.speed_rad_s = t.speed_ratio * r.nominal_speed_rad_s;
      return;
    }
  }
  ctx.error(rs, "unknown parent rotor '" + t.speed_parent + "'");
}

// Fin blockage 1 - 0.75 S_fin / (pi R^2) (Padfield, Helicopter Flight Dynamics, 2nd ed., p. 142), S_fin from
// <blockage_factor parent="vertical_fin" type="stabilizer" attribute="area"/> or <blockage_area>.
void resolve_blockage(const Ctx& ctx, const xmlNode* node, const model::Params& params, model::TailRotorParams& t) {
  auto set = [&](const xmlNode* where, double area) {
    t.blockage_factor = 1.0 - 0.75 * area / (std::numbers::pi * t.radius_m * t.radius_m);
    if (!(t.blockage_factor > 0.0 && t.blockage_factor <= 1.0)) {
      ctx.error(where, "blockage factor = " + show(t.blockage_factor, Kind::Dimensionless) +
                           " must be in (0, 1] (fin area negative or too large for the disc)");
    }
  };
  if (const xmlNode* ba = child(node, "blockage_area")) {
    set(ba, quantity(ctx, node, "blockage_area", Limit::SurfaceArea));
    return;
  }
  const xmlNode* bf = child(node, "blockage_factor");
  if (bf == nullptr) return;
  t.blockage_parent = attr(bf, "parent");
  if (attr(bf, "type") != "stabilizer") ctx.error(bf, "blockage_factor type = '" + attr(bf, "type") + "' must be 'stabilizer'");
  if (attr(bf, "attribute") != "area") ctx.error(bf, "blockage_factor attribute = '" + attr(bf, "attribute") + "' must be 'area'");
  for (const model::StabilizerParams& s : params.stabilizers) {
    if (s.name != t.blockage_parent) continue;
    set(bf, s.area_m2);
    return;
  }
  ctx.error(bf, "unknown parent stabilizer '" + t.blockage_parent + "'");
}

// Thrust axis: the tail-rotor frame's y axis, towards the body x-z plane for a pusher, away for a tractor.
void resolve_thrust_axis(const Ctx& ctx, const xmlNode* node, model::TailRotorParams& t) {
  const double hub_y = t.frame.p_BF_B.y();
  const model::Vec3 y_axis = t.frame.R_BF.col(1);
  if (std::abs(hub_y) < kPlaneTolerance_m) {
    ctx.error(node, "hub at y = " + show(hub_y, Kind::Length) + " lies on the body x-z plane: pusher/tractor side undefined");
    return;
  }
  if (std::abs(y_axis.y()) < 1e-6) {
    ctx.error(node, "the tail-rotor frame's y axis lies in the body x-z plane: pusher/tractor side undefined");
    return;
  }
  const bool towards_plane = (y_axis.y() > 0.0) != (hub_y > 0.0);
  const bool want_towards = t.type == model::TailRotorType::Pusher;
  t.thrust_axis_B = towards_plane == want_towards ? y_axis : model::Vec3(-y_axis);
}

// Tail-rotor inflow: time constant and type.
void read_tail_inflow(const Ctx& ctx, const xmlNode* node, model::TailRotorParams& t) {
  t.inflow_time_constant_s = quantity(ctx, node, "inflow_time_constant", Limit::InflowTimeConstant, Dash::MeansSi);
  const xmlNode* it = child(node, "inflow_type");
  const std::string type = text(it);
  if (type == "quasi dynamic uniform inflow") t.quasi_dynamic_inflow = true;
  else if (type == "static uniform inflow") t.quasi_dynamic_inflow = false;
  else ctx.error(it, "unknown inflow_type '" + type + "' (expected 'quasi dynamic uniform inflow', 'static uniform inflow')");
}

}  // namespace

model::TailRotorParams read_tail_rotor(const Ctx& ctx, const xmlNode* node, const model::Params& params) {
  model::TailRotorParams t;
  t.name = attr(node, "name");
  const std::string type = attr(node, "type");
  if (type == "pusher") t.type = model::TailRotorType::Pusher;
  else if (type == "tractor") t.type = model::TailRotorType::Tractor;
  else ctx.error(node, "unknown tail rotor type '" + type + "' (expected pusher, tractor)");
  t.blades = int_attr(ctx, node, "blades", Limit::TailRotorBlades);
  // Size, speed, blockage, controls, location.
  t.radius_m = quantity(ctx, node, "radius", Limit::RotorRadius);
  t.chord_m = quantity(ctx, node, "chord", Limit::BladeChord);
  resolve_speed(ctx, node, params, t);
  resolve_blockage(ctx, node, params, t);
  t.mixing = read_mixing(ctx, child(node, "control_mixing"));
  t.frame = chain_end(ctx, node, read_locations(ctx, node));
  resolve_thrust_axis(ctx, node, t);
  // Aerodynamics.
  read_tail_inflow(ctx, node, t);
  t.lift_curve_slope_per_rad = quantity(ctx, node, "lift_curve_slope", Limit::LiftCurveSlope);
  read_tail_rotor_extras(ctx, node, params, t);
  t.wake = read_rotor_wake(ctx, node, params);
  return t;
}

model::StabilizerParams read_stabilizer(const Ctx& ctx, const xmlNode* node) {
  model::StabilizerParams s;
  s.name = attr(node, "name");
  const std::string movable = attr(node, "movable");
  s.movable = movable == "1" || movable == "true";
  s.surface_coefficients = attr(node, "coefficients") == "surface";
  // Centre-of-pressure frame: the end of the chain (location -> rotation -> centre of pressure).
  s.frame = chain_end(ctx, node, read_locations(ctx, node));
  s.area_m2 = quantity(ctx, node, "area", Limit::SurfaceArea);
  s.taper_ratio = quantity(ctx, node, "taper_ratio", Limit::TaperRatio);
  s.aspect_ratio = quantity(ctx, node, "aspect_ratio", Limit::AspectRatio);
  s.airfoil = read_airfoil(ctx, child(node, "aerodynamic"));
  return s;
}

model::FuselageParams read_fuselage(const Ctx& ctx, const xmlNode* node) {
  model::FuselageParams f;
  f.name = attr(node, "name");
  f.p_B = chain_end(ctx, node, read_locations(ctx, node)).p_BF_B;
  const std::string model = attr(node, "model");
  if (model == "data") {
    read_fuselage_data(ctx, node, f);
    return f;
  }
  if (!model.empty() && model != "flat-plate_equivalent") {
    ctx.error(node, "unknown fuselage model '" + model + "' (expected flat-plate_equivalent, data)");
    return f;
  }
  if (child(node, "f0x") == nullptr) {
    ctx.error(node, "a flat-plate_equivalent fuselage needs <f0x> <f0y> <f0z> <K> <volume>");
    return f;
  }
  // Flat-plate equivalent areas, Munk factor and volume (the paper's file writes the volume with unit "-").
  f.f0x_m2 = quantity(ctx, node, "f0x", Limit::FlatPlateArea);
  f.f0y_m2 = quantity(ctx, node, "f0y", Limit::FlatPlateArea);
  f.f0z_m2 = quantity(ctx, node, "f0z", Limit::FlatPlateArea);
  f.K = quantity(ctx, node, "K", Limit::MunkFactor);
  f.volume_m3 = quantity(ctx, node, "volume", Limit::FuselageVolume, Dash::MeansSi);
  return f;
}

}  // namespace helix::config::detail
