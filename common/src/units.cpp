// Unit table and quantity parser. Factors are exact definitions (NIST SP 811 appendix B):
// ft = 0.3048 m, in = 0.0254 m, lb = 0.45359237 kg, lbf = lb x g_n (g_n = 9.80665 m/s^2),
// slug = lbf s^2/ft, kt = 1852/3600 m/s, deg = pi/180 rad, rpm = 2 pi/60 rad/s, hp = 550 ft lbf/s.
#include "helix/common/units.hpp"

#include "helix/common/text.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

namespace helix::units {
namespace {

constexpr double kFt = 0.3048;
constexpr double kIn = 0.0254;
constexpr double kLb = 0.45359237;
constexpr double kGn = 9.80665;
constexpr double kLbf = kLb * kGn;
constexpr double kSlug = kLbf / kFt;  // lbf s^2 / ft
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kKt = 1852.0 / 3600.0;
constexpr double kRpm = 2.0 * std::numbers::pi / 60.0;

constexpr std::array kUnits{
    Unit{"-", Kind::Dimensionless, 1.0},
    Unit{"m", Kind::Length, 1.0},
    Unit{"ft", Kind::Length, kFt},
    Unit{"in", Kind::Length, kIn},
    Unit{"km", Kind::Length, 1000.0},
    Unit{"nmi", Kind::Length, 1852.0},
    Unit{"kg", Kind::Mass, 1.0},
    Unit{"lb", Kind::Mass, kLb},
    Unit{"slug", Kind::Mass, kSlug},
    Unit{"s", Kind::Time, 1.0},
    Unit{"sec", Kind::Time, 1.0},
    Unit{"ms", Kind::Time, 1e-3},
    Unit{"us", Kind::Time, 1e-6},
    Unit{"min", Kind::Time, 60.0},
    Unit{"rad", Kind::Angle, 1.0},
    Unit{"deg", Kind::Angle, kDeg},
    Unit{"rad/sec", Kind::AngularRate, 1.0},
    Unit{"rad/s", Kind::AngularRate, 1.0},
    Unit{"deg/sec", Kind::AngularRate, kDeg},
    Unit{"deg/s", Kind::AngularRate, kDeg},
    Unit{"rpm", Kind::AngularRate, kRpm},
    Unit{"m/s", Kind::Velocity, 1.0},
    Unit{"m/sec", Kind::Velocity, 1.0},
    Unit{"ft/s", Kind::Velocity, kFt},
    Unit{"ft/sec", Kind::Velocity, kFt},
    Unit{"ft/min", Kind::Velocity, kFt / 60.0},
    Unit{"kt", Kind::Velocity, kKt},
    Unit{"kts", Kind::Velocity, kKt},
    Unit{"km/h", Kind::Velocity, 1000.0 / 3600.0},
    Unit{"m^2", Kind::Area, 1.0},
    Unit{"ft^2", Kind::Area, kFt * kFt},
    Unit{"m^3", Kind::Volume, 1.0},
    Unit{"ft^3", Kind::Volume, kFt * kFt * kFt},
    Unit{"kg-m^2", Kind::Inertia, 1.0},
    Unit{"slug-ft^2", Kind::Inertia, kSlug * kFt * kFt},
    Unit{"N", Kind::Force, 1.0},
    Unit{"lbf", Kind::Force, kLbf},
    Unit{"kg-m", Kind::FirstMoment, 1.0},
    Unit{"slug-ft", Kind::FirstMoment, kSlug * kFt},
    Unit{"N-m/rad", Kind::RotationalStiffness, 1.0},
    Unit{"ft-lbf/rad", Kind::RotationalStiffness, kFt * kLbf},
    Unit{"N-m-s/rad", Kind::RotationalDamping, 1.0},
    Unit{"ft-lbf-s/rad", Kind::RotationalDamping, kFt * kLbf},
    Unit{"Hz", Kind::Frequency, 1.0},
    Unit{"kHz", Kind::Frequency, 1000.0},
    Unit{"1/rad", Kind::PerAngle, 1.0},
    Unit{"1/deg", Kind::PerAngle, 1.0 / kDeg},
    Unit{"1/rad^2", Kind::PerAngleSquared, 1.0},
    Unit{"1/deg^2", Kind::PerAngleSquared, 1.0 / (kDeg * kDeg)},
    Unit{"kg/m^3", Kind::Density, 1.0},
    Unit{"slug/ft^3", Kind::Density, kSlug / (kFt * kFt * kFt)},
    Unit{"N-m", Kind::Torque, 1.0},
    Unit{"ft-lbf", Kind::Torque, kFt * kLbf},
    Unit{"W", Kind::Power, 1.0},
    Unit{"kW", Kind::Power, 1000.0},
    Unit{"hp", Kind::Power, 550.0 * kFt * kLbf},
    Unit{"N/m", Kind::Stiffness, 1.0},
    Unit{"kN/m", Kind::Stiffness, 1000.0},
    Unit{"lbf/ft", Kind::Stiffness, kLbf / kFt},
    Unit{"lbf/in", Kind::Stiffness, kLbf / kIn},
    Unit{"N-s/m", Kind::Damping, 1.0},
    Unit{"lbf-s/ft", Kind::Damping, kLbf / kFt},
};

constexpr std::array<std::string_view, 22> kKindNames{
    "dimensionless", "length", "mass", "time", "angle", "angular rate", "velocity", "area", "volume",
    "inertia", "force", "first moment", "rotational stiffness", "rotational damping", "frequency",
    "per angle", "per angle squared", "density", "torque", "power", "stiffness", "damping"};

// 'text' in quotes (built by append: GCC 12 warns -Wrestrict on literal + std::string).
std::string quoted(std::string_view text) {
  std::string out;
  out.append("'").append(text::abbreviate(text)).append("'");
  return out;
}

std::string kinds_text(const std::vector<Kind>& kinds) {
  std::string text;
  for (Kind k : kinds) {
    for (std::string_view u : units_of(k)) {
      if (u == "-") continue;
      if (!text.empty()) text += ", ";
      text += u;
    }
  }
  return text;
}

}  // namespace

std::optional<Unit> find_unit(std::string_view name) {
  for (const Unit& u : kUnits) {
    if (u.name == name) return u;
  }
  return std::nullopt;
}

double in_unit(double si, std::string_view name) {
  const auto unit = find_unit(name);
  if (!unit) throw std::invalid_argument("unknown unit '" + std::string(name) + "'");
  return si / unit->to_si;
}

std::vector<std::string_view> units_of(Kind kind) {
  std::vector<std::string_view> names;
  for (const Unit& u : kUnits) {
    if (u.kind == kind) names.push_back(u.name);
  }
  return names;
}

std::string_view kind_name(Kind kind) { return kKindNames[static_cast<std::size_t>(kind)]; }

Parsed parse_quantity(std::string_view text, std::vector<Kind> kinds, bool allow_bare) {
  const std::string_view s = text::trim(text);
  // Split the leading number from the unit; the number itself must be finite and normal (or "inf").
  std::size_t split = 0;
  double value = 0.0;
  if (s.starts_with("inf")) {
    value = INFINITY;
    split = 3;
  } else {
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec == std::errc::invalid_argument) return {0.0, quoted(text) + " does not start with a number"};
    split = static_cast<std::size_t>(end - s.data());
    const text::Number n = text::parse_real(s.substr(0, split));
    if (!n.ok()) return {0.0, n.error};
    value = n.value;
  }
  const std::string_view unit_name = text::trim(s.substr(split));
  if (unit_name.empty()) {
    if (allow_bare) return {value, ""};
    return {0.0, quoted(text) + " has no unit (expected one of: " + kinds_text(kinds) + ")"};
  }
  const auto unit = find_unit(unit_name);
  if (!unit) {
    return {0.0, quoted(text) + ": unknown unit '" + text::abbreviate(unit_name) +
                     "' (expected one of: " + kinds_text(kinds) + ")"};
  }
  for (Kind k : kinds) {
    if (unit->kind == k) return {value * unit->to_si, ""};
  }
  return {0.0, quoted(text) + ": unit '" + std::string(unit_name) + "' is a " +
                   std::string(kind_name(unit->kind)) + ", expected one of: " + kinds_text(kinds)};
}

std::string format(double si, Kind kind) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%g", kind == Kind::Angle ? si / kDeg : si);
  std::string out = buffer;
  if (kind == Kind::Angle) return out.append(" deg");
  if (kind == Kind::AngularRate) return out.append(" rad/s");
  const auto names = units_of(kind);
  if (kind != Kind::Dimensionless && !names.empty()) out.append(" ").append(names.front());
  return out;
}

double quantity_or_throw(std::string_view option, std::string_view text, std::vector<Kind> kinds) {
  const Parsed p = parse_quantity(text, std::move(kinds));
  while (option.starts_with('-')) option.remove_prefix(1);
  if (!p.ok()) throw std::invalid_argument("--" + std::string(option) + ": " + p.error);
  return p.si;
}

}  // namespace helix::units
