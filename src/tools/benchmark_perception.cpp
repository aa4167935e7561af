// Per-scan perception (segmentation, simplification, significant points) on a 1081-beam Hokuyo
// UTM-30LX-like scan of a furnished room, with a reference: the conversion of the same scan to
// Cartesian points, the least any consumer of a scan does.
//
//   benchmark_perception --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "laser_moving_obstacles/core/scan_perception.h"

using namespace laser_moving_obstacles;

namespace {

const ScanGeometry kUtm30lx{static_cast<float>(-0.75 * M_PI), static_cast<float>(0.25 * M_PI / 180.0), 0.1f, 30.f};
constexpr std::size_t kBeams = 1081;

/// A room 8 m x 6 m around the sensor, with boxes, a round pillar and chair and table legs, seen
/// with 10 mm range noise.
std::vector<float> furnishedRoomScan(unsigned seed) {
  struct Circle { double x, y, r; };
  struct Segment { double x0, y0, x1, y1; };
  std::vector<Segment> segments = {{-3, -3, 5, -3}, {5, -3, 5, 3}, {5, 3, -3, 3}, {-3, 3, -3, -3},
                                   {2, -1, 2.5, -1}, {2.5, -1, 2.5, -0.5}, {2.5, -0.5, 2, -0.5}, {2, -0.5, 2, -1},
                                   {1, 1.5, 1.6, 2.1}, {1.6, 2.1, 1.2, 2.5}};
  std::vector<Circle> circles = {{3.5, 1.0, 0.3}};
  for (int i = 0; i < 4; ++i) circles.push_back({-1.5 + 0.5 * (i % 2), 1.0 + 0.5 * (i / 2), 0.02});
  for (int i = 0; i < 4; ++i) circles.push_back({3.0 + 0.8 * (i % 2), -2.0 + 0.6 * (i / 2), 0.03});
  std::mt19937 generator(seed);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<float> ranges(kBeams);
  for (std::size_t beam = 0; beam < kBeams; ++beam) {
    const double angle = kUtm30lx.angle_min + beam * static_cast<double>(kUtm30lx.angle_increment);
    const double dx = std::cos(angle), dy = std::sin(angle);
    double nearest = std::numeric_limits<double>::infinity();
    for (const Segment& s : segments) {
      const double ex = s.x1 - s.x0, ey = s.y1 - s.y0;
      const double denominator = dx * ey - dy * ex;
      if (std::fabs(denominator) < 1e-12) continue;
      const double t = (s.x0 * ey - s.y0 * ex) / denominator;
      const double u = (s.x0 * dy - s.y0 * dx) / denominator;
      if (t > 0 && u >= 0 && u <= 1) nearest = std::min(nearest, t);
    }
    for (const Circle& c : circles) {
      const double along = dx * c.x + dy * c.y;
      const double discriminant = along * along - (c.x * c.x + c.y * c.y - c.r * c.r);
      if (discriminant >= 0) nearest = std::min(nearest, along - std::sqrt(discriminant));
    }
    ranges[beam] = static_cast<float>(nearest + noise(generator));
  }
  return ranges;
}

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
