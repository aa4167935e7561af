// The grid that finds the positions near a place without comparing every pair.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "laser_moving_obstacles/core/neighbour_grid.h"

using namespace laser_moving_obstacles;

namespace {

/// The positions within `radius` of `place` that the grid offers, ascending; each must be offered once.
std::vector<std::uint32_t> nearFromGrid(const NeighbourGrid& grid, const std::vector<Eigen::Vector2d>& positions,
                                        const Eigen::Vector2d& place, double radius) {
  std::vector<std::uint32_t> offered, near;
  grid.forEachCandidate(place, [&](std::uint32_t k) { offered.push_back(k); });
  std::sort(offered.begin(), offered.end());
  EXPECT_EQ(std::adjacent_find(offered.begin(), offered.end()), offered.end()) << "a position offered twice";
  for (const std::uint32_t k : offered) {
    EXPECT_LT(k, positions.size()) << "a position of another build";
    if (k < positions.size() && (positions[k] - place).norm() <= radius) near.push_back(k);
  }
  return near;
}

std::vector<std::uint32_t> nearByEveryPair(const std::vector<Eigen::Vector2d>& positions, const Eigen::Vector2d& place,
                                           double radius) {
  std::vector<std::uint32_t> near;
  for (std::uint32_t k = 0; k < positions.size(); ++k)
    if ((positions[k] - place).norm() <= radius) near.push_back(k);
  return near;
}

}  // namespace

TEST(NeighbourGrid, OffersEveryPositionWithinTheRadiusAsComparingEveryPairWould) {
  std::mt19937 random(3);
  std::uniform_real_distribution<double> coordinate(-20.0, 20.0);
  std::vector<Eigen::Vector2d> positions;
  for (int k = 0; k < 600; ++k) positions.emplace_back(coordinate(random), coordinate(random));
  // Some on cell borders, exactly the radius apart, and far from the origin.
  positions.emplace_back(0.0, 0.0);
  positions.emplace_back(0.5, 0.0);
  positions.emplace_back(-0.5, -0.5);
  positions.emplace_back(1e7, -1e7);
  positions.emplace_back(1e7 + 0.3, -1e7);
  // Few positions (every one a candidate) and many (filed in cells).
  for (const std::size_t count : {std::size_t{20}, positions.size()}) {
    const std::vector<Eigen::Vector2d> some(positions.end() - static_cast<std::ptrdiff_t>(count), positions.end());
    for (const double radius : {0.0, 0.05, 0.5, 2.0}) {
      NeighbourGrid grid;
      grid.build(some, radius);
      for (const Eigen::Vector2d& place : some)
        EXPECT_EQ(nearFromGrid(grid, some, place, radius), nearByEveryPair(some, place, radius))
            << count << " positions, radius " << radius << " at " << place.transpose();
    }
  }
}

TEST(NeighbourGrid, OffersEveryPairWithinTheRadiusOnceAsComparingEveryPairWould) {
  std::mt19937 random(5);
  std::uniform_real_distribution<double> coordinate(-10.0, 10.0);
  std::vector<Eigen::Vector2d> positions;
  for (int k = 0; k < 400; ++k) positions.emplace_back(coordinate(random), coordinate(random));
  positions.emplace_back(std::numeric_limits<double>::quiet_NaN(), 0.0);
  for (const std::size_t count : {std::size_t{30}, positions.size()}) {
    const std::vector<Eigen::Vector2d> some(positions.end() - static_cast<std::ptrdiff_t>(count), positions.end());
    for (const double radius : {0.0, 0.5, 2.0}) {
      NeighbourGrid grid;
      grid.build(some, radius);
      std::vector<std::pair<std::uint32_t, std::uint32_t>> offered, near, expected;
      grid.forEachPair([&](std::uint32_t a, std::uint32_t b) { offered.emplace_back(a, b); });
      for (const auto& pair : offered) {
        ASSERT_LT(pair.first, pair.second);
        if ((some[pair.first] - some[pair.second]).norm() <= radius) near.push_back(pair);
      }
      std::sort(offered.begin(), offered.end());
      EXPECT_EQ(std::adjacent_find(offered.begin(), offered.end()), offered.end()) << "a pair offered twice";
      std::sort(near.begin(), near.end());
      for (std::uint32_t a = 0; a < some.size(); ++a)
        for (std::uint32_t b = a + 1; b < some.size(); ++b)
          if ((some[a] - some[b]).norm() <= radius) expected.emplace_back(a, b);
      EXPECT_EQ(near, expected) << count << " positions, radius " << radius;
    }
  }
}

TEST(NeighbourGrid, APositionThatIsNotFiniteIsNearNothing) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<Eigen::Vector2d> positions = {{nan, 0.0}, {1.0, 1.0}, {inf, 1.0}, {1.1, 1.0}};
  NeighbourGrid grid;
  grid.build(positions, 0.5);
  EXPECT_EQ(nearFromGrid(grid, positions, {1.0, 1.0}, 0.5), (std::vector<std::uint32_t>{1, 3}));
  std::vector<std::uint32_t> offered;
  grid.forEachCandidate({nan, 1.0}, [&](std::uint32_t k) { offered.push_back(k); });
  EXPECT_TRUE(offered.empty());
}

TEST(NeighbourGrid, ABuildForgetsThePositionsOfTheOneBefore) {
  NeighbourGrid grid;
  grid.build({{0.0, 0.0}, {0.1, 0.0}}, 0.5);
  const std::vector<Eigen::Vector2d> positions = {{5.0, 5.0}};
  grid.build(positions, 0.5);
  EXPECT_TRUE(nearFromGrid(grid, positions, {0.0, 0.0}, 0.5).empty());
  EXPECT_EQ(nearFromGrid(grid, positions, {5.2, 5.0}, 0.5), (std::vector<std::uint32_t>{0}));
}
