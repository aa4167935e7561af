<!-- A recorded bag played on simulated time through the detector (nodelet in its own manager).
     roslaunch laser_moving_obstacles replay.launch bag:=/path/run.bag scan:=/scan -->
<launch>
  <arg name="bag" doc="bag file to play"/>
  <arg name="rate" default="1.0" doc="speed, multiple of real time"/>
  <arg name="start" default="0" doc="seconds into the bag to start at"/>
  <arg name="loop" default="false" doc="play again from the start (the detector resets on the time jump)"/>
  <arg name="scan" default="/scan" doc="LaserScan topic in the bag"/>
  <arg name="params" default="$(find laser_moving_obstacles)/config/default.yaml"/>
  <arg name="manager" default="laser_nodelet_manager"/>
  <arg name="rviz" default="false"/>
  <arg name="fixed_frame" default="" doc="RViz fixed frame (empty: odom when TF connects it to the scan, else the scan's frame)"/>
  <arg name="publish_tf" default="true" doc="odom -> base_link from the laser odometry, unless the bag has it"/>
  <arg name="mounting" default="" doc="for a bag without it, the static TF base_link -> scan frame as static_transform_publisher's arguments, e.g. '0 0 0 0 0 0 base_link laser'"/>

  <param name="use_sim_time" value="true"/>
  <node unless="$(arg loop)" pkg="rosbag" type="play" name="player" output="screen"
        args="--clock --rate $(arg rate) --start $(arg start) $(arg bag)"/>
  <node if="$(arg loop)" pkg="rosbag" type="play" name="player" output="screen"
        args="--clock --loop --rate $(arg rate) --start $(arg start) $(arg bag)"/>
  <node if="$(eval mounting != '')" pkg="tf2_ros" type="static_transform_publisher" name="recording_mounting"
        args="$(arg mounting)"/>
  <include file="$(find laser_moving_obstacles)/launch/detector_nodelet.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="start_manager" value="true"/>
    <arg name="scan" value="$(arg scan)"/>
    <arg name="params" value="$(arg params)"/>
    <arg name="publish_tf" value="$(arg publish_tf)"/>
  </include>
  <include if="$(arg rviz)" file="$(find laser_moving_obstacles)/launch/rviz.launch">
    <arg name="fixed_frame" value="$(arg fixed_frame)"/>
    <arg name="scan" value="$(arg scan)"/>
  </include>
</launch>
