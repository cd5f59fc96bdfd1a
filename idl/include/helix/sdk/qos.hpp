// QoS-profile conveniences for node authors (docs/sdk.md): the QosOptions that pair with the Helix nodes'
// writers. The profiles themselves are defined once in idl/src/qos.cpp (idl/README.md has the table).
#pragma once

#include <cstdint>

#include "helix/dds/dds.hpp"

namespace helix::sdk {

// A stream reader that does not know its writer's rate: requested deadline 5 x 1 s, which every Helix stream
// writer (deadline 5 x its period <= 5 s) satisfies. Offered deadline must be <= requested, or no match.
// History 16: take_newest_state sees every sample since its last call, so that a second writer of the vehicle
// (refused by a StateSource) cannot hide the FDM's newest sample behind its own in a one-sample cache.
inline dds::QosOptions lenient_stream_reader() noexcept { return {.period_s = 1.0, .depth = 16, .ownership_strength = 0}; }

// A stream writer publishing every `period_s`.
inline dds::QosOptions stream_writer(double period_s) noexcept {
  return {.period_s = period_s, .depth = 0, .ownership_strength = 0};
}

// Ownership strengths on PilotControls (EXCLUSIVE): the highest live writer wins; the pilot node writes 1.
inline constexpr int32_t kPilotOwnershipStrength = 1;
inline constexpr int32_t kAutopilotOwnershipStrength = 10;

// A PilotControls writer at `period_s` with the given exclusive-ownership strength.
inline dds::QosOptions controls_writer(double period_s, int32_t strength) noexcept {
  return {.period_s = period_s, .depth = 0, .ownership_strength = strength};
}

// Event topics (TrimCommand, SimControl, TrimResult, SimStatus): Profile::Event on both ends, default options.
// fdm_node publishes SimStatus every kSimStatusInterval_s of wall time (and at once after a command) unless
// its --status-interval says otherwise.
inline constexpr double kSimStatusInterval_s = 1.0;
inline constexpr dds::Profile kEventProfile = dds::Profile::Event;

// AircraftCommand (Profile::Event) keeps this many commands per vehicle on both ends, so that several sent in
// a row (an engine failure, then the governor off) all arrive.
inline constexpr int kAircraftCommandDepth = 16;
inline dds::QosOptions aircraft_command_qos() noexcept { return {.period_s = 0.01, .depth = kAircraftCommandDepth, .ownership_strength = 0}; }

}  // namespace helix::sdk
