// <mass_balance> and <metrics>. Mass: the base inertia (aircraft sign convention, Padfield 2nd ed. §3.A:
// J = [[Ixx,-Ixy,-Ixz],[-Ixy,Iyy,-Iyz],[-Ixz,-Iyz,Izz]], products Ixz = integral of x z dm) is about the
// base CG (cg_origin); every <pointmass> is a particle that adds mass, moves the CG and adds inertia.
// The total inertia about the new CG follows the parallel-axis theorem in tensor form
// (Goldstein, Classical Mechanics, 3rd ed., eq. 5.17): J_C = sum_k [J_k + m_k (|d_k|^2 1 - d_k d_k^T)],
// d_k = p_k - p_C.
#include "readers.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <cstdio>
#include <limits>

namespace helix::config::detail {
namespace {

using units::Kind;

// Relative slack on the triangle inequality of the principal moments: a planar body sits exactly on the
// boundary (I3 = I1 + I2) and must not be rejected by round-off.
constexpr double kTriangleSlack = 1e-12;

// The tensor J about a point for a particle of mass m at offset d from it.
model::Mat3 particle_inertia(double m, const model::Vec3& d) {
  return m * (d.squaredNorm() * model::Mat3::Identity() - d * d.transpose());
}

// Positive principal moments satisfying the triangle inequality (a real mass distribution).
void check_inertia(const Ctx& ctx, const xmlNode* where, const model::Mat3& J) {
  if (!J.allFinite()) return;
  const Eigen::SelfAdjointEigenSolver<model::Mat3> eig(J);
  const model::Vec3 I = eig.eigenvalues();  // ascending
  char text[160];
  std::snprintf(text, sizeof text, "principal moments of inertia %g, %g, %g kg-m^2", I[0], I[1], I[2]);
  if (I[0] <= 0.0) {
    ctx.error(where, std::string(text) + " must all be positive");
  } else if (I[0] + I[1] < I[2] * (1.0 - kTriangleSlack)) {
    ctx.error(where, std::string(text) + " violate the triangle inequality I1 + I2 >= I3");
  }
}

// The base inertia tensor J from the six <ixx>..<iyz> elements.
model::Mat3 read_tensor(const Ctx& ctx, const xmlNode* mb) {
  const double ixx = quantity(ctx, mb, "ixx", Limit::MomentOfInertia);
  const double iyy = quantity(ctx, mb, "iyy", Limit::MomentOfInertia);
  const double izz = quantity(ctx, mb, "izz", Limit::MomentOfInertia);
  const double ixy = quantity(ctx, mb, "ixy", Limit::ProductOfInertia);
  const double ixz = quantity(ctx, mb, "ixz", Limit::ProductOfInertia);
  const double iyz = quantity(ctx, mb, "iyz", Limit::ProductOfInertia);
  model::Mat3 J;
  J << ixx, -ixy, -ixz, -ixy, iyy, -iyz, -ixz, -iyz, izz;
  return J;
}

// A mass element (positive, within Limit::Mass).
double positive_mass(const Ctx& ctx, const xmlNode* parent) { return quantity(ctx, parent, "mass", Limit::Mass); }

// The span a pilot control range must have, as a fraction of its kind's limit: the trim's variable scale
// is a quarter of the span and its finite-difference step 1e-5 of that (trim.cpp), which must stay far
// above round-off (a denormal span made it underflow to zero).
constexpr double kMinControlSpan = 1e-3;

// One pilot control range, min < max, within its kind's limit, spanning at least kMinControlSpan of it.
model::Range read_range(const Ctx& ctx, const xmlNode* control) {
  const xmlNode* range = child(control, "range");
  if (range == nullptr) {
    ctx.error(control, "missing <range>");
    return {};
  }
  // Pilot controls are normalised ("-"), or an angle or a stick travel.
  double factor = 1.0;
  Limit limit = Limit::ControlUnits;
  const std::string unit_name = attr(range, "unit");
  const auto unit = units::find_unit(unit_name);
  if (has_attr(range, "unit") && (!unit || (unit->kind != Kind::Dimensionless && unit->kind != Kind::Angle &&
                                            unit->kind != Kind::Length))) {
    ctx.error(range, "unit '" + unit_name + "' of a control range must be '-', an angle or a length");
    factor = std::numeric_limits<double>::quiet_NaN();
  } else if (unit) {
    factor = unit->to_si;
    limit = unit->kind == Kind::Angle ? Limit::ControlAngle : unit->kind == Kind::Length ? Limit::ControlTravel : limit;
  }
  model::Range r{number(ctx, child(range, "min"), text(child(range, "min"))) * factor,
                 number(ctx, child(range, "max"), text(child(range, "max"))) * factor};
  if (!check_limit(ctx, child(range, "min"), "range min", r.min, limit)) r.min = std::numeric_limits<double>::quiet_NaN();
  if (!check_limit(ctx, child(range, "max"), "range max", r.max, limit)) r.max = std::numeric_limits<double>::quiet_NaN();
  const LimitSpec& s = spec(limit);
  const double min_span = kMinControlSpan * (s.max - s.min);
  if (r.min >= r.max) {
    ctx.error(range, "range min = " + show(r.min, s.kind) + " must be smaller than max = " + show(r.max, s.kind));
  } else if (r.max - r.min < min_span) {
    ctx.error(range, "range min = " + show(r.min, s.kind) + " to max = " + show(r.max, s.kind) + " spans less than " +
                         show(min_span, s.kind) + " (1/1000 of the range of a " + std::string(s.quantity) + ": " +
                         describe(s) + ")");
  }
  return r;
}

}  // namespace

void read_mass(const Ctx& ctx, const xmlNode* mb, model::MassParams& mass) {
  // Base mass, CG and inertia about the base CG, as read.
  mass.base_inertia_kgm2 = read_tensor(ctx, mb);
  check_inertia(ctx, child(mb, "ixx"), mass.base_inertia_kgm2);
  mass.base_mass_kg = positive_mass(ctx, mb);
  mass.base_cg_B = chain_end(ctx, mb, read_locations(ctx, mb)).p_BF_B;
  // Point masses: particles.
  for (const xmlNode* pm : children(mb, "pointmass")) {
    model::PointMass p{attr(pm, "name"), positive_mass(ctx, pm), chain_end(ctx, pm, read_locations(ctx, pm)).p_BF_B};
    mass.point_masses.push_back(p);
  }
  // Total mass and CG (mass-weighted mean position).
  mass.mass_kg = mass.base_mass_kg;
  model::Vec3 moment = mass.base_mass_kg * mass.base_cg_B;
  for (const model::PointMass& p : mass.point_masses) {
    mass.mass_kg += p.mass_kg;
    moment += p.mass_kg * p.p_B;
  }
  mass.cg_B = moment / mass.mass_kg;
  // Inertia about the new CG: parallel-axis theorem for the base body and every particle.
  mass.inertia_kgm2 = mass.base_inertia_kgm2 + particle_inertia(mass.base_mass_kg, mass.base_cg_B - mass.cg_B);
  for (const model::PointMass& p : mass.point_masses) {
    mass.inertia_kgm2 += particle_inertia(p.mass_kg, p.p_B - mass.cg_B);
  }
}

void read_metrics(const Ctx& ctx, const xmlNode* metrics, model::Params& params) {
  params.eyepoint_B = chain_end(ctx, metrics, read_locations(ctx, metrics)).p_BF_B;
  // The four pilot controls, each exactly once.
  struct Slot {
    const char* name;
    model::Range* range;
    int seen = 0;
  };
  Slot slots[] = {{"pilot_collective", &params.controls.collective},
                  {"pilot_lateral_cyclic", &params.controls.lateral_cyclic},
                  {"pilot_longitudinal_cyclic", &params.controls.longitudinal_cyclic},
                  {"pilot_pedal", &params.controls.pedal}};
  for (const xmlNode* control : children(metrics, "control")) {
    const std::string name = attr(control, "name");
    bool known = false;
    for (Slot& s : slots) {
      if (name != s.name) continue;
      known = true;
      if (++s.seen > 1) ctx.error(control, "duplicate control '" + name + "'");
      *s.range = read_range(ctx, control);
    }
    if (!known) ctx.error(control, "unknown control '" + name + "'");
  }
  for (const Slot& s : slots) {
    if (s.seen == 0) ctx.error(metrics, std::string("missing <control name=\"") + s.name + "\">");
  }
}

}  // namespace helix::config::detail
