#include "laser_moving_obstacles/core/segmentation.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace laser_moving_obstacles {

BreakpointThreshold::BreakpointThreshold(double angle_between, const SegmentationParams& params,
                                         const RangeNoiseModel& noise)
    : noise_sigmas_(params.break_noise_sigmas * std::sqrt(2.0)), noise_(noise) {
  // Adaptive breakpoint: a surface seen at the grazing angle lambda spaces the points of two beams
  // angle_between apart by r sin(dphi) / sin(lambda - dphi). Wide angles (coarse scanners, long
  // gaps) would make the denominator vanish, so it is held at sin(lambda / 2) at least. The noise
  // allowance is for the difference of two noisy ranges: sqrt(2) sigma.
  const double lambda = params.break_grazing_angle;
  spacing_per_metre_ = std::sin(angle_between) / std::sin(std::max(lambda - angle_between, 0.5 * lambda));
}

namespace {

/// Eq. 1 read as an ellipse (the printed form has no squares): `other` lies inside the ellipse
/// around `centre`, with axes along and across centre's beam. Across the beam, sigma is the arc
/// that the hidden beams span; along it, the range noise of two beams plus the change of range
/// over that arc on a surface seen at up to 45 deg from head-on. So a surface that goes on behind
/// a small gap is accepted, and two surfaces at different depths are not.
bool insideGapEllipse(const Point2& centre, float centre_range, const Point2& other,
                      double gap_arc_angle, const SegmentationParams& params,
                      const RangeNoiseModel& noise) {
  const Eigen::Vector2d beam = centre.cast<double>() / centre_range;
  const Eigen::Vector2d offset = (other - centre).cast<double>();
  const double along = offset.dot(beam);
  const double across = beam.x() * offset.y() - beam.y() * offset.x();
  const double arc = centre_range * gap_arc_angle;
  const double sigma_across = arc;
  const double sigma_along = std::sqrt(2.0) * noise.sigma(centre_range) + arc;
  const double a = params.gap_ellipse_sigmas * sigma_along;
  const double b = params.gap_ellipse_sigmas * sigma_across;
  return (along / a) * (along / a) + (across / b) * (across / b) < 1.0;
}

/// Both conditions of the reconnection of two segments across a small gap; `threshold` is the
/// breakpoint threshold for beams that far apart.
bool canBridgeGap(const ScanView& scan, const ScanFeatures& features, std::uint32_t end_beam,
                  std::uint32_t start_beam, const BreakpointThreshold& threshold,
                  const SegmentationParams& params, const RangeNoiseModel& noise) {
  const double angle = (start_beam - end_beam) * static_cast<double>(scan.geometry().angle_increment);
  const float r_end = scan.range(end_beam);
  const float r_start = scan.range(start_beam);
  if (std::fabs(r_end - r_start) >= threshold(std::min(r_end, r_start))) {
    return false;
  }
  const Point2& p_end = features.point(end_beam);
  const Point2& p_start = features.point(start_beam);
  return insideGapEllipse(p_end, r_end, p_start, angle, params, noise) &&
         insideGapEllipse(p_start, r_start, p_end, angle, params, noise);
}

}  // namespace

void ScanSegmenter::segment(const ScanView& scan, const SegmentationParams& params,
                            const RangeNoiseModel& noise, ScanFeatures& features) {
  features.segment_beams.clear();
  features.polyline_beams.clear();
  features.significant_points.clear();
  features.objects.clear();

  // Runs of valid neighbouring beams closer than the breakpoint threshold (Figs. 1-2).
  std::vector<BeamRun>& runs = runs_;
  std::vector<std::uint8_t>& run_used = run_used_;
  runs.clear();
  // The breakpoint threshold of beams gap + 1 apart, for every gap size up to max_gap_beams; gap 0
  // is neighbouring beams.
  gap_thresholds_.clear();
  for (int gap = 0; gap <= params.max_gap_beams; ++gap)
    gap_thresholds_.emplace_back((gap + 1) * static_cast<double>(scan.geometry().angle_increment), params, noise);
  const BreakpointThreshold& neighbour_threshold = gap_thresholds_[0];
  // The statuses perception stored, where it did.
  const bool stored_status = features.beam_status.size() == scan.size();
  // The run being walked, stored once it ends.
  bool open = false;
  std::uint32_t run_first = 0;
  for (std::uint32_t beam = 0; beam < scan.size(); ++beam) {
    if (stored_status ? features.beam_status[beam] != BeamStatus::Valid : !scan.isValid(beam)) {
      if (open) runs.push_back({run_first, beam - 1});
      open = false;
      continue;
    }
    if (open) {
      const std::uint32_t previous = beam - 1;
      const double range = std::min(scan.range(previous), scan.range(beam));
      // Compared squared, without a square root per beam (the threshold is not negative).
      const double distance_squared = (features.point(beam) - features.point(previous)).squaredNorm();
      const double threshold = neighbour_threshold(range);
      if (distance_squared <= threshold * threshold) continue;
      runs.push_back({run_first, previous});
    }
    run_first = beam;
    open = true;
  }
  if (open) runs.push_back({run_first, static_cast<std::uint32_t>(scan.size() - 1)});

  // Chain runs across gaps of at most max_gap_beams beams (Figs. 3-5, eq. 1). What lies in the
  // gap (a chair leg in front of a wall, or no return) stays an object of its own.
  run_used.assign(runs.size(), 0);
  for (std::size_t start = 0; start < runs.size(); ++start) {
    if (run_used[start]) continue;
    ScanObject object;
    object.beams.begin = static_cast<std::uint32_t>(features.segment_beams.size());
    std::size_t current = start;
    for (;;) {
      run_used[current] = 1;
      const std::size_t run_begin = features.segment_beams.size();
      features.segment_beams.resize(run_begin + runs[current].last - runs[current].first + 1);
      std::iota(features.segment_beams.begin() + static_cast<long>(run_begin), features.segment_beams.end(),
                runs[current].first);
      const std::uint32_t end_beam = runs[current].last;
      std::size_t next = runs.size();
      for (std::size_t candidate = current + 1; candidate < runs.size(); ++candidate) {
        const std::uint32_t gap = runs[candidate].first - end_beam - 1;
        if (gap > static_cast<std::uint32_t>(params.max_gap_beams)) break;
        if (gap == 0 || run_used[candidate]) continue;
        if (canBridgeGap(scan, features, end_beam, runs[candidate].first, gap_thresholds_[gap], params, noise)) {
          next = candidate;
          break;
        }
      }
      if (next == runs.size()) break;
      ++object.merged_gaps;
      current = next;
    }
    object.beams.end = static_cast<std::uint32_t>(features.segment_beams.size());
    if (object.beams.size() < static_cast<std::uint32_t>(std::max(params.min_object_beams, 1))) {
      features.segment_beams.resize(object.beams.begin);
      continue;
    }
    features.objects.push_back(object);
  }
}

}  // namespace laser_moving_obstacles
