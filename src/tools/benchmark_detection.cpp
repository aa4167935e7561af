// Google Benchmark of the detection pipeline on a 1081-beam UTM-30LX-like scan at 40 Hz: the
// whole pipeline (with the time of everything but ICP as a counter, and as a ratio to the
// reference of benchmark_perception timed between its scans), laser odometry (MRPT ICP) alone, the
// stages after perception alone, and tracking against the number of objects in view (a crowd).
// Run with --benchmark_repetitions=N --benchmark_report_aggregates_only=true for medians.

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <vector>

#include "laser_moving_obstacles/core/correspondence.h"
#include "laser_moving_obstacles/core/displacement.h"
#include "laser_moving_obstacles/core/group_tracker.h"
#include "laser_moving_obstacles/core/laser_odometry.h"
#include "laser_moving_obstacles/core/motion_detector.h"
#include "laser_moving_obstacles/core/object_tracker.h"
#include "laser_moving_obstacles/core/scan_perception.h"
#include "polar_reference.h"
#include "synthetic_crowd.h"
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

/// Plays `count` recorded scans at kRate round and round, from scan `first`, with stamps that keep
/// increasing: each round starts `gap` (s) after the last scan of the one before.
class ScanLoop {
 public:
  ScanLoop(std::size_t count, std::size_t first = 0, double gap = 1.0 / kRate)
      : count_(count), first_(first), gap_(gap), index_(first) {}
  std::size_t index() const { return index_; }
  double stamp() const { return offset_ + static_cast<double>(index_) / kRate; }
  /// Moves to the next scan; true when that starts a new round.
  bool advance() {
    if (++index_ < count_) return false;
    offset_ += static_cast<double>(count_ - 1) / kRate + gap_;
    index_ = first_;
    return true;
  }

 private:
  std::size_t count_, first_;
  double gap_;
  std::size_t index_;
  double offset_ = 0.0;
};

/// The reference (benchmark_perception's BM_PointsOnly) is timed this many times after each scan
/// of the full pipeline, on that scan.
constexpr int kReferenceRuns = 16;

/// Seconds spent in each stage but ICP over a benchmark's iterations, reported per scan in us,
/// and in the reference runs between them.
struct StageSums {
  double perception = 0.0, correspondence = 0.0, displacement = 0.0, tracking = 0.0;
  double reference = 0.0;
  long reference_runs = 0;

  void add(double perception_time, const lmo::StageTimings& timings) {
    perception += perception_time;
    correspondence += timings.correspondence;
    displacement += timings.displacement;
    tracking += timings.tracking;
  }

  /// Everything the nodelet does per scan except ICP (perception, matching, displacement,
  /// tracking, grouping, static-surface check), as measured inside the same runs.
  double allButIcp() const { return perception + correspondence + displacement + tracking; }

  void report(benchmark::State& state) const {
    const auto perScan = [](double seconds) {
      return benchmark::Counter(seconds * 1e6, benchmark::Counter::kAvgIterations);
    };
    state.counters["all_but_icp_us"] = perScan(allButIcp());
    state.counters["perception_us"] = perScan(perception);
    state.counters["correspondence_us"] = perScan(correspondence);
    state.counters["displacement_us"] = perScan(displacement);
    state.counters["tracking_us"] = perScan(tracking);
    // Under the same load as the stages, scan by scan: the ratio does not drift with the machine's
    // speed between benchmarks, as BM_PointsOnly's, run minutes apart in another program, can.
    if (reference_runs > 0) {
      const double one_reference = reference / static_cast<double>(reference_runs);
      const double scans = static_cast<double>(state.iterations());
      state.counters["reference_ns"] = one_reference * 1e9;
      state.counters["all_but_icp_per_reference"] = allButIcp() / scans / one_reference;
    }
  }
};

/// The full pipeline of the nodelet: perception, then MotionDetector (ICP included).
void BM_FullPipeline(benchmark::State& state) {
  lmo::ScanPerception perception;
  lmo::MotionDetector detector;
  const auto& scans = sequence();
  lmo::testing_support::PolarReference reference(geometry(), scans.front().size());
  ScanLoop loop(scans.size());
  StageSums stages;
  for (auto _ : state) {
    const std::size_t k = loop.index();
    const auto start = std::chrono::steady_clock::now();
    const auto& features = perception.process(lmo::ScanView(scans[k], geometry()));
    const double perception_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const lmo::DetectionResult& result = detector.process(features, loop.stamp());
    benchmark::DoNotOptimize(result);
    stages.add(perception_time, result.timings);
    state.PauseTiming();
    const auto reference_start = std::chrono::steady_clock::now();
    for (int run = 0; run < kReferenceRuns; ++run) {
      benchmark::DoNotOptimize(reference.convert(scans[k]).data());
      benchmark::ClobberMemory();
    }
    stages.reference += std::chrono::duration<double>(std::chrono::steady_clock::now() - reference_start).count();
    stages.reference_runs += kReferenceRuns;
    state.ResumeTiming();
    loop.advance();
  }
  stages.report(state);
}
BENCHMARK(BM_FullPipeline)->Unit(benchmark::kMicrosecond);

/// A full turn of `beams` beams at 10 Hz in a 6 m square room with a person (a 0.2 m circle)
/// walking across at 1 m/s, 10 mm range noise: how the whole pipeline grows with the beams of a
/// dense scanner. 20 scans, replayed with increasing stamps.
void BM_DenseFullPipeline(benchmark::State& state) {
  lmo::testing_support::SyntheticScanner scanner;
  scanner.beams = static_cast<std::size_t>(state.range(0));
  scanner.noise_sigma = 0.01;
  scanner.geometry.angle_min = static_cast<float>(-M_PI);
  scanner.geometry.angle_increment = static_cast<float>(2.0 * M_PI / static_cast<double>(scanner.beams));
  using lmo::testing_support::Shape;
  constexpr double kDenseRate = 10.0;
  std::vector<std::vector<float>> scans;
  for (int scan = 0; scan < 20; ++scan) {
    scanner.seed = static_cast<unsigned>(scan + 1);
    scans.push_back(scanner.scan({Shape::segment({-3.0, -3.0}, {3.0, -3.0}), Shape::segment({3.0, -3.0}, {3.0, 3.0}),
                                  Shape::segment({3.0, 3.0}, {-3.0, 3.0}), Shape::segment({-3.0, 3.0}, {-3.0, -3.0}),
                                  Shape::circle({-2.0 + scan / kDenseRate, 1.0}, 0.2)}));
  }
  lmo::ScanPerception perception;
  lmo::MotionDetector detector;
  std::size_t k = 0;
  StageSums stages;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const auto& features = perception.process(lmo::ScanView(scans[k % scans.size()], scanner.geometry));
    const double perception_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const lmo::DetectionResult& result = detector.process(features, static_cast<double>(k) / kDenseRate);
    benchmark::DoNotOptimize(result);
    stages.add(perception_time, result.timings);
    ++k;
  }
  stages.report(state);
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_DenseFullPipeline)->RangeMultiplier(4)->Range(1 << 12, 1 << 18)->Unit(benchmark::kMillisecond)->Complexity();

/// MRPT ICP laser odometry alone (key scan, constant-velocity guess).
void BM_LaserOdometry(benchmark::State& state) {
  lmo::LaserOdometry odometry;
  const auto& features = perceived();
  ScanLoop loop(features.size());
  for (auto _ : state) {
    benchmark::DoNotOptimize(odometry.update(features[loop.index()].points, loop.stamp()));
    loop.advance();
  }
}
BENCHMARK(BM_LaserOdometry)->Unit(benchmark::kMicrosecond);

/// Correspondence, motion support, displacement, tracking and grouping alone (the second half of
/// the paper without ICP).
void BM_MatchingAndTracking(benchmark::State& state) {
  const auto& features = perceived();
  lmo::SignificantPointMatcher matcher;
  lmo::MotionSupport support;
  const lmo::RangeNoiseModel noise;
  lmo::DisplacementEstimator estimator;
  lmo::ObjectTracker tracker;
  lmo::GroupTracker groups;
  std::vector<lmo::TrackedObject> objects;
  ScanLoop loop(features.size(), 1);
  for (auto _ : state) {
    const std::size_t k = loop.index();
    const double stamp = loop.stamp();
    const auto& previous = features[k - 1].significant_points;
    const auto& pairs = matcher.match(previous, lmo::Pose2(), features[k].significant_points, 0.21,
                                      lmo::PointRoles::Same);
    const auto& current_support = support.update(features[k], stamp, lmo::Pose2(), tracker.params().window_duration,
                                                 lmo::maxShadowSpeed(tracker.params()), noise);
    const auto& displacements = estimator.estimate(previous, matcher.movedPrevious(), features[k], pairs,
                                                   &support.previous(), &current_support);
    objects = tracker.update(stamp, lmo::Pose2(), features[k], previous, pairs, displacements);
    groups.update(stamp, features[k], tracker.params(), objects, tracker.ids());
    benchmark::DoNotOptimize(objects.data());
    if (loop.advance()) {
      tracker.reset();
      groups.reset();
      support.reset();
    }
  }
}
BENCHMARK(BM_MatchingAndTracking)->Unit(benchmark::kMicrosecond);

/// Tracking, classification, grouping, people, static-surface checks and hidden objects (the
/// detector's `tracking` stage) of a standing robot in crowdedHall() with range(0) people: its
/// time per scan against the objects in view (about 6 per person), to show how it grows.
void BM_CrowdTracking(benchmark::State& state) {
  const int people = static_cast<int>(state.range(0));
  lmo::testing_support::SyntheticScanner scanner;
  scanner.noise_sigma = 0.01;
  lmo::ScanPerception perception;
  std::vector<lmo::ScanFeatures> features;
  double objects = 0.0;
  constexpr int kCrowdScans = 200;  // 5 s at 40 Hz
  for (int scan = 0; scan < kCrowdScans; ++scan) {
    scanner.seed = static_cast<unsigned>(scan + 1);
    const auto ranges = scanner.scan(lmo::testing_support::crowdedHall(scan / kRate, people));
    features.push_back(perception.process(lmo::ScanView(ranges, scanner.geometry)));
    objects += static_cast<double>(features.back().objects.size());
  }
  lmo::MotionDetector detector;
  // A gap longer than max_scan_interval between rounds: the detector forgets its tracks, as the
  // people start over.
  ScanLoop loop(features.size(), 0, 1.0 / kRate + 2.0 * detector.params().max_scan_interval);
  for (auto _ : state) {
    const lmo::DetectionResult& result = detector.process(features[loop.index()], loop.stamp());
    benchmark::DoNotOptimize(result);
    state.SetIterationTime(result.timings.tracking);
    loop.advance();
  }
  state.counters["objects_in_view"] = objects / kCrowdScans;
  state.SetComplexityN(static_cast<benchmark::IterationCount>(objects / kCrowdScans));
}
BENCHMARK(BM_CrowdTracking)->Arg(5)->Arg(10)->Arg(20)->Arg(40)->UseManualTime()->Unit(benchmark::kMicrosecond)->Complexity();

}  // namespace

BENCHMARK_MAIN();
