// AircraftCommand (idl/helix.idl): engine failure and restart, governor on and off, throttle, wheel brake,
// applied to the simulation core between frames. Allocation-free.
#pragma once

#include "helix.h"
#include "sim_core.hpp"

#include <cstddef>

namespace helix::node {

// Applies `c` to `sim`; writes what was done ("engine 2 failed") or why it was refused ("engine 3: the
// configuration has 2 engines") into text[0 .. n). Returns false when refused (nothing changed then).
bool apply_aircraft_command(SimCore& sim, const helix_AircraftCommand& c, char* text, std::size_t n) noexcept;

}  // namespace helix::node
