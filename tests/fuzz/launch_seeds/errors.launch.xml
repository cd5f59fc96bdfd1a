<launch>
  <arg name="a" default="1"/>
  <arg name="a" default="2"/>
  <node name="x y" executable="no_such_node" args="$(arg b) 'unterminated"/>
  <include file="errors.launch.xml"/>
  <env name="=" value="$(unknown)"/>
</launch>
