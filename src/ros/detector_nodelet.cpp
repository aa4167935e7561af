#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>

#include "laser_moving_obstacles/ros/detector.h"

namespace laser_moving_obstacles {

/// Loads the Detector into a nodelet manager: messages then pass between nodelets as pointers.
class DetectorNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    detector_ = std::make_unique<Detector>(getNodeHandle(), getPrivateNodeHandle(), getName());
  }
  std::unique_ptr<Detector> detector_;
};

}  // namespace laser_moving_obstacles

PLUGINLIB_EXPORT_CLASS(laser_moving_obstacles::DetectorNodelet, nodelet::Nodelet)
