Header header                   # stamp = the scan's stamp; frame_id = the fixed frame (odom)
geometry_msgs/Pose sensor_pose  # pose of the scan's frame in header.frame_id at header.stamp
MovingObstacle[] obstacles      # every tracked object, moving, static and unknown; a person once, its legs as parts
