<?xml version="1.0"?>
<package format="3">
  <name>laser_moving_obstacles</name>
  <version>0.1.0</version>
  <description>
    Detects moving obstacles in the scans of a planar laser range finder, following Dekan et al.
    (2018): segmentation with small-gap merging, polyline simplification, real and apparent
    significant points, laser odometry, kd-tree matching of significant points and moving/static
    classification. A C++ nodelet with a ROS-free core, and rospy tools to simulate, replay and
    evaluate.
  </description>
  <maintainer email="maintainers@laser-moving-obstacles.invalid">laser_moving_obstacles maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <buildtool_depend condition="$ROS_PYTHON_VERSION == 3">python3-setuptools</buildtool_depend>

  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>std_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>tf2_msgs</depend>
  <depend>rosbag</depend>
  <depend>diagnostic_updater</depend>
  <depend>diagnostic_msgs</depend>
  <depend>dynamic_reconfigure</depend>
  <depend>eigen</depend>
  <depend>mrpt2</depend>
  <depend>nanoflann</depend>

  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>python3-rospkg</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-scipy</exec_depend>

  <test_depend>roslaunch</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>benchmark</test_depend>
  <test_depend>rosnode</test_depend>
  <test_depend>rosgraph</test_depend>
  <test_depend>python3-catkin-lint</test_depend>
  <test_depend>xvfb</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelets.xml"/>
  </export>
</package>
