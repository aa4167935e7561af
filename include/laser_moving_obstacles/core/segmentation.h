#pragma once

#include <cstdint>
#include <vector>

#include "laser_moving_obstacles/core/range_noise_model.h"
#include "laser_moving_obstacles/core/scan_features.h"
#include "laser_moving_obstacles/core/scan_view.h"

namespace laser_moving_obstacles {

/// Parameters of the segmentation (paper: "Segmentation of data points", Figs. 1-5, eq. 1).
struct SegmentationParams {
  /// rad, neighbouring points stay in one segment within the spacing of a surface seen at this
  /// grazing angle plus break_noise_sigmas range sigmas (Borges and Aldon's breakpoint detector).
  double break_grazing_angle = 10.0 * M_PI / 180.0;
  double break_noise_sigmas = 3.0;
  /// Segments separated by at most this many beams are reconnected when eq. 1 holds.
  int max_gap_beams = 3;
  /// Semi-axes of the reconnection ellipse of eq. 1, in sigmas.
  double gap_ellipse_sigmas = 1.5;
  /// Objects with fewer beams are dropped (isolated returns, mixed pixels).
  int min_object_beams = 2;
};

/// m, largest distance between the points of two beams `angle_between` rad apart on one surface
/// at range r (seen at the grazing angle, with the range noise).
class BreakpointThreshold {
 public:
  BreakpointThreshold(double angle_between, const SegmentationParams& params, const RangeNoiseModel& noise);
  double operator()(double range) const {
    return range * spacing_per_metre_ + noise_sigmas_ * noise_.sigma(range);
  }

 private:
  double spacing_per_metre_;
  double noise_sigmas_;
  const RangeNoiseModel& noise_;
};

/// Splits the valid beams of a scan into objects. Keeps its working buffers between scans.
class ScanSegmenter {
 public:
  /// Fills features.segment_beams and objects[].beams, clearing the later stages; features.points
  /// holds one point per beam of `scan`.
  void segment(const ScanView& scan, const SegmentationParams& params,
               const RangeNoiseModel& noise, ScanFeatures& features);

 private:
  struct BeamRun {
    std::uint32_t first;
    std::uint32_t last;  // inclusive; every beam in between is valid
  };
  std::vector<BeamRun> runs_;
  std::vector<std::uint8_t> run_used_;
  std::vector<BreakpointThreshold> gap_thresholds_;  // by gap size in beams
};

}  // namespace laser_moving_obstacles
