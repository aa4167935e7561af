#pragma once

#include "laser_moving_obstacles/core/scan_features.h"
#include <cmath>

namespace laser_moving_obstacles {

/// Parameters of the polyline simplification (eqs. 2-5, Table 1).
struct SimplificationParams {
  /// rad, p: a point is dropped while the outline turns by less than this at it (Table 1: 25 deg).
  double angle_threshold = 25.0 * M_PI / 180.0;
  /// M: at most this many consecutive points are dropped (Table 1: 5).
  int max_skipped = 5;
  /// m: beams over which the direction of a leg is averaged (eq. 5; Table 1: 1).
  int angle_beams = 1;
  /// m, a shorter leg is extended beam by beam before its direction is measured (0: angle_beams
  /// beams exactly, as the paper; docs/decisions/0005).
  double min_leg_length = 0.08;
};

/// Fills features.polyline_beams and features.objects[].polyline from the segments.
void simplifyObjects(const SimplificationParams& params, ScanFeatures& features);

}  // namespace laser_moving_obstacles
