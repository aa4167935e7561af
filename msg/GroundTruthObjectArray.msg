Header header                   # stamp = the scan's stamp; frame_id = the world frame
geometry_msgs/Pose sensor_pose  # the scan frame's true pose in the world frame at header.stamp
GroundTruthObject[] objects     # every object present: the world's static objects first, in its order
