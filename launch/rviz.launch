<!-- RViz with the detector's display configuration. -->
<launch>
  <arg name="fixed_frame" default="odom" doc="odom, or the scan's frame when there is no TF"/>
  <node pkg="rviz" type="rviz" name="rviz" args="-d $(find laser_moving_obstacles)/rviz/detector.rviz -f $(arg fixed_frame)"/>
</launch>
