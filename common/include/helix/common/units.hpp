// Units and quantities (DESIGN.md §3): one table of unit names with exact factors to SI, used by the
// config reader for unit="..." attributes, by every command line for values like "60kt" or "3deg", and by
// the outputs that show values in such units.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace helix::units {

// The physical kind of a quantity; a unit converts only to its own kind.
enum class Kind {
  Dimensionless,
  Length,
  Mass,
  Time,
  Angle,
  AngularRate,
  Velocity,
  Area,
  Volume,
  Inertia,
  Force,
  FirstMoment,         // mass x length (blade first moment)
  RotationalStiffness, // torque per radian
  RotationalDamping,   // torque per radian per second
  Frequency,
  PerAngle,            // 1/rad (lift-curve slope)
  PerAngleSquared,     // 1/rad^2
  Density,             // kg/m^3
  Torque,              // N m (moments, torques)
  Power,               // W
  Stiffness,           // force per length (a strut's spring)
  Damping,             // force per velocity (a strut's damper)
};

struct Unit {
  std::string_view name;
  Kind kind;
  double to_si;  // value_si = value * to_si (exact factors: 0.3048 m/ft, 0.45359237 kg/lb, pi/180)
};

// The unit called `name` ("m", "ft", "kg-m^2", "deg", "1/rad", "-", ...), or nothing when unknown.
std::optional<Unit> find_unit(std::string_view name);

// `si` expressed in the unit called `name` for display (60 kt from 30.87 m/s, degrees from radians): the
// inverse of parsing, with the same factors. Throws std::invalid_argument when `name` is not in the table.
double in_unit(double si, std::string_view name);

// Every unit of one kind, for error messages ("expected one of: m, ft, in").
std::vector<std::string_view> units_of(Kind kind);

// Human name of a kind ("length", "angle", ...).
std::string_view kind_name(Kind kind);

// "8 m", "-5 deg", "1e+09 Hz": an SI value shown in the first unit of its kind (angles in degrees,
// angular rates in rad/s), for messages.
std::string format(double si, Kind kind);

// Result of parsing a quantity such as "60kt": the SI value, or an error message saying what is wrong.
struct Parsed {
  double si = 0.0;
  std::string error;  // empty on success
  bool ok() const { return error.empty(); }
};

// Parses "<number><unit>" (spaces allowed between) for a quantity of one of the given kinds. A value
// without a unit is an error unless `allow_bare` (then it is taken as SI). Accepts "inf" for infinity;
// NaN, denormals and numbers beyond the double range are errors (text.hpp parse_real).
Parsed parse_quantity(std::string_view text, std::vector<Kind> kinds, bool allow_bare = false);

// Boost.Program_options helper: parses or throws std::invalid_argument naming the option ("--rate: ...",
// whether `option` is given as "rate" or "--rate"). No range check: options.hpp quantity() adds one.
double quantity_or_throw(std::string_view option, std::string_view text, std::vector<Kind> kinds);

}  // namespace helix::units
