// VehicleState (SI, NED, body axes) -> FGNetFDM v24 fields (FlightGear units: rad, ft/s, kt, ft/s^2).
#pragma once

#include <cstdint>

#include "helix.h"
#include "helix/flightgear/geodetic.hpp"
#include "helix/flightgear/net_fdm.hpp"

namespace helix::flightgear {

// Exact conversion factors: 0.3048 m/ft (international foot), 1852 m per nautical mile.
inline constexpr double kFeetPerMetre = 1.0 / 0.3048;
inline constexpr double kKnotsPerMps = 3600.0 / 1852.0;
inline constexpr double kRpmPerRadps = 60.0 / (2.0 * 3.14159265358979323846);

// Packet in HOST byte order (apply to_network_order before sending). unix_time goes to cur_time.
NetFdm make_packet(const helix_VehicleState& s, const GeodeticOrigin& origin, uint32_t unix_time) noexcept;

}  // namespace helix::flightgear
