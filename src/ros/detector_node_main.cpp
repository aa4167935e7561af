// The detector as a standalone node: a nodelet loader that runs the DetectorNodelet in this
// process with the node's name, parameters and remappings.
#include <nodelet/loader.h>
#include <ros/ros.h>

int main(int argc, char** argv) {
  ros::init(argc, argv, "moving_obstacle_detector");
  nodelet::Loader loader;
  const nodelet::M_string remappings(ros::names::getRemappings());
  const nodelet::V_string arguments;
  if (!loader.load(ros::this_node::getName(), "laser_moving_obstacles/DetectorNodelet", remappings,
                   arguments)) {
    ROS_FATAL("could not load laser_moving_obstacles/DetectorNodelet");
    return 1;
  }
  ros::spin();
  return 0;
}
