<library path="lib/liblaser_moving_obstacles_nodelet">
  <class name="laser_moving_obstacles/DetectorNodelet"
         type="laser_moving_obstacles::DetectorNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      Finds segments, simplified polylines and real and apparent significant points in each
      LaserScan on `scan`, and publishes them as `markers`.
    </description>
  </class>
</library>
