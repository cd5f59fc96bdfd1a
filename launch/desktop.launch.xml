<?xml version="1.0" encoding="UTF-8"?>
<!-- The desktop session: the logger, the FDM trimmed at the start condition (desktop-session: SCHED_FIFO, memory locked), the
     pilot; with visual:=flightgear the FlightGear bridge and FlightGear, with plot:=true the kst2 strip charts.
     Started in this order (so the logger is listening before the first VehicleState and is the last to stop);
     all three are required: when one ends, the session ends. Format: launch/README.md.
     helix-launch launch/desktop.launch.xml pilot:=joystick airspeed:=80kt -->
<launch>
  <arg name="config" default="$(repo)/config/puma.xml" doc="aircraft configuration (hfdm_config XML)"/>
  <arg name="pilot" default="script" doc="pilot source: joystick | keyboard | script | trim"/>
  <arg name="airspeed" default="60kt" doc="start trim airspeed"/>
  <arg name="duration" default="0s" doc="FDM loop time before the session ends (0s: until Ctrl-C)"/>
  <arg name="output_dir" default="runs" doc="the logger makes one timestamped directory per run here"/>
  <arg name="rate" default="100Hz" doc="FDM frame rate = pilot and logger rate"/>
  <arg name="integration_step" default="auto" doc="RK4 step of the FDM (auto: one 10 ms step per 100 Hz frame; see fdm_node --help)"/>
  <arg name="device" default="/dev/input/js0" doc="joystick device (pilot:=joystick)"/>
  <arg name="script"
       default="doublet:longitudinal_cyclic:amp=0.02:start=3s:width=1s 3211:longitudinal_cyclic:amp=0.02:start=8s:width=0.5s"
       doc="scripted inputs (pilot:=script), see pilot_input_node --help"/>
  <arg name="vehicle_id" default="1" doc="vehicle id (DDS key) shared by the three nodes"/>
  <arg name="domain" default="0" doc="DDS domain id shared by the three nodes"/>
  <arg name="security" default="none"
       doc="DDS Security: a directory made by config/security/make-test-pki (desktop-session --secure), or none"/>
  <arg name="dds_base" default="file://$(repo)/config/cyclonedds-local.xml"
       doc="the network part of CYCLONEDDS_URI when security is on (each node adds its identity's file)"/>
  <arg name="sched" default="other" doc="FDM scheduler: fifo (SCHED_FIFO; without the privilege the FDM says so and runs normally; desktop-session asks for it) or other"/>
  <arg name="lock_memory" default="false" doc="FDM: mlockall after initialization (true/false; desktop-session: true)"/>
  <arg name="cpu" default="-1" doc="FDM: pin the frame loop to this CPU (-1: no affinity)"/>
  <arg name="snapshot_dir" default="$(arg output_dir)/latest/snapshots"
       doc="where SimControl snapshots go (the run directory's snapshots/, resolved when the first one is saved)"/>
  <arg name="visual" default="none" doc="visuals: none | flightgear (flightgear_bridge and launch/fgfs-helix)"/>
  <arg name="fg_aircraft" default="Helix" doc="FlightGear aircraft to show (Helix: flightgear_bridge/aircraft)"/>
  <arg name="pad_lat" default="63.9650" doc="pad (NED origin) latitude, deg: default runway 02 of Keflavik, in Debian's FlightGear scenery"/>
  <arg name="pad_lon" default="-22.6054" doc="pad longitude, deg"/>
  <arg name="pad_elevation" default="34.6m" doc="pad elevation above sea level (FlightGear draws the FDM's ground there)"/>
  <arg name="fg_port" default="5500" doc="UDP port of FlightGear's native FDM input"/>
  <arg name="fg_geometry" default="1024x768" doc="FlightGear window size"/>
  <arg name="fg_timeofday" default="noon" doc="FlightGear time of day (real, dawn, morning, noon, afternoon, dusk, evening, midnight)"/>
  <arg name="fg_shaders" default="true" doc="FlightGear's shader effects (false for software OpenGL: Xvfb, no GPU)"/>
  <arg name="fg_options" default="" doc="more fgfs options (words), e.g. --telnet=5401"/>
  <arg name="plot" default="false" doc="open the kst2 strip charts (pilot_ctrls.kst, states.kst) of the run live"/>
  <arg name="replay" default="none" doc="a recorded run directory: helix-replay republishes it instead of the FDM and the pilot"/>
  <arg name="replay_speed" default="1" doc="replay: sim seconds per wall second"/>
  <arg name="replay_duration" default="0s" doc="replay: replayed sim time, then hold on the last frame (0s: the whole run)"/>

  <node name="logger_node" executable="logger_node" required="true">
    <env name="CYCLONEDDS_URI" value="$(arg dds_base),file://$(arg security)/logger.xml" if="'$(arg security)' != 'none'"/>
    <param name="output-dir" value="$(arg output_dir)"/>
    <param name="rate" value="$(arg rate)"/>
    <param name="vehicle-id" value="$(arg vehicle_id)"/>
    <param name="domain" value="$(arg domain)"/>
    <param name="config-file-name" value="$(arg config)"/>
  </node>

  <node name="fdm_node" executable="fdm_node" required="true" start_delay="500ms" if="'$(arg replay)' == 'none'">
    <env name="CYCLONEDDS_URI" value="$(arg dds_base),file://$(arg security)/fdm.xml" if="'$(arg security)' != 'none'"/>
    <param name="config" value="$(arg config)"/>
    <param name="rate" value="$(arg rate)"/>
    <param name="integration-step" value="$(arg integration_step)"/>
    <param name="trim-airspeed" value="$(arg airspeed)"/>
    <param name="duration" value="$(arg duration)"/>
    <param name="vehicle-id" value="$(arg vehicle_id)"/>
    <param name="domain" value="$(arg domain)"/>
    <param name="sched" value="$(arg sched)"/>
    <param name="lock-memory" if="$(arg lock_memory)"/>
    <param name="cpu" value="$(arg cpu)"/>
    <param name="snapshot-dir" value="$(arg snapshot_dir)"/>
  </node>

  <!-- The keyboard pilot needs the terminal: it gets stdin/stdout unprefixed (console). -->
  <node name="pilot_input_node" executable="pilot_input_node" required="true"
        console="$(arg pilot) == keyboard" if="'$(arg replay)' == 'none'">
    <env name="CYCLONEDDS_URI" value="$(arg dds_base),file://$(arg security)/pilot.xml" if="'$(arg security)' != 'none'"/>
    <param name="source" value="$(arg pilot)"/>
    <param name="config" value="$(arg config)"/>
    <param name="rate" value="$(arg rate)"/>
    <param name="vehicle-id" value="$(arg vehicle_id)"/>
    <param name="domain" value="$(arg domain)"/>
    <param name="device" value="$(arg device)" if="$(arg pilot) == joystick"/>
    <arg value="--input $(arg script)" if="$(arg pilot) == script"/>
  </node>

  <!-- A replay instead of the FDM and the pilot: the recorded VehicleState and PilotControls, then a hold on the
       last frame until the session ends (SimControl holds, resumes, seeks it). -->
  <node name="replay" executable="helix-replay" required="true" start_delay="500ms" if="'$(arg replay)' != 'none'">
    <arg value="$(arg replay)"/>
    <param name="speed" value="$(arg replay_speed)"/>
    <param name="duration" value="$(arg replay_duration)"/>
    <param name="hold-at-end"/>
    <param name="vehicle-id" value="$(arg vehicle_id)"/>
    <param name="domain" value="$(arg domain)"/>
  </node>

  <!-- Visuals: the bridge (VehicleState -> native FDM packets) and FlightGear; neither ends the session. -->
  <node name="flightgear_bridge" executable="flightgear_bridge" if="$(arg visual) == flightgear">
    <param name="port" value="$(arg fg_port)"/>
    <param name="origin-lat" value="$(arg pad_lat)deg"/>
    <param name="origin-lon" value="$(arg pad_lon)deg"/>
    <param name="origin-alt" value="$(arg pad_elevation)"/>
    <param name="vehicle-id" value="$(arg vehicle_id)"/>
    <param name="domain" value="$(arg domain)"/>
  </node>
  <node name="flightgear" executable="$(repo)/launch/fgfs-helix" if="$(arg visual) == flightgear">
    <param name="aircraft" value="$(arg fg_aircraft)"/>
    <param name="port" value="$(arg fg_port)"/>
    <param name="lat" value="$(arg pad_lat)"/>
    <param name="lon" value="$(arg pad_lon)"/>
    <param name="geometry" value="$(arg fg_geometry)"/>
    <param name="timeofday" value="$(arg fg_timeofday)"/>
    <param name="no-shaders" if="$(arg fg_shaders) == false"/>
    <arg value="-- $(arg fg_options)" if="'$(arg fg_options)' != ''"/>
  </node>

  <!-- Strip charts: kst2 opens the run's session files (labelled panels, last 20 s) once the logger wrote them. -->
  <node name="kst_controls" executable="kst2" args="$(arg output_dir)/latest/pilot_ctrls.kst" start_delay="1s" if="$(arg plot)"/>
  <node name="kst_states" executable="kst2" args="$(arg output_dir)/latest/states.kst" if="$(arg plot)"/>
</launch>
