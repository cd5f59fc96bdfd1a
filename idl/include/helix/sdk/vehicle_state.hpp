// Reading VehicleState as a node author (docs/sdk.md): the newest sample of one vehicle among everything
// the reader holds now (other vehicles' samples, and older ones of this vehicle, are taken and dropped).
#pragma once

#include "helix/dds/dds.hpp"

namespace helix::sdk {

// Takes every sample available now; `out` receives the newest (highest frame) of `vehicle_id`. Returns
// whether there was one (`out` is unchanged otherwise).
inline bool take_newest_state(dds::Reader<helix_VehicleState>& reader, int vehicle_id, helix_VehicleState& out) {
  helix_VehicleState batch[16];
  bool found = false;
  for (int n = 16; n == 16;) {
    n = reader.take(batch, 16);
    for (int i = 0; i < n; ++i) {
      if (batch[i].vehicle_id == vehicle_id && (!found || batch[i].frame >= out.frame)) out = batch[i], found = true;
    }
  }
  return found;
}

}  // namespace helix::sdk
