// Per-scan perception (segmentation, simplification, significant points) on 1081-beam Hokuyo
// UTM-30LX-like scans of a furnished office with people, with a reference: the conversion of the same scan to
// Cartesian points, the least any consumer of a scan does.
//
//   benchmark_perception --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "laser_moving_obstacles/core/scan_perception.h"
#include "polar_reference.h"
#include "synthetic_room.h"

using namespace laser_moving_obstacles;

namespace {

const ScanGeometry kUtm30lx = testing_support::SyntheticScanner().geometry;
constexpr std::size_t kBeams = 1081;

/// The office of officeWithWalkers() at time t, with 10 mm range noise.
std::vector<float> furnishedRoomScan(unsigned seed) { return testing_support::officeScan(0.25 * seed, 0.01, seed); }

void BM_PointsOnly(benchmark::State& state) {
  const std::vector<float> ranges = furnishedRoomScan(1);
  testing_support::PolarReference reference(kUtm30lx, kBeams);
  for (auto _ : state) {
    benchmark::DoNotOptimize(reference.convert(ranges).data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_PointsOnly);

void BM_ScanPerception(benchmark::State& state) {
  std::vector<std::vector<float>> scans;
  for (unsigned seed = 1; seed <= 16; ++seed) scans.push_back(furnishedRoomScan(seed));
  ScanPerception perception;
  std::size_t i = 0, objects = 0, points = 0;
  for (auto _ : state) {
    const ScanFeatures& features = perception.process(ScanView(scans[i++ % scans.size()], kUtm30lx));
    objects += features.objects.size();
    points += features.significant_points.size();
    benchmark::DoNotOptimize(features.significant_points.data());
  }
  state.counters["objects/scan"] = benchmark::Counter(static_cast<double>(objects) / state.iterations());
  state.counters["significant_points/scan"] = benchmark::Counter(static_cast<double>(points) / state.iterations());
}
BENCHMARK(BM_ScanPerception)->Unit(benchmark::kMicrosecond);

/// The office scans of BM_ScanPerception, each with its points and features, for the stages alone.
struct PerceivedScan {
  std::vector<float> ranges;
  ScanFeatures features;
};

std::vector<PerceivedScan> perceivedScans(const PerceptionParams& params) {
  std::vector<PerceivedScan> scans;
  ScanPerception perception(params);
  for (unsigned seed = 1; seed <= 16; ++seed) {
    PerceivedScan scan{furnishedRoomScan(seed), {}};
    scan.features = perception.process(ScanView(scan.ranges, kUtm30lx));
    scans.push_back(std::move(scan));
  }
  return scans;
}

/// Runs one stage of the perception, `stage(params, scan, features)`, over scans perceived for it
/// alone; a stage clears what it fills, so it can run again on the same features.
template <typename Stage>
void runStage(benchmark::State& state, Stage stage) {
  const PerceptionParams params;
  std::vector<PerceivedScan> scans = perceivedScans(params);
  std::size_t i = 0;
  for (auto _ : state) {
    PerceivedScan& scan = scans[i++ % scans.size()];
    stage(params, ScanView(scan.ranges, scan.features.geometry), scan.features);
    benchmark::DoNotOptimize(scan.features.objects.data());
    benchmark::ClobberMemory();
  }
}

// The stages below are BM_ScanPerception's parts (ScanPerception::process runs them in this order).
void BM_Segmentation(benchmark::State& state) {
  ScanSegmenter segmenter;
  runStage(state, [&](const PerceptionParams& params, const ScanView& scan, ScanFeatures& features) {
    segmenter.segment(scan, params.segmentation, params.noise, features);  // clears the later stages
  });
}
BENCHMARK(BM_Segmentation)->Unit(benchmark::kMicrosecond);

void BM_Simplification(benchmark::State& state) {
  runStage(state, [](const PerceptionParams& params, const ScanView&, ScanFeatures& features) {
    simplifyObjects(params.simplification, features);
  });
}
BENCHMARK(BM_Simplification)->Unit(benchmark::kMicrosecond);

void BM_SignificantPoints(benchmark::State& state) {
  SignificantPointFinder finder;
  runStage(state, [&](const PerceptionParams& params, const ScanView& scan, ScanFeatures& features) {
    finder.find(scan, params.significant_points, params.noise, features);
  });
}
BENCHMARK(BM_SignificantPoints)->Unit(benchmark::kMicrosecond);

/// A full turn of `beams` beams in a 6 m square room whose one wall is wavy (10 cm waves every
/// 0.5 m), with 10 mm range noise: how the perception grows with the beams of a dense scanner.
std::vector<float> denseFullTurn(std::size_t beams, ScanGeometry& geometry) {
  testing_support::SyntheticScanner scanner;
  scanner.beams = beams;
  scanner.noise_sigma = 0.01;
  scanner.geometry.angle_min = static_cast<float>(-M_PI);
  scanner.geometry.angle_increment = static_cast<float>(2.0 * M_PI / static_cast<double>(beams));
  using testing_support::Shape;
  std::vector<Shape> room = {Shape::segment({-3.0, -3.0}, {3.0, -3.0}), Shape::segment({3.0, -3.0}, {3.0, 3.0}),
                             Shape::segment({3.0, 3.0}, {-3.0, 3.0})};
  for (int k = 0; k < 120; ++k) {  // the wavy wall at x = -3, in 5 cm pieces
    const auto at = [](int piece) {
      const double y = 3.0 - 0.05 * piece;
      return Eigen::Vector2d(-3.0 + 0.05 * std::sin(2.0 * M_PI * y / 0.5), y);
    };
    room.push_back(Shape::segment(at(k), at(k + 1)));
  }
  geometry = scanner.geometry;
  return scanner.scan(room);
}

void BM_DenseFullTurn(benchmark::State& state) {
  ScanGeometry geometry;
  const std::vector<float> ranges = denseFullTurn(static_cast<std::size_t>(state.range(0)), geometry);
  ScanPerception perception;
  for (auto _ : state) {
    const ScanFeatures& features = perception.process(ScanView(ranges, geometry));
    benchmark::DoNotOptimize(features.significant_points.data());
  }
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_DenseFullTurn)->RangeMultiplier(2)->Range(25000, 400000)->Unit(benchmark::kMillisecond)->Complexity();

void BM_DenseSignificantPoints(benchmark::State& state) {
  ScanGeometry geometry;
  const std::vector<float> ranges = denseFullTurn(static_cast<std::size_t>(state.range(0)), geometry);
  const PerceptionParams params;
  ScanPerception perception(params);
  ScanFeatures features = perception.process(ScanView(ranges, geometry));
  SignificantPointFinder finder;
  for (auto _ : state) {
    finder.find(ScanView(ranges, geometry), params.significant_points, params.noise, features);
    benchmark::DoNotOptimize(features.significant_points.data());
  }
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_DenseSignificantPoints)->RangeMultiplier(2)->Range(25000, 400000)->Unit(benchmark::kMillisecond)->Complexity();

}  // namespace

BENCHMARK_MAIN();
