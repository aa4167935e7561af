// Google Benchmark of the detection pipeline on a 1081-beam UTM-30LX-like scan at 40 Hz: laser
// odometry (MRPT ICP) alone, and everything else (perception, correspondence, displacement,
// tracking) alone. Run with --benchmark_repetitions=N --benchmark_report_aggregates_only=true for
// medians.

#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "laser_moving_obstacles/core/correspondence.h"
#include "laser_moving_obstacles/core/displacement.h"
#include "laser_moving_obstacles/core/laser_odometry.h"
#include "laser_moving_obstacles/core/motion_detector.h"
#include "laser_moving_obstacles/core/object_tracker.h"
#include "laser_moving_obstacles/core/scan_perception.h"

namespace lmo = laser_moving_obstacles;

namespace {

constexpr std::size_t kBeams = 1081;
constexpr double kAngleMin = -135.0 * M_PI / 180.0;
constexpr double kAngleIncrement = 0.25 * M_PI / 180.0;
constexpr double kRate = 40.0;  // Hz
constexpr int kSequence = 400;  // scans, 10 s

/// Distance along a unit ray from `origin` to a segment or circle, +inf when missed.
double raySegment(const Eigen::Vector2d& o, const Eigen::Vector2d& d, const Eigen::Vector2d& a,
                  const Eigen::Vector2d& b) {
  const Eigen::Vector2d e = b - a, w = a - o;
  const double denominator = d.x() * e.y() - d.y() * e.x();
  if (std::fabs(denominator) < 1e-12) return std::numeric_limits<double>::infinity();
  const double t = (w.x() * e.y() - w.y() * e.x()) / denominator;
  const double s = (w.x() * d.y() - w.y() * d.x()) / denominator;
  return (t > 0.0 && s >= 0.0 && s <= 1.0) ? t : std::numeric_limits<double>::infinity();
}

double rayCircle(const Eigen::Vector2d& o, const Eigen::Vector2d& d, const Eigen::Vector2d& c, double r) {
  const Eigen::Vector2d w = c - o;
  const double along = d.dot(w), discriminant = along * along - (w.squaredNorm() - r * r);
  if (discriminant < 0.0) return std::numeric_limits<double>::infinity();
  const double t = along - std::sqrt(discriminant);
  return t > 0.0 ? t : std::numeric_limits<double>::infinity();
}

/// A furnished 10 m x 8 m room, a robot driving at 0.5 m/s and two people walking at 1 m/s,
/// scanned with 1 cm range noise.
std::vector<std::vector<float>> makeSequence() {
  std::mt19937 generator(3);
  std::normal_distribution<double> noise(0.0, 0.01);
  using V = Eigen::Vector2d;
  const std::vector<std::pair<V, V>> walls = {
      {V(-5, -4), V(5, -4)}, {V(5, -4), V(5, 4)}, {V(5, 4), V(-5, 4)}, {V(-5, 4), V(-5, -4)},
      {V(-2, -2), V(-1.2, -2)}, {V(-1.2, -2), V(-1.2, -1.4)}, {V(2, 1), V(3, 1.5)}, {V(3, 1.5), V(2.8, 2.2)}};
  const std::vector<std::pair<V, double>> pillars = {{V(1, 2.5), 0.2}, {V(-3, 2), 0.15}, {V(3.5, -2.5), 0.25}};
  std::vector<std::vector<float>> sequence;
  for (int scan = 0; scan < kSequence; ++scan) {
    const double t = scan / kRate;
    const double phase = std::fmod(t, 8.0);
    const lmo::Pose2 robot(-3.0 + 0.5 * std::min(phase, 8.0 - phase), 0.0, 0.05 * std::sin(t));
    std::vector<std::pair<V, double>> circles = pillars;
    circles.push_back({V(-1.0 + std::fmod(t, 4.0), -3.0), 0.15});
    circles.push_back({V(0.5, 3.0 - std::fmod(t, 5.0)), 0.15});
    std::vector<float> ranges(kBeams);
    const V origin(robot.x, robot.y);
    for (std::size_t beam = 0; beam < kBeams; ++beam) {
      const double angle = robot.yaw + kAngleMin + beam * kAngleIncrement;
      const V direction(std::cos(angle), std::sin(angle));
      double nearest = std::numeric_limits<double>::infinity();
      for (const auto& wall : walls) nearest = std::min(nearest, raySegment(origin, direction, wall.first, wall.second));
      for (const auto& circle : circles) nearest = std::min(nearest, rayCircle(origin, direction, circle.first, circle.second));
      ranges[beam] = static_cast<float>(nearest + noise(generator));
    }
    sequence.push_back(std::move(ranges));
  }
  return sequence;
}

const std::vector<std::vector<float>>& sequence() {
  static const std::vector<std::vector<float>> scans = makeSequence();
  return scans;
}

lmo::ScanGeometry geometry() {
  lmo::ScanGeometry g;
  g.angle_min = static_cast<float>(kAngleMin);
  g.angle_increment = static_cast<float>(kAngleIncrement);
  g.range_min = 0.1f;
  g.range_max = 30.0f;
  return g;
}

/// Perception of the whole sequence, done once.
const std::vector<lmo::ScanFeatures>& perceived() {
  static const std::vector<lmo::ScanFeatures> features = [] {
    std::vector<lmo::ScanFeatures> all;
    lmo::ScanPerception perception;
    for (const auto& ranges : sequence()) all.push_back(perception.process(lmo::ScanView(ranges, geometry())));
    return all;
  }();
  return features;
}

/// The full pipeline of the nodelet: perception, then MotionDetector (ICP included).
void BM_FullPipeline(benchmark::State& state) {
  lmo::ScanPerception perception;
  lmo::MotionDetector detector;
  const auto& scans = sequence();
  std::size_t k = 0;
  double loop_offset = 0.0;
  for (auto _ : state) {
    if (k == scans.size()) {  // keep stamps increasing over repetitions of the sequence
      k = 0;
      loop_offset += scans.size() / kRate;
    }
    const auto& features = perception.process(lmo::ScanView(scans[k], geometry()));
    benchmark::DoNotOptimize(detector.process(features, loop_offset + k / kRate));
    ++k;
  }
}
BENCHMARK(BM_FullPipeline)->Unit(benchmark::kMicrosecond);

/// MRPT ICP laser odometry alone (key scan, constant-velocity guess).
void BM_LaserOdometry(benchmark::State& state) {
  lmo::LaserOdometry odometry;
  const auto& features = perceived();
  std::size_t k = 0;
  double loop_offset = 0.0;
  for (auto _ : state) {
    if (k == features.size()) {
      k = 0;
      loop_offset += features.size() / kRate;
    }
    benchmark::DoNotOptimize(odometry.update(features[k].points, loop_offset + k / kRate));
    ++k;
  }
}
BENCHMARK(BM_LaserOdometry)->Unit(benchmark::kMicrosecond);

/// Everything but ICP: perception, correspondence, displacement and tracking, with the sensor
/// poses from a first odometry pass.
void BM_PipelineWithoutIcp(benchmark::State& state) {
  static const std::vector<lmo::Pose2> poses = [] {
    std::vector<lmo::Pose2> all;
    lmo::LaserOdometry odometry;
    for (std::size_t k = 0; k < perceived().size(); ++k) all.push_back(odometry.update(perceived()[k].points, k / kRate).pose);
    return all;
  }();
  const auto& scans = sequence();
  lmo::ScanPerception perception;
  lmo::SignificantPointMatcher matcher;
  lmo::DisplacementEstimator estimator;
  lmo::ObjectTracker tracker;
  std::vector<lmo::SignificantPoint> previous;
  std::size_t k = 0;
  double loop_offset = 0.0;
  for (auto _ : state) {
    if (k == scans.size()) {
      k = 0;
      loop_offset += scans.size() / kRate;
      previous.clear();
      tracker.reset();
    }
    const auto& features = perception.process(lmo::ScanView(scans[k], geometry()));
    const lmo::Pose2 motion = k > 0 ? poses[k - 1].inverse() * poses[k] : lmo::Pose2();
    const auto& pairs = matcher.match(previous, motion, features.significant_points, 0.21);
    const auto& displacements = estimator.estimate(previous, matcher.movedPrevious(), features, pairs);
    benchmark::DoNotOptimize(tracker.update(loop_offset + k / kRate, poses[k], features, previous, pairs, displacements));
    previous = features.significant_points;
    ++k;
  }
}
BENCHMARK(BM_PipelineWithoutIcp)->Unit(benchmark::kMicrosecond);

/// Correspondence, displacement and tracking alone (the second half of the paper without ICP).
void BM_MatchingAndTracking(benchmark::State& state) {
  const auto& features = perceived();
  lmo::SignificantPointMatcher matcher;
  lmo::DisplacementEstimator estimator;
  lmo::ObjectTracker tracker;
  std::size_t k = 1;
  double loop_offset = 0.0;
  for (auto _ : state) {
    if (k == features.size()) {
      k = 1;
      loop_offset += features.size() / kRate;
      tracker.reset();
    }
    const auto& previous = features[k - 1].significant_points;
    const auto& pairs = matcher.match(previous, lmo::Pose2(), features[k].significant_points, 0.21);
    const auto& displacements = estimator.estimate(previous, matcher.movedPrevious(), features[k], pairs);
    benchmark::DoNotOptimize(tracker.update(loop_offset + k / kRate, lmo::Pose2(), features[k], previous, pairs, displacements));
    ++k;
  }
}
BENCHMARK(BM_MatchingAndTracking)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
