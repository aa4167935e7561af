#pragma once

#include <vector>

#include "laser_moving_obstacles/core/body_mask.h"
#include "laser_moving_obstacles/core/range_noise_model.h"
#include "laser_moving_obstacles/core/scan_features.h"
#include "laser_moving_obstacles/core/scan_view.h"
#include "laser_moving_obstacles/core/segmentation.h"
#include "laser_moving_obstacles/core/significant_points.h"
#include "laser_moving_obstacles/core/simplification.h"

namespace laser_moving_obstacles {

struct PerceptionParams {
  /// m, nearer returns are the robot itself, read as too close (below range_min).
  double min_range = 0.0;
  /// The robot's own body, learned from the first motion (BodyMask), read as too close too.
  BodyMaskParams body_mask;
  RangeNoiseModel noise;
  SegmentationParams segmentation;
  SimplificationParams simplification;
  SignificantPointParams significant_points;
};

/// The paper's per-scan perception: points, segmentation, simplification, significant points.
/// Reuses its buffers and the last geometry's beam directions.
class ScanPerception {
 public:
  explicit ScanPerception(const PerceptionParams& params = PerceptionParams()) : params_(params) {}

  const PerceptionParams& params() const { return params_; }
  void setParams(const PerceptionParams& params) { params_ = params; }

  /// One scan; valid until the next call, empty for a scan describeScanProblem() rejects.
  const ScanFeatures& process(const ScanView& scan);
  const ScanFeatures& features() const { return features_; }

  /// m per beam: returns at or nearer are the robot (BodyMask::bodyRanges()); empty for none.
  void setBodyRanges(const std::vector<float>& ranges) { body_ranges_ = ranges; }

 private:
  /// `scan` with its returns on the robot's body read as too close (-inf, REP-117).
  ScanView withoutBody(const ScanView& scan);
  void updateBeamDirections(const ScanView& scan);
  void computePoints(const ScanView& scan);

  PerceptionParams params_;
  ScanSegmenter segmenter_;
  SignificantPointFinder significant_point_finder_;
  ScanFeatures features_;
  std::vector<Point2> beam_directions_;  // unit vectors, one per beam
  ScanGeometry directions_geometry_;
  std::vector<float> body_ranges_;
  std::vector<float> masked_ranges_;
};

}  // namespace laser_moving_obstacles
