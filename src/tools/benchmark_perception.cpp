// Per-scan perception (segmentation, simplification, significant points) on 1081-beam Hokuyo
// UTM-30LX-like scans of a furnished office with people, with a reference: the conversion of the same scan to
// Cartesian points, the least any consumer of a scan does.
//
//   benchmark_perception --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "laser_moving_obstacles/core/scan_perception.h"
#include "synthetic_room.h"

using namespace laser_moving_obstacles;

namespace {

const ScanGeometry kUtm30lx = testing_support::SyntheticScanner().geometry;
constexpr std::size_t kBeams = 1081;

/// The office of officeWithWalkers() at time t, with 10 mm range noise.
std::vector<float> furnishedRoomScan(unsigned seed) { return testing_support::officeScan(0.25 * seed, 0.01, seed); }

void BM_PointsOnly(benchmark::State& state) {
  const std::vector<float> ranges = furnishedRoomScan(1);
  const ScanView scan(ranges, kUtm30lx);
  std::vector<Point2> directions(kBeams), points(kBeams);
  for (std::size_t beam = 0; beam < kBeams; ++beam) {
    directions[beam] = Point2(std::cos(scan.angle(beam)), std::sin(scan.angle(beam)));
  }
  for (auto _ : state) {
    for (std::size_t beam = 0; beam < kBeams; ++beam) points[beam] = directions[beam] * scan.range(beam);
    benchmark::DoNotOptimize(points.data());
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

}  // namespace

BENCHMARK_MAIN();
