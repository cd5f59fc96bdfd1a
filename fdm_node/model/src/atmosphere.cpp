// ISA troposphere + lower stratosphere (ICAO Doc 7488/3; ISO 2533:1975, eq. for the gradient and isothermal
// layers): T(h) = T0 + a h; p = p0 (T/T0)^(-g0/(a R)) below 11 km, p = p11 exp(-g0 (h - 11 km)/(R T11)) above.
#include "helix/model/atmosphere.hpp"

#include <algorithm>
#include <cmath>

namespace helix::model {

Atmosphere isa(double altitude_m, double temperature_offset_K) {
  const double h = std::clamp(altitude_m, kIsaBottom_m, kIsaStratosphereTop_m);
  const double g_over_R = kStandardGravity_mps2 / kIsaGasConstant_J_per_kgK;
  double T_isa = 0.0;
  double p = 0.0;
  if (h <= kIsaTropopause_m) {
    // Gradient layer: hydrostatic equation with linear temperature.
    T_isa = kIsaSeaLevelTemperature_K + kIsaLapseRate_K_per_m * h;
    p = kIsaSeaLevelPressure_Pa * std::pow(T_isa / kIsaSeaLevelTemperature_K, -g_over_R / kIsaLapseRate_K_per_m);
  } else {
    // Isothermal layer above the tropopause state (ISO 2533 Table: 216.65 K, 22632 Pa): exponential decay.
    const double T11 = kIsaSeaLevelTemperature_K + kIsaLapseRate_K_per_m * kIsaTropopause_m;
    const double p11 = kIsaSeaLevelPressure_Pa *
                       std::pow(T11 / kIsaSeaLevelTemperature_K, -g_over_R / kIsaLapseRate_K_per_m);
    T_isa = T11;
    p = p11 * std::exp(-g_over_R * (h - kIsaTropopause_m) / T11);
  }
  // Non-standard day: temperature shifted, pressure kept, density from the gas law.
  Atmosphere a;
  a.temperature_K = T_isa + temperature_offset_K;
  a.pressure_Pa = p;
  a.density_kg_m3 = p / (kIsaGasConstant_J_per_kgK * a.temperature_K);
  a.speed_of_sound_mps = std::sqrt(kIsaGamma * kIsaGasConstant_J_per_kgK * a.temperature_K);
  return a;
}

}  // namespace helix::model
