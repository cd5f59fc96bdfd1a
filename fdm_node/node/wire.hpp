// Conversions between the model/trim types and the wire types of idl/helix.idl. Allocation-free.
#pragma once

#include "helix.h"
#include "helix/analysis/flight_condition.hpp"
#include "helix/analysis/trim.hpp"
#include "sim_core.hpp"

#include <cstring>

namespace helix::node {

// VehicleState from a sample; every field set (no stale data).
helix_VehicleState to_wire(const VehicleSample& s, int vehicle_id) noexcept;

// TrimResult answer for request `request_id` from a trim result.
helix_TrimResult to_wire(const analysis::TrimResult& r, const model::Model& m, int vehicle_id,
                         unsigned request_id) noexcept;

// Limits of a TrimCommand accepted at reception (beyond any helicopter's envelope; the trim itself says
// when a condition inside them cannot be flown).
inline constexpr double kMaxTrimAirspeed_mps = 150.0;
inline constexpr double kMinTrimAltitude_m = -500.0;    // below sea level: Dead Sea shore
inline constexpr double kMaxTrimAltitude_m = 11000.0;   // top of the troposphere model
inline constexpr double kMaxTrackAngle_rad = 6.2831853071795865;

// Flight condition of a TrimCommand; false with `why` when a field is non-finite, out of range or not one
// of its enum's values.
bool from_wire(const helix_TrimCommand& c, analysis::FlightCondition& fc, char* why, std::size_t why_size) noexcept;

// True when the SimControl names one of the SimAction values and, without an action, one of the SimState
// values (a seek time must be finite); false with `why` otherwise.
bool valid(const helix_SimControl& c, char* why, std::size_t why_size) noexcept;

// Pilot controls of a sample (pilot units).
model::PilotControls from_wire(const helix_PilotControls& c) noexcept;

// Copies text into a fixed char array, always terminated.
template <std::size_t N>
void copy_text(char (&dst)[N], const char* src) noexcept {
  std::size_t n = 0;
  for (; n + 1 < N && src[n] != '\0'; ++n) dst[n] = src[n];
  dst[n] = '\0';
}

}  // namespace helix::node
