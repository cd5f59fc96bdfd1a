<launch>
  <arg name="who"/>
  <node name="logger" executable="logger_node" args="--output-dir '$(arg who)/runs' --rate 100Hz"/>
</launch>
