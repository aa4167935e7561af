#pragma once

// A hall crowded with walking people and posts, for the benchmarks of tracking against the number
// of objects in view.

#include <cmath>
#include <vector>

#include "synthetic_scan.h"

namespace laser_moving_obstacles {
namespace testing_support {

/// A 24 m square hall seen from its centre at time `t` (s): `people` people walking at 1 m/s
/// round rings 2-8 m from the sensor, each two legs (0.06 m circles) that swing 0.2 m fore and
/// aft of the person out of phase, and four posts per person on rings between theirs. Sensor
/// frame; about 6 objects per person in view.
inline std::vector<Shape> crowdedHall(double t, int people) {
  using V = Eigen::Vector2d;
  std::vector<Shape> shapes = {Shape::segment(V(-12, -12), V(12, -12)), Shape::segment(V(12, -12), V(12, 12)),
                               Shape::segment(V(12, 12), V(-12, 12)), Shape::segment(V(-12, 12), V(-12, -12))};
  constexpr int kRings = 5;
  constexpr double kSpeed = 1.0, kGaitPeriod = 1.1, kStep = 0.2, kHalfStance = 0.1;
  for (int person = 0; person < people; ++person) {
    const double radius = 2.0 + 1.5 * (person % kRings);
    const double angle = 2.0 * M_PI * person / people + kSpeed * t / radius;
    const V centre = radius * V(std::cos(angle), std::sin(angle));
    const V along(-std::sin(angle), std::cos(angle));
    const V across = centre.normalized();
    const double swing = kStep * std::sin(2.0 * M_PI * t / kGaitPeriod + person);
    shapes.push_back(Shape::circle(centre + swing * along + kHalfStance * across, 0.06));
    shapes.push_back(Shape::circle(centre - swing * along - kHalfStance * across, 0.06));
  }
  const int posts = 4 * people;
  for (int post = 0; post < posts; ++post) {
    const double radius = 2.75 + 1.5 * (post % kRings);
    const double angle = 2.0 * M_PI * (post + 0.5) / posts;
    shapes.push_back(Shape::circle(radius * V(std::cos(angle), std::sin(angle)), 0.05));
  }
  return shapes;
}

}  // namespace testing_support
}  // namespace laser_moving_obstacles
