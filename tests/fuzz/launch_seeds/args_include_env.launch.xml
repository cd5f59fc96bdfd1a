<launch>
  <arg name="rate" default="100Hz"/>
  <arg name="pilot" default="script"/>
  <env name="HELIX_EXAMPLE" value="$(arg rate)"/>
  <include file="included.launch.xml" if="$(arg pilot) == script">
    <arg name="who" value="$(env HOME /tmp)"/>
  </include>
  <node name="fdm" executable="fdm_node" args="--rate $(arg rate) --config $(repo)/config/puma.xml" required="true"
        respawn="false" start_delay="100ms" cwd="$(dirname)">
    <param name="duration" value="2s"/>
    <arg value="--sched other"/>
    <env name="A" value="b"/>
  </node>
  <node name="pilot" executable="$(bindir)/pilot_input_node" unless="false" respawn="true" respawn_max="3"
        respawn_delay="1s" console="1"/>
</launch>
