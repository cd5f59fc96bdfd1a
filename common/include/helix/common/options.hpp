// Range-checked command-line values, shared by every binary: a quantity option is parsed with its unit
// (units.hpp), then checked against the admissible range of its kind, stated once below. Every failure is
// one std::invalid_argument "--option: message" that the programs print on one line before exiting 2.
#pragma once

#include "helix/common/units.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace helix::options {

// The admissible SI values of one option: [min, max] (bounds excluded where flagged), plus 0 where zero
// means "off" (a duration of 0 s: until SIGINT) and +inf where infinity is meaningful (a straight turn).
struct Range {
  units::Kind kind;
  double min;
  double max;
  bool zero_means_off = false;
  bool infinity_allowed = false;
  bool min_excluded = false;
  bool max_excluded = false;
};

using units::Kind;

// Frame, publication and logging rates: 1 Hz (a slower "real-time" loop is a script, not a stream) to
// 10 kHz (0.1 ms frames, the finest the nodes' absolute-time sleeps hold on a desktop kernel).
inline constexpr Range kRate{Kind::Frequency, 1.0, 1e4};
// Wall-clock run time of a node or a session: 0 = until SIGINT/SIGTERM, else 1 ms to 1e6 s (11.6 days).
inline constexpr Range kRunDuration{Kind::Time, 1e-3, 1e6, true};
// Offline simulated time (helix-analyze simulate): up to one day of flight.
inline constexpr Range kSimulatedDuration{Kind::Time, 0.0, 86400.0};
// RK4 integration steps: 1 us to 1 s; the stability check at the trim (step_stability.hpp) narrows it.
inline constexpr Range kIntegrationStep{Kind::Time, 1e-6, 1.0};
// Status and report periods: 10 ms to 1 h.
inline constexpr Range kReportInterval{Kind::Time, 0.01, 3600.0};
// Airspeeds: 0 to 150 m/s (292 kt, beyond any helicopter's never-exceed speed).
inline constexpr Range kAirspeed{Kind::Velocity, 0.0, 150.0};
// Flight-path angle: strictly between -90 deg and 90 deg (the helical-turn kinematics divide by cos).
inline constexpr Range kFlightPathAngle{Kind::Angle, -1.5707963267948966, 1.5707963267948966, false, false, true, true};
// Turn radius: 1 m upwards, inf = straight flight.
inline constexpr Range kTurnRadius{Kind::Length, 1.0, 1e7, false, true};
// Heading-like angles (track angle, longitude): -180 deg to 180 deg.
inline constexpr Range kHalfTurnAngle{Kind::Angle, -3.141592653589793, 3.141592653589793};
// Integer ranges.
struct IntRange {
  std::int64_t min;
  std::int64_t max;
};
// DDS domain ids: 0 to 232 (the RTPS port mapping's limit with the default port parameters).
inline constexpr IntRange kDomainId{0, 232};
// Vehicle, source ids and ownership strengths: the non-negative int32 range of the wire types.
inline constexpr IntRange kWireId{0, 2147483647};

// "--rate" for `option` given as "rate", "--rate" (or with any number of dashes).
std::string option_name(std::string_view option);

// The range as text for messages: "1 Hz to 10000 Hz", "0 s (off) or 0.001 s to 1e+06 s".
std::string describe(const Range& range);

// Whether the SI value lies in the range.
bool contains(const Range& range, double si);

// The SI value of `text` for a quantity option, within `range` (the unit must be of range.kind, or of
// one of `other_kinds`; "inf" needs none where the range allows infinity); throws std::invalid_argument("--option: 'text' = 1e+09 Hz is outside 1 Hz to
// 10000 Hz").
double quantity(std::string_view option, std::string_view text, const Range& range,
                std::vector<Kind> other_kinds = {});

// A plain number option (no unit) within `range`.
double number(std::string_view option, double value, const Range& range);

// An integer option within `range`.
std::int64_t integer(std::string_view option, std::int64_t value, const IntRange& range);

// Throws std::invalid_argument("--option: message").
[[noreturn]] void fail(std::string_view option, const std::string& message);

}  // namespace helix::options
