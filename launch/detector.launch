<!-- The detector as a standalone node. -->
<launch>
  <arg name="scan" default="scan" doc="LaserScan topic to read"/>
  <arg name="params" default="$(find laser_moving_obstacles)/config/default.yaml" doc="parameter file"/>
  <arg name="name" default="moving_obstacle_detector"/>
  <arg name="output" default="screen"/>

  <node pkg="laser_moving_obstacles" type="detector_node" name="$(arg name)" output="$(arg output)">
    <rosparam command="load" file="$(arg params)"/>
    <remap from="scan" to="$(arg scan)"/>
  </node>
</launch>
