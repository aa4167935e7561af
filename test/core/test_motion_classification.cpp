#include <gtest/gtest.h>

#include "laser_moving_obstacles/core/motion_classification.h"

namespace laser_moving_obstacles {
namespace {

constexpr double kScanPeriod = 0.025;  // s

/// A history of one displacement of `step` (m) per scan, from real pairs or not, the track
/// standing at `positions[k]` before sample k.
MotionHistory historyOf(const std::vector<Eigen::Vector2d>& positions, const Eigen::Vector2d& step,
                        bool real = true) {
  MotionHistory history;
  for (std::size_t k = 0; k < positions.size(); ++k) {
    DisplacementSample sample;
    sample.stamp = (k + 1) * kScanPeriod;
    sample.duration = kScanPeriod;
    sample.displacement = step;
    sample.real = real;
    sample.start_position = positions[k];
    history.add(sample);
  }
  return history;
}

TEST(MotionHistory, WindowSumsTheSamplesNewerThanItsStart) {
  std::vector<Eigen::Vector2d> positions;
  for (int k = 0; k < 40; ++k) positions.emplace_back(0.025 * k, 0.0);
  const MotionHistory history = historyOf(positions, Eigen::Vector2d(0.025, 0.0));
  const WindowMotion window = history.window(1.0 - 0.5, Eigen::Vector2d(1.0, 0.0));
  EXPECT_EQ(window.count, 20u);
  EXPECT_NEAR(window.duration, 0.5, 1e-9);
  EXPECT_NEAR(window.sum.x(), 0.5, 1e-9);
  EXPECT_NEAR(window.speed(), 1.0, 1e-9);
  EXPECT_NEAR(window.centroid_speed, 1.0, 1e-9);
  EXPECT_EQ(window.real_samples, 20u);
}

TEST(MotionHistory, AWalkerIsMovingAtItsSpeed) {
  std::vector<Eigen::Vector2d> positions;
  for (int k = 0; k < 20; ++k) positions.emplace_back(0.025 * k, 0.0);
  const MotionHistory history = historyOf(positions, Eigen::Vector2d(0.025, 0.0));
  const MotionEstimate estimate = history.classify(MotionClassificationParams(), 0.5, Eigen::Vector2d(0.5, 0.0),
                                                   0.0, 20, ObstacleState::Static);
  EXPECT_EQ(estimate.state, ObstacleState::Moving);
  EXPECT_NEAR(estimate.velocity.x(), 1.0, 1e-9);
}

TEST(MotionHistory, OneOutlyingFirstCentroidDoesNotMakeAnObjectMove) {
  // Its significant points slide (0.4 m/s of displacements) while its centroid stays, but the
  // centroid of its first scan, half hidden then, lay 0.15 m away: no centroid motion.
  std::vector<Eigen::Vector2d> positions(10, Eigen::Vector2d(6.85, 0.25));
  positions[0] = Eigen::Vector2d(6.87, 0.40);
  const MotionHistory history = historyOf(positions, Eigen::Vector2d(0.0, -0.01));
  const Eigen::Vector2d now(6.85, 0.25);
  const WindowMotion window = history.window(-1.0, now);
  EXPECT_LT(window.centroid_speed, 0.05);
  const MotionEstimate estimate =
      history.classify(MotionClassificationParams(), 10 * kScanPeriod, now, 0.0, 10, ObstacleState::Static);
  EXPECT_EQ(estimate.state, ObstacleState::Static);
}

TEST(MotionHistory, ApparentDisplacementsHoldAMovingTrackOnlyWhenAllowed) {
  std::vector<Eigen::Vector2d> positions;
  for (int k = 0; k < 20; ++k) positions.emplace_back(0.025 * k, 0.0);
  const MotionHistory history = historyOf(positions, Eigen::Vector2d(0.025, 0.0), false);
  const MotionClassificationParams params;
  const Eigen::Vector2d now(0.5, 0.0);
  EXPECT_EQ(history.classify(params, 0.5, now, 0.0, 20, ObstacleState::Static).state, ObstacleState::Static);
  EXPECT_EQ(history.classify(params, 0.5, now, 0.0, 20, ObstacleState::Moving).state, ObstacleState::Static);
  EXPECT_EQ(history.classify(params, 0.5, now, 0.0, 20, ObstacleState::Moving, false).state, ObstacleState::Moving);
  EXPECT_EQ(history.classify(params, 0.5, now, 0.0, 20, ObstacleState::Static, false).state, ObstacleState::Static);
}

TEST(MotionHistory, ExpiryKeepsTheGaitCycle) {
  std::vector<Eigen::Vector2d> positions;
  for (int k = 0; k < 80; ++k) positions.emplace_back(0.0, 0.0);
  MotionHistory history = historyOf(positions, Eigen::Vector2d::Zero());
  MotionClassificationParams params;
  history.expire(80 * kScanPeriod, params);
  EXPECT_EQ(history.samples().size(), 48u);  // 1.2 s at 40 Hz
  params.mode = ClassificationMode::PaperFaithful;
  history.expire(80 * kScanPeriod, params);
  EXPECT_EQ(history.samples().size(), 10u);  // the paper's 10 scans
}

}  // namespace
}  // namespace laser_moving_obstacles
