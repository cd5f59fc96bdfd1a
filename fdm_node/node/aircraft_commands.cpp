// AircraftCommand applied to the simulation core (aircraft_commands.hpp).
#include "aircraft_commands.hpp"

#include "helix/sdk/wire_enum.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>

namespace helix::node {
namespace {

// "engine 2" or "every engine" for an engine number of the command (0: every engine).
void engine_name(int engine, char* out, std::size_t n) {
  if (engine == 0) std::snprintf(out, n, "every engine");
  else std::snprintf(out, n, "engine %d", engine);
}

}  // namespace

bool apply_aircraft_command(SimCore& sim, const helix_AircraftCommand& c, char* text, std::size_t n) noexcept {
  const int engines = sim.engines_count();
  char who[32];
  engine_name(c.engine, who, sizeof who);
  // The action through its integer: a peer may send any value, which the enum type cannot hold (wire_enum.hpp).
  const std::int32_t action = sdk::wire_value(c.action);
  const bool engine_action = action == helix_ACTION_ENGINE_FAILURE || action == helix_ACTION_ENGINE_RESTART ||
                             action == helix_ACTION_THROTTLE;
  const bool governor_action = action == helix_ACTION_GOVERNOR_ON || action == helix_ACTION_GOVERNOR_OFF;
  // Engine and governor commands need engines with a torque state (the rotor speed degree of freedom), engine
  // commands one of them; values are fractions.
  if ((engine_action || governor_action) && engines == 0) {
    std::snprintf(text, n, "AircraftCommand %u: %s: the configuration has no engines with the rotor speed degree of "
                  "freedom", c.request_id, governor_action ? "governor" : who);
    return false;
  }
  if (engine_action && (c.engine < 0 || c.engine > engines)) {
    std::snprintf(text, n, "AircraftCommand %u: %s: the configuration has %d engine%s", c.request_id, who, engines,
                  engines == 1 ? "" : "s");
    return false;
  }
  if ((action == helix_ACTION_THROTTLE || action == helix_ACTION_BRAKE) &&
      !(std::isfinite(c.value) && c.value >= 0.0 && c.value <= 1.0)) {
    std::snprintf(text, n, "AircraftCommand %u: value %g must be in [0, 1]", c.request_id, c.value);
    return false;
  }
  const int index = c.engine - 1;  // -1: every engine
  switch (action) {
    case helix_ACTION_ENGINE_FAILURE:
      sim.set_engine_running(index, false);
      std::snprintf(text, n, "AircraftCommand %u: %s failed", c.request_id, who);
      return true;
    case helix_ACTION_ENGINE_RESTART:
      sim.set_engine_running(index, true);
      std::snprintf(text, n, "AircraftCommand %u: %s restarted", c.request_id, who);
      return true;
    case helix_ACTION_GOVERNOR_ON:
    case helix_ACTION_GOVERNOR_OFF:
      sim.set_governor(action == helix_ACTION_GOVERNOR_ON);
      std::snprintf(text, n, "AircraftCommand %u: governor %s", c.request_id, action == helix_ACTION_GOVERNOR_ON ? "on" : "off");
      return true;
    case helix_ACTION_THROTTLE:
      sim.set_throttle(index, c.value);
      std::snprintf(text, n, "AircraftCommand %u: throttle of %s %.2f%s", c.request_id, who, c.value,
                    sim.systems().governor_on ? " (in effect with the governor off)" : "");
      return true;
    case helix_ACTION_BRAKE:
      sim.set_brake(c.value);
      std::snprintf(text, n, "AircraftCommand %u: wheel brake %.2f", c.request_id, c.value);
      return true;
  }
  std::snprintf(text, n, "AircraftCommand %u: unknown action %d", c.request_id, static_cast<int>(action));
  return false;
}

}  // namespace helix::node
