<!-- Two scanners, one detector each, in one nodelet manager with one odometry: the front
     detector's laser odometry is odom -> base_link (with publish_tf:=true, on a robot without
     wheel odometry), and the rear detector uses it as its prior like wheel odometry; on a robot
     with wheel odometry both use the wheels. Topics under front/ and rear/.
     roslaunch laser_moving_obstacles two_scanners.launch front_scan:=/front_scan rear_scan:=/rear_scan publish_tf:=true -->
<launch>
  <arg name="front_scan" default="/front_scan" doc="LaserScan topic of the scanner whose laser odometry is shared"/>
  <arg name="rear_scan" default="/rear_scan" doc="LaserScan topic of the other scanner"/>
  <arg name="params" default="$(find laser_moving_obstacles)/config/default.yaml" doc="parameter file of both"/>
  <arg name="manager" default="laser_nodelet_manager"/>
  <arg name="start_manager" default="true" doc="start the manager too"/>
  <arg name="publish_tf" default="false" doc="true: the front detector publishes odom -> base_link (no wheel odometry)"/>
  <arg name="output" default="screen"/>

  <node if="$(arg start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager"
        output="$(arg output)"/>
  <group ns="front">
    <include file="$(find laser_moving_obstacles)/launch/detector_nodelet.launch">
      <arg name="manager" value="/$(arg manager)"/>
      <arg name="scan" value="$(arg front_scan)"/>
      <arg name="params" value="$(arg params)"/>
      <arg name="publish_tf" value="$(arg publish_tf)"/>
      <arg name="output" value="$(arg output)"/>
    </include>
  </group>
  <group ns="rear">
    <include file="$(find laser_moving_obstacles)/launch/detector_nodelet.launch">
      <arg name="manager" value="/$(arg manager)"/>
      <arg name="scan" value="$(arg rear_scan)"/>
      <arg name="params" value="$(arg params)"/>
      <arg name="publish_tf" value="false"/>
      <arg name="output" value="$(arg output)"/>
    </include>
  </group>
</launch>
