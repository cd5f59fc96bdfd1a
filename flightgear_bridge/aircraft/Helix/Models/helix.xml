<?xml version="1.0" encoding="UTF-8"?>
<!-- The Helix helicopter in FlightGear: helix.ac (made by make_helix_ac.py) and its rotors spinning at the
     rotor speed the bridge sends (FGNetFDM rpm[0] -> /engines/engine[0]/rpm, main rotor rpm).
     Model axes: x aft, y right, z up, metres; origin at the aircraft's reference point. -->
<PropertyList>
  <path>helix.ac</path>

  <!-- Main rotor: about the mast (hub at z = 2.1 m), one turn per main rotor revolution. -->
  <animation>
    <type>spin</type>
    <object-name>MainRotor</object-name>
    <property>/engines/engine[0]/rpm</property>
    <factor>1.0</factor>
    <center>
      <x-m>0.0</x-m>
      <y-m>0.0</y-m>
      <z-m>2.1</z-m>
    </center>
    <axis>
      <x>0</x>
      <y>0</y>
      <z>-1</z>
    </axis>
  </animation>

  <!-- Tail rotor: about its shaft (the y axis) at the fin, geared to the main rotor (tail/main speed
       ratio of config/puma.xml, 4.82). -->
  <animation>
    <type>spin</type>
    <object-name>TailRotor</object-name>
    <property>/engines/engine[0]/rpm</property>
    <factor>4.82</factor>
    <center>
      <x-m>9.6</x-m>
      <y-m>0.45</y-m>
      <z-m>1.5</z-m>
    </center>
    <axis>
      <x>0</x>
      <y>1</y>
      <z>0</z>
    </axis>
  </animation>
</PropertyList>
