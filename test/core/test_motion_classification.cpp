#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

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

TEST(MotionHistory, BecomingMovingTakesDisplacementsOverTheMinimumObservationTime) {
  // A track seen for 1 s whose other scans added no displacement (its object split or merged).
  // Four displacements of 1 m/s, 0.1 s in all, are significant (more than three
  // sigmas of two end positions) but too short; ten (0.25 s) are enough. A MOVING track stays
  // MOVING on the four.
  const MotionClassificationParams params;
  for (int samples : {4, 10}) {
    std::vector<Eigen::Vector2d> positions;
    for (int k = 0; k < samples; ++k) positions.emplace_back(0.025 * k, 0.0);
    const MotionHistory history = historyOf(positions, Eigen::Vector2d(0.025, 0.0));
    const double now = samples * kScanPeriod;
    const Eigen::Vector2d position(0.025 * samples, 0.0);
    const bool long_enough = now > params.min_observation_time;
    const MotionEstimate estimate = history.classify(params, now, position, now - 1.0, 40, ObstacleState::Static);
    EXPECT_EQ(estimate.state, long_enough ? ObstacleState::Moving : ObstacleState::Static) << samples;
    EXPECT_GT(estimate.velocity.norm(), params.min_speed_significance * std::sqrt(estimate.velocity_covariance(0, 0)))
        << samples;
    const MotionEstimate held = history.classify(params, now, position, now - 1.0, 40, ObstacleState::Moving);
    EXPECT_EQ(held.state, ObstacleState::Moving) << samples;
  }
}

/// A history at `period` (s) of the given displacements (m) along x, from x = 0.
MotionHistory historyAlongX(const std::vector<double>& steps, double period) {
  MotionHistory history;
  double x = 0.0;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    DisplacementSample sample;
    sample.stamp = (k + 1) * period;
    sample.duration = period;
    sample.displacement = Eigen::Vector2d(steps[k], 0.0);
    sample.real = true;
    sample.start_position = Eigen::Vector2d(x, 0.0);
    x += steps[k];
    history.add(sample);
  }
  return history;
}

TEST(MotionHistory, TwoDisplacementsCannotTellTheirNoiseAndMakeNothingMoving) {
  // At 7.5 Hz a piece of a wall seen in pieces jumps 0.12 m, then 0.02 m: 0.27 s of
  // displacements, 0.5 m/s, and more than three sigmas of two end positions. The scatter of two
  // samples about their mean cancels in the lag-1 sum: nothing tells their noise, so they do not
  // make it MOVING. Three steady steps of a walker do.
  const MotionClassificationParams params;
  const double period = 1.0 / 7.5;
  const MotionHistory jumps = historyAlongX({0.12, 0.02}, period);
  const MotionEstimate two = jumps.classify(params, 2 * period, Eigen::Vector2d(0.14, 0.0), -1.0, 10, ObstacleState::Static);
  EXPECT_GT(two.displacement, params.min_speed_significance * std::sqrt(2.0) * params.position_sigma);
  EXPECT_EQ(two.state, ObstacleState::Static);
  EXPECT_EQ(two.reason, StateReason::Displacement);
  const MotionHistory walk = historyAlongX({0.1, 0.1, 0.1}, period);
  const MotionEstimate three = walk.classify(params, 3 * period, Eigen::Vector2d(0.3, 0.0), -1.0, 10, ObstacleState::Static);
  EXPECT_EQ(three.state, ObstacleState::Moving);
  EXPECT_EQ(three.reason, StateReason::Displacement);
  // A MOVING track stays MOVING on two.
  EXPECT_EQ(jumps.classify(params, 2 * period, Eigen::Vector2d(0.14, 0.0), -1.0, 10, ObstacleState::Moving).state,
            ObstacleState::Moving);
  // A track too young to tell is UNKNOWN for that reason.
  const MotionEstimate young = walk.classify(params, 3 * period, Eigen::Vector2d(0.3, 0.0), 3 * period - 0.1, 10,
                                             ObstacleState::Unknown);
  EXPECT_EQ(young.state, ObstacleState::Unknown);
  EXPECT_EQ(young.reason, StateReason::TooYoung);
}

TEST(MotionHistory, OnlyDisplacementsSinceTheObjectIsSeenWholeMakeItMoving) {
  // 0.5 s of steady 0.4 m/s displacements: MOVING. Seen whole only for the last 0.125 s (cut by the
  // scan's edge before), it is not MOVING yet, with the same velocity; seen whole for 0.3 s, it is.
  std::vector<Eigen::Vector2d> positions;
  for (int k = 0; k < 20; ++k) positions.emplace_back(0.01 * k, 0.0);
  const MotionHistory history = historyOf(positions, Eigen::Vector2d(0.01, 0.0));
  const MotionClassificationParams params;
  const double now = 20 * kScanPeriod;
  const Eigen::Vector2d position(0.2, 0.0);
  const auto classify = [&](double intact_since, ObstacleState previous) {
    return history.classify(params, now, position, now - 1.0, 40, previous, RealSupport::Always, false,
                            intact_since);
  };
  const MotionEstimate always_whole = classify(-INFINITY, ObstacleState::Static);
  EXPECT_EQ(always_whole.state, ObstacleState::Moving);
  EXPECT_NEAR(always_whole.velocity.x(), 0.4, 1e-9);
  const MotionEstimate whole_lately = classify(now - 5 * kScanPeriod, ObstacleState::Static);
  EXPECT_EQ(whole_lately.state, ObstacleState::Static);
  EXPECT_NEAR(whole_lately.velocity.x(), 0.4, 1e-9);
  EXPECT_EQ(classify(INFINITY, ObstacleState::Static).state, ObstacleState::Static);  // cut now
  EXPECT_EQ(classify(now - 12 * kScanPeriod, ObstacleState::Static).state, ObstacleState::Moving);
  EXPECT_EQ(classify(now - 5 * kScanPeriod, ObstacleState::Moving).state, ObstacleState::Moving);  // holds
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

TEST(MotionHistory, ApparentDisplacementsMakeOrHoldMovingOnlyWhereAllowed) {
  std::vector<Eigen::Vector2d> positions;
  for (int k = 0; k < 20; ++k) positions.emplace_back(0.025 * k, 0.0);
  const MotionHistory history = historyOf(positions, Eigen::Vector2d(0.025, 0.0), false);
  const MotionClassificationParams params;
  const Eigen::Vector2d now(0.5, 0.0);
  EXPECT_EQ(history.classify(params, 0.5, now, 0.0, 20, ObstacleState::Static).state, ObstacleState::Static);
  EXPECT_EQ(history.classify(params, 0.5, now, 0.0, 20, ObstacleState::Moving).state, ObstacleState::Static);
  EXPECT_EQ(history.classify(params, 0.5, now, 0.0, 20, ObstacleState::Moving, RealSupport::ToBecome).state,
            ObstacleState::Moving);
  EXPECT_EQ(history.classify(params, 0.5, now, 0.0, 20, ObstacleState::Static, RealSupport::ToBecome).state,
            ObstacleState::Static);
  // Without real support needed at all (a group of legs), the apparent displacements make it MOVING.
  EXPECT_EQ(history.classify(params, 0.5, now, 0.0, 20, ObstacleState::Static, RealSupport::Never).state,
            ObstacleState::Moving);
}

/// A track whose speed along x changes linearly from `first_speed` to `last_speed` (m/s) over
/// `scans` scans, each displacement off by +-`scatter` (m) in turn; `reversed`: the same
/// displacements in reverse order.
MotionHistory rampOf(double first_speed, double last_speed, int scans, double scatter = 0.002,
                     bool reversed = false) {
  MotionHistory history;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  for (int k = 0; k < scans; ++k) {
    const int j = reversed ? scans - 1 - k : k;
    const double speed = first_speed + (last_speed - first_speed) * (j + 0.5) / scans;
    DisplacementSample sample;
    sample.stamp = (k + 1) * kScanPeriod;
    sample.duration = kScanPeriod;
    sample.displacement = Eigen::Vector2d(speed * kScanPeriod + (j % 2 ? scatter : -scatter), 0.0);
    sample.real = true;
    sample.start_position = position;
    position += sample.displacement;
    history.add(sample);
  }
  return history;
}

TEST(MotionHistory, SpeedingUpIsMotionNotNoise) {
  // A person setting off: from standing to 1.2 m/s over the window. Its velocity is as certain as
  // that of a track at constant speed with the same scatter; a track slowing down from 1.2 m/s to
  // a stop (an occluded object's centroid sliding while it is revealed) counts its change of speed
  // as noise.
  const MotionClassificationParams params;
  const int scans = 20;
  const double now = scans * kScanPeriod;
  const auto classify = [&](const MotionHistory& history) {
    return history.classify(params, now, Eigen::Vector2d(0.3, 0.0), 0.0, scans, ObstacleState::Static);
  };
  const MotionEstimate setting_off = classify(rampOf(0.0, 1.2, scans));
  const MotionEstimate stopping = classify(rampOf(1.2, 0.0, scans));
  const MotionEstimate steady = classify(rampOf(0.6, 0.6, scans));
  EXPECT_NEAR(setting_off.velocity.x(), 0.6, 1e-9);
  EXPECT_NEAR(stopping.velocity.x(), 0.6, 1e-9);
  const double setting_off_sigma = std::sqrt(setting_off.velocity_covariance(0, 0));
  const double stopping_sigma = std::sqrt(stopping.velocity_covariance(0, 0));
  const double steady_sigma = std::sqrt(steady.velocity_covariance(0, 0));
  EXPECT_NEAR(setting_off_sigma, steady_sigma, 0.1 * steady_sigma);
  EXPECT_GT(stopping_sigma, 2.0 * setting_off_sigma);
}

TEST(MotionHistory, ASpeedUpHiddenInTheScatterStaysNoise) {
  // Displacements 2 cm off in turn hide a speed-up from 0.25 to 0.35 m/s: it is judged like the
  // same displacements in reverse order, slowing down, whose change of speed counts as noise.
  const MotionClassificationParams params;
  const auto sigma = [&](bool reversed) {
    const MotionEstimate estimate = rampOf(0.25, 0.35, 20, 0.02, reversed)
                                        .classify(params, 0.5, Eigen::Vector2d(0.15, 0.0), 0.0, 20,
                                                  ObstacleState::Static);
    return std::sqrt(estimate.velocity_covariance.trace());
  };
  EXPECT_NEAR(sigma(false), sigma(true), 1e-9);
}

/// A far leg walking 0.8 m/s along x for 10 scans: its centroid moves steadily (5 mm of scatter),
/// but the displacements of its few significant points scatter by 2 cm, in runs. `centroid_velocity`: the
/// centroid's (m/s).
MotionHistory farLegOf(const Eigen::Vector2d& centroid_velocity) {
  const double scatter[10] = {1.0, 0.8, 0.6, -0.4, -0.9, -1.1, -0.5, 0.7, 1.0, -0.2};
  MotionHistory history;
  for (int k = 0; k < 10; ++k) {
    DisplacementSample sample;
    sample.stamp = (k + 1) * kScanPeriod;
    sample.duration = kScanPeriod;
    sample.displacement = Eigen::Vector2d(0.8 * kScanPeriod + 0.022 * scatter[k], 0.022 * scatter[(k + 3) % 10]);
    sample.real = true;
    sample.start_position = centroid_velocity * (k * kScanPeriod) + Eigen::Vector2d(0.005 * scatter[(k + 5) % 10], 0.0);
    history.add(sample);
  }
  return history;
}

TEST(MotionHistory, ACentroidMovingAlongTheDisplacementsCorroboratesThem) {
  const MotionClassificationParams params;
  const double now = 10 * kScanPeriod;
  const auto classify = [&](const Eigen::Vector2d& centroid_velocity, bool corroborates) {
    const Eigen::Vector2d position = centroid_velocity * now;
    return farLegOf(centroid_velocity)
        .classify(params, now, position, 0.0, 10, ObstacleState::Static, RealSupport::Always, corroborates);
  };
  // The displacements alone are 2-3 standard deviations from standing: STATIC by themselves.
  const MotionEstimate alone = classify(Eigen::Vector2d(0.8, 0.0), false);
  const double significance =
      alone.velocity.norm() / std::sqrt(alone.velocity.normalized().dot(alone.velocity_covariance * alone.velocity.normalized()));
  ASSERT_GT(significance, params.corroborated_speed_significance);
  ASSERT_LT(significance, params.min_speed_significance);
  EXPECT_EQ(alone.state, ObstacleState::Static);
  // A small object whose centroid moves the same way is MOVING.
  EXPECT_EQ(classify(Eigen::Vector2d(0.8, 0.0), true).state, ObstacleState::Moving);
  EXPECT_EQ(classify(Eigen::Vector2d(0.7, 0.5), true).state, ObstacleState::Moving);  // 36 deg off
  // A centroid that stands, moves across the displacements or too slowly corroborates nothing.
  EXPECT_EQ(classify(Eigen::Vector2d(0.0, 0.0), true).state, ObstacleState::Static);
  EXPECT_EQ(classify(Eigen::Vector2d(0.0, 0.8), true).state, ObstacleState::Static);
  EXPECT_EQ(classify(Eigen::Vector2d(0.25, 0.0), true).state, ObstacleState::Static);
}

/// A far leg coming out from behind an occluder: its points' displacements show a swing at
/// 1.6 m/s for 4 scans, then a stance at 0.1 m/s for 6 (2 mm of scatter). `centroid_at(k)`: the
/// centroid's position before sample k, and now (k = 10).
template <typename CentroidAt>
MotionHistory swingThenStanceOf(CentroidAt centroid_at) {
  MotionHistory history;
  for (int k = 0; k < 10; ++k) {
    DisplacementSample sample;
    sample.stamp = (k + 1) * kScanPeriod;
    sample.duration = kScanPeriod;
    const double speed = k < 4 ? 1.6 : 0.1;
    sample.displacement = Eigen::Vector2d(speed * kScanPeriod + (k % 2 ? 0.002 : -0.002), 0.0);
    sample.real = true;
    sample.start_position = centroid_at(k);
    history.add(sample);
  }
  return history;
}

TEST(MotionHistory, ASteadyCentroidMakesSlowingDownMotion) {
  const MotionClassificationParams params;
  const double now = 10 * kScanPeriod;
  // The leg's centroid moves steadily at 0.7 m/s (5 mm of scatter), the centroid of a revealed
  // object jumps 0.175 m in 3 scans while it shows and then stands.
  const auto steady = [](int k) {
    return Eigen::Vector2d(0.7 * k * kScanPeriod + (k % 3 == 1 ? 0.005 : -0.0025), 0.0);
  };
  const auto jumping = [](int k) {
    return Eigen::Vector2d(0.0583 * std::min(k, 3) + (k % 3 == 1 ? 0.005 : -0.0025), 0.0);
  };
  const auto classify = [&](const MotionHistory& history, const Eigen::Vector2d& position, bool corroborates) {
    return history.classify(params, now, position, 0.0, 10, ObstacleState::Static, RealSupport::Always,
                            corroborates);
  };
  const MotionHistory leg = swingThenStanceOf(steady), revealed = swingThenStanceOf(jumping);
  const auto significance = [](const MotionEstimate& estimate) {
    const Eigen::Vector2d direction = estimate.velocity.normalized();
    return estimate.velocity.norm() / std::sqrt(direction.dot(estimate.velocity_covariance * direction));
  };
  // Counted as noise, the slowing down leaves the displacements short of even the corroborated
  // significance; the revealed object's centroid still corroborates them.
  const MotionEstimate alone = classify(leg, steady(10), false);
  EXPECT_NEAR(alone.velocity.x(), 0.7, 0.01);
  ASSERT_LT(significance(alone), params.corroborated_speed_significance);
  EXPECT_EQ(alone.state, ObstacleState::Static);
  const MotionEstimate revealed_estimate = classify(revealed, jumping(10), true);
  EXPECT_TRUE(revealed_estimate.centroid_corroborated);
  EXPECT_EQ(revealed_estimate.state, ObstacleState::Static);
  // Along a steady centroid the slowing down is motion: MOVING.
  const MotionEstimate leg_estimate = classify(leg, steady(10), true);
  EXPECT_GT(significance(leg_estimate), params.min_speed_significance);
  EXPECT_EQ(leg_estimate.state, ObstacleState::Moving);
}

TEST(MotionHistory, TheCentroidFitMeasuresTheCentroidsOwnVelocity) {
  const MotionHistory history = farLegOf(Eigen::Vector2d(0.6, -0.2));
  const double now = 10 * kScanPeriod;
  const Eigen::Vector2d position = Eigen::Vector2d(0.6, -0.2) * now;
  const CentroidFit fit = history.fitCentroid(history.window(-1.0, position), position, now, 0.02);
  ASSERT_TRUE(fit.valid);
  EXPECT_NEAR(fit.velocity.x(), 0.6, 0.05);
  EXPECT_NEAR(fit.velocity.y(), -0.2, 0.05);
  // 5 mm of scatter is below the floor, half of position_sigma: 1 cm over 11 positions 25 ms apart.
  EXPECT_NEAR(fit.velocity_sigma, 0.01 / std::sqrt(110 * kScanPeriod * kScanPeriod), 1e-9);
  // Five positions are too few.
  MotionHistory short_history;
  for (int k = 0; k < 4; ++k) short_history.add(history.sample(static_cast<std::size_t>(k)));
  EXPECT_FALSE(short_history.fitCentroid(short_history.window(-1.0, position), position, 5 * kScanPeriod, 0.02).valid);
}

TEST(MotionHistory, ExpiryKeepsTheGaitCycle) {
  std::vector<Eigen::Vector2d> positions;
  for (int k = 0; k < 80; ++k) positions.emplace_back(0.0, 0.0);
  MotionHistory history = historyOf(positions, Eigen::Vector2d::Zero());
  MotionClassificationParams params;
  history.expire(80 * kScanPeriod, params);
  EXPECT_EQ(history.size(), 48u);  // 1.2 s at 40 Hz
  params.mode = ClassificationMode::PaperFaithful;
  history.expire(80 * kScanPeriod, params);
  EXPECT_EQ(history.size(), 10u);  // the paper's 10 scans
}

TEST(MotionHistory, ExpiringAsItGoesKeepsWhatAFreshHistoryOfTheSameSamplesHolds) {
  // Samples of random durations and displacements, expired every scan (the expired ones stay in
  // store until they are as many as those kept): the windows and the classification are those of
  // a history holding only the kept samples, bit for bit, at every scan.
  std::mt19937 random(7);
  std::uniform_real_distribution<double> period(0.015, 0.06), step(-0.03, 0.03);
  std::bernoulli_distribution real(0.7);
  MotionClassificationParams params;
  MotionHistory history;
  std::vector<DisplacementSample> added;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double stamp = 100.0;
  for (int scan = 0; scan < 400; ++scan) {
    // The paper's window of scans for a while, then the rate-independent windows again.
    params.mode = scan >= 200 && scan < 260 ? ClassificationMode::PaperFaithful : ClassificationMode::RateIndependent;
    DisplacementSample sample;
    sample.duration = period(random);
    stamp += sample.duration;
    sample.stamp = stamp;
    sample.displacement = Eigen::Vector2d(0.01 + step(random), step(random));
    sample.real = real(random);
    sample.start_position = position;
    position += sample.displacement;
    history.add(sample);
    added.push_back(sample);
    if (scan % 97 == 50) {  // re-referenced
      history.shiftStartPositions(Eigen::Vector2d(0.1, -0.05));
      for (DisplacementSample& earlier : added) earlier.start_position += Eigen::Vector2d(0.1, -0.05);
    }
    history.expire(stamp, params);
    const std::size_t kept = history.size();
    ASSERT_LE(kept, added.size());
    MotionHistory fresh;
    for (std::size_t k = added.size() - kept; k < added.size(); ++k) fresh.add(added[k]);
    for (std::size_t k = 0; k < kept; ++k) ASSERT_EQ(history.sample(k).stamp, fresh.sample(k).stamp);
    MotionHistory refreshed = fresh;
    refreshed.expire(stamp, params);
    ASSERT_EQ(refreshed.size(), kept) << scan;  // nothing more to expire
    const double window_start = stamp - params.window_duration, gait_start = stamp - params.gait_cycle_duration;
    for (const double since : {window_start, gait_start, -std::numeric_limits<double>::infinity()}) {
      const WindowMotion a = history.window(since, position), b = fresh.window(since, position);
      ASSERT_EQ(a.count, b.count);
      ASSERT_EQ(a.sum, b.sum);
      ASSERT_EQ(a.duration, b.duration);
      ASSERT_EQ(a.centroid_speed, b.centroid_speed);
      ASSERT_EQ(a.largest_displacement, b.largest_displacement);
      ASSERT_EQ(a.speedWithoutLargest(), b.speedWithoutLargest());
    }
    const MotionEstimate a = history.classify(params, stamp, position, 0.0, 50, ObstacleState::Static,
                                              RealSupport::Always, true, stamp - 0.3);
    const MotionEstimate b = fresh.classify(params, stamp, position, 0.0, 50, ObstacleState::Static,
                                            RealSupport::Always, true, stamp - 0.3);
    ASSERT_EQ(a.state, b.state);
    ASSERT_EQ(a.confidence, b.confidence);
    ASSERT_EQ(a.velocity, b.velocity);
    ASSERT_EQ(a.velocity_covariance, b.velocity_covariance);
  }
}

}  // namespace
}  // namespace laser_moving_obstacles
