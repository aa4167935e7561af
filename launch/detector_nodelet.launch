<!-- The detector as a nodelet in a manager, next to the laser driver for zero-copy transport.
     With start_manager:=true it starts its own manager named $(arg manager). -->
<launch>
  <arg name="manager" default="laser_nodelet_manager" doc="name of the nodelet manager to load into"/>
  <arg name="start_manager" default="false" doc="start the manager too"/>
  <arg name="scan" default="scan" doc="LaserScan topic to read"/>
  <arg name="params" default="$(find laser_moving_obstacles)/config/default.yaml" doc="parameter file"/>
  <arg name="name" default="moving_obstacle_detector"/>
  <arg name="publish_tf" default="" doc="true: publish odom -> base_link from the laser odometry until another node does (empty: as in params)"/>
  <arg name="output" default="screen"/>

  <node if="$(arg start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager"
        output="$(arg output)"/>
  <node pkg="nodelet" type="nodelet" name="$(arg name)"
        args="load laser_moving_obstacles/DetectorNodelet $(arg manager)" output="$(arg output)">
    <rosparam command="load" file="$(arg params)"/>
    <param if="$(eval publish_tf != '')" name="publish_tf" value="$(arg publish_tf)"/>
    <remap from="scan" to="$(arg scan)"/>
  </node>
</launch>
