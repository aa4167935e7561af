#pragma once

#include <cstddef>
#include <string>

#include "laser_moving_obstacles/core/motion_detector.h"
#include "laser_moving_obstacles/core/scan_perception.h"

namespace laser_moving_obstacles {

/// Every tunable of the pipeline: the per-scan perception and the detection after it.
struct DetectorParams {
  PerceptionParams perception;
  MotionDetectorParams detection;
};

/// Why a set of parameters cannot be used (the first value outside its range in
/// config/parameter_table.yaml, naming the parameter and the range), or "".
std::string describeDetectorParamsProblem(const DetectorParams& params);

}  // namespace laser_moving_obstacles

// forEachParameter() and the table of every parameter's default and range, generated from
// config/parameter_table.yaml.
#include "laser_moving_obstacles/core/detector_parameter_table.h"
