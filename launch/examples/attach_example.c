/* Attaching to a session in plain C: the Cyclone DDS C API and the types idlc generates from idl/helix.idl,
 * with a reader of default QoS (best effort, keep last 1: it matches the FDM's VehicleState writer).
 *   idlc -o OUT idl/helix.idl && cc -I OUT launch/examples/attach_example.c OUT/helix.c -lddsc -o attach_c
 *   ./attach_c [COUNT] [DOMAIN]      prints COUNT VehicleStates (default 10; gives up after 30 s) */
#include <stdio.h>
#include <stdlib.h>

#include "dds/dds.h"
#include "helix.h"

int main(int argc, char** argv) {
  const int count = argc > 1 ? atoi(argv[1]) : 10;
  const dds_domainid_t domain = argc > 2 ? (dds_domainid_t)atoi(argv[2]) : DDS_DOMAIN_DEFAULT;
  const dds_entity_t participant = dds_create_participant(domain, NULL, NULL);
  if (participant < 0) {
    fprintf(stderr, "dds_create_participant: %s\n", dds_strretcode(-participant));
    return 1;
  }
  /* The topic name is the C type name, as the Helix nodes name it. */
  const dds_entity_t topic = dds_create_topic(participant, &helix_VehicleState_desc, "helix_VehicleState", NULL, NULL);
  const dds_entity_t reader = topic < 0 ? topic : dds_create_reader(participant, topic, NULL, NULL);
  if (reader < 0) {
    fprintf(stderr, "creating the VehicleState reader: %s\n", dds_strretcode(-reader));
    dds_delete(participant);
    return 1;
  }
  helix_VehicleState state;
  void* samples[1] = {&state};
  dds_sample_info_t info;
  int printed = 0;
  for (int tick = 0; printed < count && tick < 3000; ++tick) {
    while (printed < count && dds_take(reader, samples, &info, 1, 1) > 0) {
      if (!info.valid_data) continue;
      printf("vehicle %d frame %llu t=%.2f s airspeed %.1f m/s altitude %.1f m\n", (int)state.vehicle_id,
             (unsigned long long)state.frame, state.sim_time_s, state.airspeed_mps, state.altitude_m);
      ++printed;
    }
    dds_sleepfor(DDS_MSECS(10));
  }
  dds_delete(participant);
  return printed == count ? 0 : 1;
}
