#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "laser_moving_obstacles/core/leg_end_search.h"

using namespace laser_moving_obstacles;

namespace {

/// A noisy polyline of `count` vertices: a random walk of `step` m per vertex with turns, as a
/// dense scan's simplified outline is; its vertices are every other point.
struct Polyline {
  std::vector<Point2> points;
  std::vector<std::uint32_t> vertices;
};

Polyline randomPolyline(std::size_t count, float step, unsigned seed) {
  std::mt19937 generator(seed);
  std::normal_distribution<float> noise(0.f, step);
  std::uniform_real_distribution<float> turn(-0.3f, 0.3f);
  Polyline line;
  float heading = 0.f;
  Point2 at(1.f, 0.f);
  for (std::size_t k = 0; k < 2 * count; ++k) {
    heading += turn(generator);
    at += Point2(std::cos(heading), std::sin(heading)) * step + Point2(noise(generator), noise(generator));
    line.points.push_back(at);
    if (k % 2 == 0) line.vertices.push_back(static_cast<std::uint32_t>(k));
  }
  return line;
}

/// The plain walk the search must agree with.
std::size_t walkBackward(const LegEndSearch& search, std::size_t i) {
  std::size_t k = i;
  while (k > 0 && search.near(k, i)) --k;
  return k;
}
std::size_t walkForward(const LegEndSearch& search, std::size_t i, std::size_t count) {
  std::size_t k = i;
  while (k + 1 < count && search.near(k, i)) ++k;
  return k;
}

}  // namespace

// Legs of a few vertices (the walk) and of hundreds (the tree), on lines that wander back near
// themselves: every vertex gets the ends the plain walk finds.
TEST(LegEndSearch, AgreesWithThePlainWalk) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    for (const float step : {0.05f, 0.004f, 0.0005f}) {
      const std::size_t count = 50 + 97 * seed;
      const Polyline line = randomPolyline(count, step, seed);
      LegEndSearch search;
      for (const float min_leg : {0.f, 0.01f, 0.1f, 0.5f}) {
        search.reset(line.points.data(), line.vertices.data(), count, min_leg * min_leg);
        for (std::size_t i = 0; i < count; ++i) {
          ASSERT_EQ(search.backward(i), walkBackward(search, i)) << seed << " " << step << " " << min_leg << " " << i;
          ASSERT_EQ(search.forward(i), walkForward(search, i, count)) << seed << " " << step << " " << min_leg << " " << i;
        }
      }
    }
  }
}

TEST(LegEndSearch, ShortPolylines) {
  const Polyline line = randomPolyline(3, 0.05f, 1);
  LegEndSearch search;
  for (std::size_t count = 1; count <= 3; ++count) {
    search.reset(line.points.data(), line.vertices.data(), count, 0.01f);
    for (std::size_t i = 0; i < count; ++i) {
      EXPECT_EQ(search.backward(i), walkBackward(search, i));
      EXPECT_EQ(search.forward(i), walkForward(search, i, count));
    }
  }
}

// A polyline whose every vertex lies within mLen of every other: no leg is long enough, and the
// answers are the ends of the polyline, found without walking it from each vertex.
TEST(LegEndSearch, NoLongLeg) {
  const std::size_t count = 5000;
  const Polyline line = randomPolyline(count, 1e-6f, 3);
  LegEndSearch search;
  search.reset(line.points.data(), line.vertices.data(), count, 1.f);
  for (std::size_t i = 0; i < count; ++i) {
    EXPECT_EQ(search.backward(i), 0u);
    EXPECT_EQ(search.forward(i), count - 1);
  }
}
