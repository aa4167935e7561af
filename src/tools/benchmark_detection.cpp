// Google Benchmark of the detection pipeline on a 1081-beam UTM-30LX-like scan at 40 Hz: laser
// odometry (MRPT ICP) alone, and everything else (perception, correspondence, displacement,
// tracking) alone. Run with --benchmark_repetitions=N --benchmark_report_aggregates_only=true for
// medians.

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "laser_moving_obstacles/core/correspondence.h"
#include "laser_moving_obstacles/core/displacement.h"
#include "laser_moving_obstacles/core/laser_odometry.h"
#include "laser_moving_obstacles/core/motion_detector.h"
#include "laser_moving_obstacles/core/object_tracker.h"
#include "laser_moving_obstacles/core/scan_perception.h"
#include "synthetic_room.h"

namespace lmo = laser_moving_obstacles;

namespace {

constexpr double kRate = 40.0;  // Hz
constexpr int kSequence = 400;  // scans, 10 s

/// The office of officeWithWalkers(): a robot driving at 0.5 m/s and two people walking at
/// 1 m/s, scanned at 40 Hz with 1 cm range noise.
std::vector<std::vector<float>> makeSequence() {
  std::vector<std::vector<float>> sequence;
  for (int scan = 0; scan < kSequence; ++scan) {
    sequence.push_back(lmo::testing_support::officeScan(scan / kRate, 0.01, static_cast<unsigned>(scan + 1)));
  }
  return sequence;
}

const std::vector<std::vector<float>>& sequence() {
  static const std::vector<std::vector<float>> scans = makeSequence();
  return scans;
}

lmo::ScanGeometry geometry() { return lmo::testing_support::SyntheticScanner().geometry; }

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
