<!-- RViz with the detector's display configuration (rviz/detector.rviz).
     roslaunch laser_moving_obstacles rviz.launch                  # fixed frame from the graph
     roslaunch laser_moving_obstacles rviz.launch fixed_frame:=map
     roslaunch laser_moving_obstacles rviz.launch launch_prefix:="xvfb-run -a"   # no display -->
<launch>
  <arg name="fixed_frame" default="" doc="RViz fixed frame; empty: odom when TF connects it to the scan's frame, else the scan's frame"/>
  <arg name="scan" default="scan" doc="LaserScan topic whose frame is looked at"/>
  <arg name="odom_frame" default="odom"/>
  <arg name="launch_prefix" default="" doc="runs RViz under this command, e.g. 'xvfb-run -a' on a machine without a display"/>
  <node pkg="laser_moving_obstacles" type="detector_rviz" name="rviz" output="screen" launch-prefix="$(arg launch_prefix)"
        args="--fixed-frame '$(arg fixed_frame)' --scan $(arg scan) --odom-frame $(arg odom_frame)"/>
</launch>
