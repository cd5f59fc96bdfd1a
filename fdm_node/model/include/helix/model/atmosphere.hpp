// International Standard Atmosphere: troposphere and lower stratosphere (ICAO Doc 7488/3, ISO 2533:1975),
// geopotential altitude, with an optional temperature offset for non-standard days.
#pragma once

namespace helix::model {

struct Atmosphere {
  double density_kg_m3 = 0.0;
  double temperature_K = 0.0;
  double pressure_Pa = 0.0;
  double speed_of_sound_mps = 0.0;
};

// ISA constants (ICAO Doc 7488/3 Table A, ISO 2533).
inline constexpr double kIsaSeaLevelTemperature_K = 288.15;
inline constexpr double kIsaSeaLevelPressure_Pa = 101325.0;
inline constexpr double kIsaSeaLevelDensity_kg_m3 = 1.225;
inline constexpr double kIsaLapseRate_K_per_m = -0.0065;  // troposphere, 0..11 km
inline constexpr double kIsaBottom_m = -5000.0;         // ISO 2533 tabulates from -5 km
inline constexpr double kIsaTropopause_m = 11000.0;
inline constexpr double kIsaStratosphereTop_m = 20000.0;  // isothermal layer 11..20 km
inline constexpr double kIsaGasConstant_J_per_kgK = 287.05287;
inline constexpr double kIsaGamma = 1.4;
inline constexpr double kStandardGravity_mps2 = 9.80665;

// ISA state at geopotential altitude `altitude_m` (clamped to [kIsaBottom_m, kIsaStratosphereTop_m] =
// [-5 km, 20 km], the validity range of the two layers implemented; the command lines refuse altitudes
// outside it instead of relying on the clamp). The offset shifts the temperature at every altitude, pressure stays the ISA pressure
// (the usual "ISA + dT" convention), density follows from the gas law.
Atmosphere isa(double altitude_m, double temperature_offset_K = 0.0);

}  // namespace helix::model
