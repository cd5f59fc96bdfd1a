<?xml version="1.0"?>
<!DOCTYPE launch [
<!ENTITY n "fdm_node">
]>
<launch>
  <node name="x" executable="&n;"/>
</launch>
