<?xml version="1.0" encoding="UTF-8"?>
<!-- The Helix helicopter for FlightGear as the visual of a Helix session: the flight model is Helix's own
     (fdm_node), sent by flightgear_bridge as native FDM packets, so FlightGear runs no FDM of its own.
     launch/fgfs-helix starts fgfs with this aircraft directory, the external FDM and the native FDM input. -->
<PropertyList>
  <sim>
    <description>Helix helicopter (external flight model)</description>
    <author>Helix</author>
    <status>early-production</status>
    <aircraft-version>1.0</aircraft-version>
    <flight-model>external</flight-model>
    <model>
      <path>Aircraft/Helix/Models/helix.xml</path>
    </model>
    <!-- The eye in the cockpit: behind the windscreen, at the left seat. -->
    <view n="0">
      <internal archive="y">true</internal>
      <config>
        <x-offset-m archive="y">-0.45</x-offset-m>
        <y-offset-m archive="y">0.6</y-offset-m>
        <z-offset-m archive="y">-2.4</z-offset-m>
        <pitch-offset-deg>-10</pitch-offset-deg>
      </config>
    </view>
    <!-- The external views look at the middle of the helicopter, from far enough to see both rotors. -->
    <chase-distance-m type="double" archive="y">-28.0</chase-distance-m>
  </sim>
</PropertyList>
