<library path="lib/liblaser_moving_obstacles_nodelet">
  <class name="laser_moving_obstacles/DetectorNodelet"
         type="laser_moving_obstacles::DetectorNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      Finds moving obstacles in each LaserScan on `scan` (laser odometry with MRPT's ICP, matching
      of significant points, moving/static classification, one obstacle per person) and publishes
      `moving_obstacles`, `laser_odom`, `scan_static`, `static_points`, `moving_points`,
      `moving_people`, `markers`, `/diagnostics` and, with publish_tf, TF odom -> base_link.
    </description>
  </class>
</library>
