#include "laser_moving_obstacles/core/body_mask.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <iomanip>
#include <sstream>

namespace laser_moving_obstacles {

namespace {

/// The body is seen in most scans, but dark or grazing parts drop out (on a real wheelchair robot,
/// 20-25 % of the scans at the body's edges); nothing of the world stays within a few centimetres
/// of one range in half of the scans while the robot travels a metre.
constexpr double kMinReturnFraction = 0.5;
/// A masked beam stays masked while its returns at the body range come in this share of a
/// window's scans, however often it sees past: a body edge wobbles as the robot drives (on the
/// real wheelchair robot its beams saw the body in 23-50 % of the scans of some windows), and a
/// pillar the robot circled returns at that range no more once it leaves it.
constexpr double kStayFraction = 0.1;
/// m, beyond the range noise: a body part flexes and vibrates as the robot drives.
constexpr double kBodyTolerance = 0.02;

}  // namespace

void BodyMask::setParams(const BodyMaskParams& params) {
  const bool changed = params.learn != params_.learn || params.max_range != params_.max_range;
  params_ = params;
  if (changed) reset();
}

void BodyMask::reset() {
  learned_ = false;
  started_ = false;
  restartWindow();
  near_returns_.clear();
  body_ranges_.clear();
}

void BodyMask::restartWindow() {
  started_ = false;
  travelled_ = turned_ = 0.0;
  scans_ = 0;
  for (std::vector<float>& returns : near_returns_) returns.clear();
  std::fill(seen_past_.begin(), seen_past_.end(), 0);
  std::fill(at_body_.begin(), at_body_.end(), 0);
}

std::size_t BodyMask::maskedBeams() const {
  return static_cast<std::size_t>(std::count_if(body_ranges_.begin(), body_ranges_.end(), [](float r) { return r > 0.f; }));
}

std::string BodyMask::describe(const ScanGeometry& geometry) const {
  std::ostringstream sectors;
  std::size_t count = 0;
  sectors.setf(std::ios::fixed);
  const double degrees_per_beam = geometry.angle_increment * 180.0 / M_PI;
  for (std::size_t beam = 0; beam < body_ranges_.size();) {
    if (body_ranges_[beam] <= 0.f) {
      ++beam;
      continue;
    }
    const std::size_t first = beam;
    float farthest = 0.f;
    for (; beam < body_ranges_.size() && body_ranges_[beam] > 0.f; ++beam) farthest = std::max(farthest, body_ranges_[beam]);
    const double from = geometry.angle_min * 180.0 / M_PI + first * degrees_per_beam;
    sectors << (count++ ? ", " : ": ") << std::setprecision(1) << from << ".."
            << from + (beam - 1 - first) * degrees_per_beam << " deg (up to " << std::setprecision(2) << farthest << " m)";
  }
  return std::to_string(count) + (count == 1 ? " sector" : " sectors") + sectors.str();
}

bool BodyMask::observe(const ScanView& scan, const Pose2& sensor_pose, const RangeNoiseModel& noise) {
  if (!params_.learn) return false;
  if (scan.size() != near_returns_.size()) {
    reset();
    near_returns_.resize(scan.size());
    seen_past_.assign(scan.size(), 0);
    at_body_.assign(scan.size(), 0);
  }
  if (!started_) {
    started_ = true;
    window_start_ = sensor_pose;
  }
  const Pose2 moved = window_start_.inverse() * sensor_pose;
  travelled_ = std::max(travelled_, moved.distance());
  turned_ = std::max(turned_, std::fabs(moved.yaw));
  ++scans_;
  const float max_range = static_cast<float>(params_.max_range);
  for (std::size_t beam = 0; beam < scan.size(); ++beam) {
    if (!scan.isValid(beam)) continue;
    const float range = scan.range(beam);
    if (range <= max_range) near_returns_[beam].push_back(range);
    if (learned_ && body_ranges_[beam] > 0.f) ++(range > body_ranges_[beam] ? seen_past_[beam] : at_body_[beam]);
  }
  if (travelled_ < kLearningDistance && turned_ < kLearningAngle) return false;
  const bool changed = finishWindow(noise);
  restartWindow();
  started_ = true;  // the next window starts at this scan's pose
  window_start_ = sensor_pose;
  return changed;
}

float BodyMask::bodyRange(std::vector<float>& near_returns, const RangeNoiseModel& noise) const {
  if (near_returns.size() < kMinReturnFraction * scans_) return 0.f;
  std::sort(near_returns.begin(), near_returns.end());
  const double tolerance = 3.0 * noise.sigma(near_returns.back()) + kBodyTolerance;
  std::size_t best = 0, best_last = 0;
  for (std::size_t first = 0, last = 0; first < near_returns.size(); ++first) {
    while (last + 1 < near_returns.size() && near_returns[last + 1] - near_returns[first] <= 2.0 * tolerance) ++last;
    if (last + 1 - first > best) {
      best = last + 1 - first;
      best_last = last;
    }
  }
  return best >= kMinReturnFraction * scans_ ? static_cast<float>(near_returns[best_last] + tolerance) : 0.f;
}

bool BodyMask::finishWindow(const RangeNoiseModel& noise) {
  const std::size_t beams = near_returns_.size();
  std::vector<float> window(beams, 0.f);
  for (std::size_t beam = 0; beam < beams; ++beam) {
    window[beam] = bodyRange(near_returns_[beam], noise);
    // Kept while the window gives no evidence against it (a dark part drops out, it is not seen
    // through), or while the body still shows in it now and then.
    if (learned_ && window[beam] == 0.f &&
        (seen_past_[beam] < kMinReturnFraction * scans_ || at_body_[beam] >= kStayFraction * scans_))
      window[beam] = body_ranges_[beam];
  }
  // A body edge's neighbour sees the body in some scans, the world behind it in others: what it
  // sees no farther than the edge is the body too.
  std::vector<float> widened = window;
  for (std::size_t beam = 0; beam < beams; ++beam) {
    if (beam > 0) widened[beam] = std::max(widened[beam], window[beam - 1]);
    if (beam + 1 < beams) widened[beam] = std::max(widened[beam], window[beam + 1]);
  }
  const bool changed = !learned_ || widened != body_ranges_;
  body_ranges_.swap(widened);
  learned_ = true;
  return changed;
}

}  // namespace laser_moving_obstacles
