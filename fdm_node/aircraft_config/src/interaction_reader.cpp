// Elements beyond the paper's file: the rotor-wake interaction of tail rotors, stabilizers and fuselages,
// the power terms of main rotors (induced-power factor, ground effect, transmission loss), the fuselage data
// model (polynomials and tables), and the tail rotor's sense of rotation, delta_3 and losses.
#include "readers.hpp"

#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>

namespace helix::config::detail {
namespace {

using units::Kind;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr const char* kComponentNames[model::kFuselageComponents] = {"X", "Y", "Z", "L", "M", "N"};
constexpr const char* kAngleNames[model::kFuselageAngles] = {"alpha", "beta"};
// The range each table must cover: alpha over the whole circle, beta = atan2(v, sqrt(u^2 + w^2)) within a half.
constexpr double kAngleSpan_rad[model::kFuselageAngles] = {180.0 * kDeg, 90.0 * kDeg};

// The numbers of a whitespace-separated list, each times `factor`, each within `limit` when given (NaN and
// an error for a bad one).
std::vector<double> numbers(const Ctx& ctx, const xmlNode* node, double factor, std::optional<Limit> limit) {
  std::vector<double> out;
  std::istringstream words(text(node));
  for (std::string w; words >> w;) {
    const double v = number(ctx, node, w) * factor;
    out.push_back(!limit || check_limit(ctx, node, name_of(node), v, *limit) ? v : NAN);
  }
  return out;
}

// A fraction of power lost in the drive train (Limit::TransmissionLoss), 0 without the element.
double loss_fraction(const Ctx& ctx, const xmlNode* parent) {
  return optional_quantity(ctx, parent, "transmission_loss", Limit::TransmissionLoss, 0.0);
}

// One polynomial component: <X unit="N"> <alpha> c0 c1 ... </alpha> <beta> ... </beta> </X>.
void read_polynomial(const Ctx& ctx, const xmlNode* node, int c, model::FuselageParams& f) {
  const Limit limit = c < model::kFuselageL ? Limit::FuselageForceCoefficient : Limit::FuselageMomentCoefficient;
  const double factor = unit_factor(ctx, node, spec(limit).kind);
  for (int g = 0; g < model::kFuselageAngles; ++g) {
    const xmlNode* list = child(node, kAngleNames[g]);
    if (list != nullptr) f.polynomial[c][g] = numbers(ctx, list, factor, limit);
  }
}

// One angle table: pairs (angle, coefficient), angles strictly increasing and covering the variable's range.
model::AngleTable read_table(const Ctx& ctx, const xmlNode* node, int g) {
  model::AngleTable t;
  const double factor = unit_factor(ctx, node, Kind::Angle);
  const std::vector<double> v = numbers(ctx, node, 1.0, std::nullopt);
  if (v.size() < 4 || v.size() % 2 != 0) {
    ctx.error(node, "table has " + std::to_string(v.size()) + " numbers: expected (angle, coefficient) pairs, at least two");
    return t;
  }
  for (std::size_t i = 0; i < v.size(); i += 2) {
    const double angle = v[i] * factor;
    t.angle_rad.push_back(check_limit(ctx, node, "angle", angle, Limit::TableAngle) ? angle : NAN);
    t.value.push_back(check_limit(ctx, node, "coefficient", v[i + 1], Limit::TableCoefficient) ? v[i + 1] : NAN);
  }
  for (std::size_t i = 1; i < t.angle_rad.size(); ++i) {
    if (!(t.angle_rad[i] > t.angle_rad[i - 1]) && !std::isnan(t.angle_rad[i]) && !std::isnan(t.angle_rad[i - 1])) {
      ctx.error(node, std::string("angles must increase strictly: ") + show(t.angle_rad[i], Kind::Angle) +
                          " follows " + show(t.angle_rad[i - 1], Kind::Angle));
      return t;
    }
  }
  const double span = kAngleSpan_rad[g];
  if (t.angle_rad.front() > -span || t.angle_rad.back() < span) {
    ctx.error(node, std::string("table over ") + show(t.angle_rad.front(), Kind::Angle) + " .. " +
                        show(t.angle_rad.back(), Kind::Angle) + " must cover " + kAngleNames[g] + " from " +
                        show(-span, Kind::Angle) + " to " + show(span, Kind::Angle));
  }
  return t;
}

// <polynomials>: reference speed and density, limit, components.
void read_polynomials(const Ctx& ctx, const xmlNode* node, model::FuselageParams& f) {
  const double v_ref = quantity(ctx, node, "reference_speed", Limit::ReferenceSpeed);
  const double rho_ref = quantity(ctx, node, "reference_density", Limit::AirDensity);
  f.reference_dynamic_pressure_Pa = 0.5 * rho_ref * v_ref * v_ref;
  f.polynomial_limit_rad = quantity(ctx, node, "limit", Limit::PolynomialLimit);
  for (int c = 0; c < model::kFuselageComponents; ++c) {
    if (const xmlNode* n = child(node, kComponentNames[c])) read_polynomial(ctx, n, c, f);
  }
  f.has_polynomials = true;
}

// <tables>: reference areas and length, components.
void read_tables(const Ctx& ctx, const xmlNode* node, model::FuselageParams& f) {
  f.plan_area_m2 = quantity(ctx, node, "plan_area", Limit::ReferenceArea);
  f.side_area_m2 = quantity(ctx, node, "side_area", Limit::ReferenceArea);
  f.length_m = quantity(ctx, node, "length", Limit::ReferenceLength);
  for (int c = 0; c < model::kFuselageComponents; ++c) {
    const xmlNode* n = child(node, kComponentNames[c]);
    if (n == nullptr) continue;
    for (int g = 0; g < model::kFuselageAngles; ++g) {
      if (const xmlNode* t = child(n, kAngleNames[g])) f.table[c][g] = read_table(ctx, t, g);
    }
  }
  f.has_tables = true;
}

}  // namespace

model::RotorWakeInteraction read_rotor_wake(const Ctx& ctx, const xmlNode* component, const model::Params& params) {
  model::RotorWakeInteraction w;
  const xmlNode* node = child(component, "rotor_wake");
  if (node == nullptr) return w;
  const std::string rotor = attr(node, "rotor");
  w.rotor = -1;
  for (std::size_t i = 0; i < params.rotors.size(); ++i) {
    if (params.rotors[i].name == rotor) w.rotor = static_cast<int>(i);
  }
  if (w.rotor < 0) {
    ctx.error(node, "rotor_wake of unknown rotor '" + rotor + "'");
    w.rotor = 0;
    return w;
  }
  w.edge_width_m = quantity(ctx, node, "edge_width", Limit::WakeEdgeWidth);
  const double radius = params.rotors[static_cast<std::size_t>(w.rotor)].radius_m;
  if (std::isnan(w.edge_width_m)) return w;
  if (w.edge_width_m > radius) {
    ctx.error(child(node, "edge_width"), "edge_width = " + show(w.edge_width_m, Kind::Length) +
                                             " must be at most the rotor radius " + show(radius, Kind::Length));
    return w;
  }
  w.enabled = true;
  return w;
}

void read_rotor_power(const Ctx& ctx, const xmlNode* node, model::RotorParams& r) {
  r.induced_power_factor = optional_quantity(ctx, node, "induced_power_factor", Limit::InducedPowerFactor, 1.0);
  if (const xmlNode* ge = child(node, "ground_effect")) {
    r.ground_effect = attr(ge, "model") == "cheeseman_bennett" ? model::GroundEffectModel::CheesemanBennett
                                                               : model::GroundEffectModel::None;
  }
  r.transmission_loss = loss_fraction(ctx, node);
}

void read_fuselage_data(const Ctx& ctx, const xmlNode* node, model::FuselageParams& f) {
  f.model = model::FuselageModel::Data;
  const xmlNode* poly = child(node, "polynomials");
  const xmlNode* tables = child(node, "tables");
  if (poly != nullptr) read_polynomials(ctx, poly, f);
  if (tables != nullptr) read_tables(ctx, tables, f);
  if (poly == nullptr && tables == nullptr) ctx.error(node, "model=\"data\" needs <polynomials>, <tables> or both");
  if (poly != nullptr && tables == nullptr) {
    ctx.error(poly, "polynomials hold only within their limit: give <tables> for the angles beyond it");
  }
  if (poly != nullptr && tables != nullptr) {
    f.blend_width_rad = quantity(ctx, node, "blend_width", Limit::BlendWidth);
  }
}

void read_tail_rotor_extras(const Ctx& ctx, const xmlNode* node, const model::Params& params, model::TailRotorParams& t) {
  // Profile drag: the file's, else the speed parent's blade cd0.
  if (child(node, "cd0") != nullptr) {
    t.profile_drag_cd0 = quantity(ctx, node, "cd0", Limit::ProfileDrag);
  } else {
    for (const model::RotorParams& r : params.rotors) {
      if (r.name != t.speed_parent) continue;
      t.profile_drag_cd0 = r.blade.airfoil.cd0;
      ctx.note("tail rotor '" + t.name + "': no <cd0>, profile drag cd0 = " + show(t.profile_drag_cd0, Kind::Dimensionless) +
               " of the blade of rotor '" + r.name + "'");
    }
  }
  // delta_3 with the blade flap inertia, both or neither.
  const xmlNode* d3 = child(node, "pitch_flap_coupling");
  const xmlNode* inertia = child(node, "blade_flap_inertia");
  if ((d3 == nullptr) != (inertia == nullptr)) {
    ctx.error(d3 ? d3 : inertia, "pitch_flap_coupling needs blade_flap_inertia (the coning it couples depends on the Lock number)");
  } else if (d3 != nullptr) {
    // delta_3 beyond 75 deg makes tan(delta_3) (the pitch change per flap) meaningless for a real hub.
    t.pitch_flap_coupling_rad = quantity(ctx, node, "pitch_flap_coupling", Limit::PitchFlapCoupling);
    t.blade_flap_inertia_kgm2 = quantity(ctx, node, "blade_flap_inertia", Limit::BladeFlapInertia);
  }
  t.transmission_loss = loss_fraction(ctx, node);
  // Sense of rotation: the angular velocity along +/- the thrust axis such that the top blade moves as named.
  if (!has_attr(node, "rot_dir")) {
    ctx.note("tail rotor '" + t.name + "': no rot_dir, its torque reaction is not applied to the body");
    return;
  }
  const bool top_aft = attr(node, "rot_dir") == "top_aft";
  t.rotation = top_aft ? model::TailRotorRotation::TopAft : model::TailRotorRotation::TopForward;
  // Velocity of the top point (-z) for a rotation about a: a x (-z); its x component says forward or aft.
  const double fwd = t.thrust_axis_B.cross(-model::Vec3::UnitZ()).x();
  if (std::abs(fwd) < 1e-6) {
    ctx.error(node, "rot_dir = '" + attr(node, "rot_dir") + "': the tail rotor's axis has no top blade moving fore or aft");
    return;
  }
  t.rotation_axis_B = ((fwd < 0.0) == top_aft) ? t.thrust_axis_B : model::Vec3(-t.thrust_axis_B);
}

}  // namespace helix::config::detail
