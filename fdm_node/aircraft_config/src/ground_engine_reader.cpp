// <ground_reactions> (contact points: strut and tyre or skid shoe, crash limits), <engine> and <drive_train>
// of <propulsion>, with their semantic checks; also read from ground_and_engines.xml for a configuration
// that leaves them empty (aircraft_config.cpp decides which file they come from).
#include "readers.hpp"

#include <cmath>
#include <numbers>
#include <set>

namespace helix::config::detail {
namespace {

using units::Kind;


// Friction coefficients of a tyre or skid shoe: 0 <= dynamic <= static, 0 <= rolling <= static.
model::ContactFrictionParams read_friction(const Ctx& ctx, const xmlNode* node, bool wheel) {
  model::ContactFrictionParams f;
  f.static_friction = quantity(ctx, node, "static_friction", Limit::FrictionCoefficient);
  f.dynamic_friction = quantity(ctx, node, "dynamic_friction", Limit::FrictionCoefficient);
  if (f.dynamic_friction > f.static_friction) {
    ctx.error(child(node, "dynamic_friction"), "dynamic_friction = " + show(f.dynamic_friction, Kind::Dimensionless) +
                                                   " must not exceed static_friction = " + show(f.static_friction, Kind::Dimensionless));
  }
  if (wheel) {
    f.rolling_friction = quantity(ctx, node, "rolling_friction", Limit::FrictionCoefficient);
    if (f.rolling_friction > f.dynamic_friction) {
      ctx.error(child(node, "rolling_friction"), "rolling_friction = " + show(f.rolling_friction, Kind::Dimensionless) +
                                                     " must not exceed dynamic_friction = " + show(f.dynamic_friction, Kind::Dimensionless));
    }
    f.brake = child(node, "brake") != nullptr;
  }
  return f;
}

// One <contact>: the location chain's end point, the strut, the tyre (wheel) or shoe (skid).
model::ContactParams read_contact(const Ctx& ctx, const xmlNode* node) {
  model::ContactParams c;
  c.name = attr(node, "name");
  c.type = attr(node, "type") == "wheel" ? model::ContactType::Wheel : model::ContactType::Skid;
  c.p_B = chain_end(ctx, node, read_locations(ctx, node)).p_BF_B;
  const xmlNode* strut = child(node, "strut");
  c.strut.spring_N_per_m = quantity(ctx, strut, "spring_coeff", Limit::StrutStiffness);
  c.strut.damping_Ns_per_m = quantity(ctx, strut, "damping_coeff", Limit::StrutDamping);
  c.strut.max_load_N = quantity(ctx, strut, "max_load", Limit::StrutMaxLoad);
  const bool wheel = c.type == model::ContactType::Wheel;
  const xmlNode* surface = child(node, wheel ? "tyre" : "shoe");
  if (surface == nullptr) {
    ctx.error(node, std::string("a contact of type=\"") + (wheel ? "wheel\" needs a <tyre>" : "skid\" needs a <shoe>") +
                        " (not a <" + (wheel ? "shoe" : "tyre") + ">)");
    return c;
  }
  c.friction = read_friction(ctx, surface, wheel);
  return c;
}

constexpr double kDeg = std::numbers::pi / 180.0;

}  // namespace

void read_ground_reactions(const Ctx& ctx, const xmlNode* node, model::GroundReactionParams& ground) {
  if (node == nullptr) return;
  const std::vector<const xmlNode*> contacts = children(node, "contact");
  if (static_cast<int>(contacts.size()) > model::kMaxContacts) {
    ctx.error(contacts[static_cast<std::size_t>(model::kMaxContacts)],
              std::to_string(contacts.size()) + " contacts exceed kMaxContacts = " + std::to_string(model::kMaxContacts));
  }
  std::set<std::string> names;
  for (const xmlNode* c : contacts) {
    if (!names.insert(attr(c, "name")).second) ctx.error(c, "duplicate contact name '" + attr(c, "name") + "'");
    ground.contacts.push_back(read_contact(ctx, c));
  }
  const xmlNode* limits = child(node, "crash_limits");
  if (limits == nullptr) {
    if (!contacts.empty()) ctx.error(node, "contacts need <crash_limits> (sink_rate, pitch, roll)");
    return;
  }
  ground.crash.sink_rate_mps = quantity(ctx, limits, "sink_rate", Limit::CrashSinkRate);
  ground.crash.pitch_rad = quantity(ctx, limits, "pitch", Limit::CrashAngle);
  ground.crash.roll_rad = quantity(ctx, limits, "roll", Limit::CrashAngle);
  for (const char* name : {"pitch", "roll"}) {
    const double v = name[0] == 'p' ? ground.crash.pitch_rad : ground.crash.roll_rad;
    if (v >= 90.0 * kDeg) ctx.error(child(limits, name), std::string(name) + " = " + show(v, Kind::Angle) + " must be below 90 deg");
  }
}

bool has_engine_data(const xmlNode* engine) { return !children(engine, "").empty(); }

void read_engines(const Ctx& ctx, const std::vector<const xmlNode*>& engines, const xmlNode* drive_train,
                  model::Params& params) {
  std::set<std::string> names;
  for (const xmlNode* n : engines) {
    if (!has_engine_data(n)) continue;  // the paper's empty <engine/>: no engine data
    model::EngineParams e;
    e.name = has_attr(n, "name") ? attr(n, "name") : "engine " + std::to_string(params.engines.size() + 1);
    if (!names.insert(e.name).second) ctx.error(n, "duplicate engine name '" + e.name + "'");
    e.max_power_W = quantity(ctx, n, "max_power", Limit::EnginePower);
    e.power_lapse_exponent = quantity(ctx, n, "power_lapse_exponent", Limit::PowerLapseExponent);
    e.idle_power_W = quantity(ctx, n, "idle_power", Limit::EngineIdlePower);
    if (e.idle_power_W >= e.max_power_W) {
      ctx.error(child(n, "idle_power"), "idle_power = " + show(e.idle_power_W, Kind::Power) + " must be below max_power = " +
                                            show(e.max_power_W, Kind::Power));
    }
    e.time_constant_s = quantity(ctx, n, "time_constant", Limit::EngineTimeConstant);
    e.inertia_kgm2 = quantity(ctx, n, "inertia", Limit::DriveInertia);
    e.gear_ratio = quantity(ctx, n, "gear_ratio", Limit::EngineGearRatio);
    params.engines.push_back(e);
  }
  if (static_cast<int>(params.engines.size()) > model::kMaxEngines) {
    ctx.error(engines.back(), std::to_string(params.engines.size()) + " engines exceed kMaxEngines = " +
                                  std::to_string(model::kMaxEngines));
  }
  // The drive train: needed with engines; the rotor speed degree of freedom needs an engine.
  if (drive_train == nullptr) {
    if (!params.engines.empty()) {
      ctx.error(engines.front(), "engines need a <drive_train rotor_speed_dof=\"true|false\"> (inertia, governor_time_constant)");
    }
    return;
  }
  model::DriveTrainParams& d = params.drive_train;
  const std::string dof = attr(drive_train, "rotor_speed_dof");
  d.rotor_speed_dof = dof == "true" || dof == "1";
  d.inertia_kgm2 = quantity(ctx, drive_train, "inertia", Limit::DriveInertia);
  d.governor_time_constant_s = quantity(ctx, drive_train, "governor_time_constant", Limit::GovernorTimeConstant);
  if (d.rotor_speed_dof && params.engines.empty()) {
    ctx.error(drive_train, "rotor_speed_dof=\"true\" needs an <engine> with data (there is none)");
  }
}

}  // namespace helix::config::detail
