<!-- The detector as a standalone node. -->
<launch>
  <arg name="scan" default="scan" doc="LaserScan topic to read"/>
  <arg name="params" default="$(find laser_moving_obstacles)/config/default.yaml" doc="parameter file"/>
  <arg name="name" default="moving_obstacle_detector"/>
  <arg name="publish_tf" default="" doc="true: publish odom -> base_link from the laser odometry until another node does (empty: as in params)"/>
  <arg name="output" default="screen"/>

  <node pkg="laser_moving_obstacles" type="detector_node" name="$(arg name)" output="$(arg output)">
    <rosparam command="load" file="$(arg params)"/>
    <param if="$(eval publish_tf != '')" name="publish_tf" value="$(arg publish_tf)"/>
    <remap from="scan" to="$(arg scan)"/>
  </node>
</launch>
