<!-- The simulated Hokuyo UTM-30LX (hokuyo_sim, live on /clock) and the detector nodelet.
     roslaunch laser_moving_obstacles simulation.launch world:=corridor_two_people rviz:=true -->
<launch>
  <arg name="world" default="lab_moving_robot_moving_obstacle" doc="shipped world name or YAML path"/>
  <arg name="preset" default="" doc="scanner preset (empty: the world's)"/>
  <arg name="seed" default="0"/>
  <arg name="rate" default="1.0" doc="speed, multiple of real time"/>
  <arg name="params" default="$(find laser_moving_obstacles)/config/default.yaml"/>
  <arg name="manager" default="laser_nodelet_manager"/>
  <arg name="rviz" default="false"/>
  <arg name="fixed_frame" default="" doc="RViz fixed frame (empty: odom when TF connects it to the scan, else the scan's frame)"/>

  <include file="$(find laser_moving_obstacles)/launch/hokuyo_sim.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="preset" value="$(arg preset)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="rate" value="$(arg rate)"/>
  </include>
  <include file="$(find laser_moving_obstacles)/launch/detector_nodelet.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="start_manager" value="true"/>
    <arg name="params" value="$(arg params)"/>
  </include>
  <include if="$(arg rviz)" file="$(find laser_moving_obstacles)/launch/rviz.launch">
    <arg name="fixed_frame" value="$(arg fixed_frame)"/>
  </include>
</launch>
