<?xml version="1.0" encoding="utf-8"?>
<!-- Permissions of the Helix identities (OMG DDS Security 1.1, section 9.4.1.3), signed by the permissions CA
     (make-test-pki does it). One grant per identity, bound to the subject name of its certificate: only the
     pilot and the autopilot may write PilotControls; anything not allowed is denied. README.md beside this file. -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <!-- the flight model: publishes the state and the answers, reads the pilots and the commands (and VehicleState, to see a second writer) -->
    <grant name="fdm">
      <subject_name>CN=helix fdm,O=Helix test PKI</subject_name>
      <validity>
        <not_before>2020-01-01T00:00:00</not_before>
        <not_after>2100-01-01T00:00:00</not_after>
      </validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>230</max></id_range></domains>
        <publish>
          <topics>
            <topic>helix_VehicleState</topic>
            <topic>helix_TrimResult</topic>
            <topic>helix_SimStatus</topic>
          </topics>
        </publish>
        <subscribe>
          <topics>
            <topic>helix_PilotControls</topic>
            <topic>helix_TrimCommand</topic>
            <topic>helix_SimControl</topic>
            <topic>helix_AircraftCommand</topic>
            <topic>helix_VehicleState</topic>
          </topics>
        </subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
    <!-- pilot_input_node: the only writer of PilotControls besides the autopilot -->
    <grant name="pilot">
      <subject_name>CN=helix pilot,O=Helix test PKI</subject_name>
      <validity>
        <not_before>2020-01-01T00:00:00</not_before>
        <not_after>2100-01-01T00:00:00</not_after>
      </validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>230</max></id_range></domains>
        <publish>
          <topics>
            <topic>helix_PilotControls</topic>
            <topic>helix_AircraftCommand</topic>
          </topics>
        </publish>
        <subscribe>
          <topics>
            <topic>helix_TrimResult</topic>
            <topic>helix_VehicleState</topic>
            <topic>helix_SimStatus</topic>
          </topics>
        </subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
    <!-- autopilot_node: writes PilotControls with a higher ownership strength -->
    <grant name="autopilot">
      <subject_name>CN=helix autopilot,O=Helix test PKI</subject_name>
      <validity>
        <not_before>2020-01-01T00:00:00</not_before>
        <not_after>2100-01-01T00:00:00</not_after>
      </validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>230</max></id_range></domains>
        <publish>
          <topics>
            <topic>helix_PilotControls</topic>
          </topics>
        </publish>
        <subscribe>
          <topics>
            <topic>helix_TrimResult</topic>
            <topic>helix_VehicleState</topic>
            <topic>helix_SimStatus</topic>
          </topics>
        </subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
    <!-- logger_node: reads what it logs, publishes its own status -->
    <grant name="logger">
      <subject_name>CN=helix logger,O=Helix test PKI</subject_name>
      <validity>
        <not_before>2020-01-01T00:00:00</not_before>
        <not_after>2100-01-01T00:00:00</not_after>
      </validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>230</max></id_range></domains>
        <publish>
          <topics>
            <topic>helix_LoggerStatus</topic>
          </topics>
        </publish>
        <subscribe>
          <topics>
            <topic>helix_VehicleState</topic>
            <topic>helix_PilotControls</topic>
            <topic>helix_SimStatus</topic>
          </topics>
        </subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
    <!-- an operator's tool or UI: commands the session (trim, hold, reset) and watches it; never flies -->
    <grant name="operator">
      <subject_name>CN=helix operator,O=Helix test PKI</subject_name>
      <validity>
        <not_before>2020-01-01T00:00:00</not_before>
        <not_after>2100-01-01T00:00:00</not_after>
      </validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>230</max></id_range></domains>
        <publish>
          <topics>
            <topic>helix_TrimCommand</topic>
            <topic>helix_SimControl</topic>
            <topic>helix_AircraftCommand</topic>
          </topics>
        </publish>
        <subscribe>
          <topics>
            <topic>helix_VehicleState</topic>
            <topic>helix_PilotControls</topic>
            <topic>helix_TrimResult</topic>
            <topic>helix_SimStatus</topic>
            <topic>helix_LoggerStatus</topic>
          </topics>
        </subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
    <!-- a visual system (flightgear_bridge): reads the state only -->
    <grant name="visuals">
      <subject_name>CN=helix visuals,O=Helix test PKI</subject_name>
      <validity>
        <not_before>2020-01-01T00:00:00</not_before>
        <not_after>2100-01-01T00:00:00</not_after>
      </validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>230</max></id_range></domains>
        <subscribe>
          <topics>
            <topic>helix_VehicleState</topic>
          </topics>
        </subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
