<!-- An example, not installed: the detector's outputs feeding a navigation stack.
     - `scan_static` (the scan without the beams on MOVING objects) to a SLAM node, so people do
       not become walls of the map;
     - `static_points` and `moving_points` to a costmap: static points mark and clear as usual,
       moving points only mark (a walker is no place to clear through, and is gone next scan);
     - `moving_people` to whatever plans around people (a geometry_msgs/PoseArray in odom).
     slam_gmapping and costmap_2d are not packaged in Debian: install them from ROS sources, or
     take the topics and the costmap parameters below to the nodes your robot runs. -->
<launch>
  <arg name="scan" default="/scan"/>

  <include file="$(find laser_moving_obstacles)/launch/detector_nodelet.launch">
    <arg name="start_manager" value="true"/>
    <arg name="scan" value="$(arg scan)"/>
  </include>

  <node pkg="gmapping" type="slam_gmapping" name="slam_gmapping">
    <remap from="scan" to="scan_static"/>
  </node>

  <node pkg="costmap_2d" type="costmap_2d_node" name="costmap">
    <rosparam>
      costmap:
        global_frame: odom
        robot_base_frame: base_link
        rolling_window: true
        width: 10.0
        height: 10.0
        resolution: 0.05
        plugins:
          - {name: obstacles, type: "costmap_2d::ObstacleLayer"}
          - {name: inflation, type: "costmap_2d::InflationLayer"}
        obstacles:
          observation_sources: static_points moving_points
          static_points: {data_type: PointCloud2, topic: static_points, marking: true, clearing: true}
          moving_points: {data_type: PointCloud2, topic: moving_points, marking: true, clearing: false}
    </rosparam>
  </node>
</launch>
