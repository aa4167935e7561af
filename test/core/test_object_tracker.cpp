#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "feature_builder.h"
#include "laser_moving_obstacles/core/correspondence.h"
#include "laser_moving_obstacles/core/displacement.h"
#include "laser_moving_obstacles/core/object_tracker.h"

namespace laser_moving_obstacles {
namespace {

using namespace testing_support;

/// Matching, displacement and tracking over hand-made scans, the odometry known.
class TrackingRun {
 public:
  explicit TrackingRun(const MotionClassificationParams& params = MotionClassificationParams()) : tracker_(params) {}

  const std::vector<TrackedObject>& step(double stamp, const std::vector<WorldObject>& objects,
                                         const Pose2& sensor_pose = Pose2()) {
    ScanFeatures current = makeFeatures(objects, sensor_pose);
    static const std::vector<SignificantPointPair> kNoPairs;
    const std::vector<SignificantPointPair>* pairs = &kNoPairs;
    if (has_previous_) {
      pairs = &matcher_.match(previous_.significant_points, previous_pose_.inverse() * sensor_pose,
                              current.significant_points, 0.5, PointRoles::Same);
    }
    const auto& displacements =
        estimator_.estimate(previous_.significant_points, matcher_.movedPrevious(), current, *pairs);
    const auto& result =
        tracker_.update(stamp, sensor_pose, current, previous_.significant_points, *pairs, displacements);
    previous_ = current;
    previous_pose_ = sensor_pose;
    has_previous_ = true;
    return result;
  }
  ObjectTracker& tracker() { return tracker_; }

 private:
  SignificantPointMatcher matcher_;
  DisplacementEstimator estimator_;
  ObjectTracker tracker_;
  ScanFeatures previous_;
  Pose2 previous_pose_;
  bool has_previous_ = false;
};

const WorldObject kBox = realObject({{2.0, 1.0}, {2.4, 1.0}, {2.4, 1.4}, {2.0, 1.4}});
const WorldObject kWall = realObject({{-3.0, 4.0}, {0.0, 4.0}, {3.0, 4.0}});

MotionClassificationParams paperParams() {
  MotionClassificationParams params;
  params.mode = ClassificationMode::PaperFaithful;
  return params;
}

TEST(ObjectTracker, StaticObjectIsUnknownThenStaticWithAStableId) {
  TrackingRun run;
  std::uint32_t id = 0;
  for (int scan = 0; scan < 30; ++scan) {
    const double stamp = 0.1 * scan;
    const double noise = (scan % 2 ? 0.004 : -0.004);  // m, alternating jitter
    const auto& objects = run.step(stamp, {translated(kBox, {noise, -noise})});
    ASSERT_EQ(objects.size(), 1u);
    if (scan == 0) id = objects[0].id;
    EXPECT_EQ(objects[0].id, id);
    EXPECT_EQ(objects[0].observations, static_cast<std::uint32_t>(scan + 1));
    if (stamp < 0.2 - 1e-9) {
      EXPECT_EQ(objects[0].state, ObstacleState::Unknown) << "scan " << scan;
    } else {
      EXPECT_EQ(objects[0].state, ObstacleState::Static) << "scan " << scan;
      EXPECT_GT(objects[0].confidence, 0.9f);
      EXPECT_LT(objects[0].velocity.norm(), 0.05);
    }
  }
}

/// Seconds from the onset of motion to the first MOVING, or a negative value if never.
struct MotionRunResult {
  double latency = -1.0;
  bool moving_before_onset = false;
  bool dropped_after_first_moving = false;
  bool wall_ever_moving = false;
  bool id_changed = false;
  Eigen::Vector2d final_velocity = Eigen::Vector2d::Zero();
};

MotionRunResult runOnset(const MotionClassificationParams& params, double rate, double speed,
                         const Pose2& sensor_pose = Pose2()) {
  TrackingRun run(params);
  MotionRunResult result;
  const double onset = 1.0, end = 3.0;
  std::uint32_t box_id = 0;
  for (int scan = 0; scan * (1.0 / rate) <= end + 1e-9; ++scan) {
    const double stamp = scan / rate;
    const double travelled = stamp > onset ? speed * (stamp - onset) : 0.0;
    const auto& objects = run.step(stamp, {translated(kBox, {travelled, 0.0}), kWall}, sensor_pose);
    if (objects.size() != 2u) {
      ADD_FAILURE() << "expected 2 objects at " << stamp;
      return result;
    }
    if (scan == 0) box_id = objects[0].id;
    result.id_changed |= objects[0].id != box_id;
    result.wall_ever_moving |= objects[1].state == ObstacleState::Moving;
    const bool moving = objects[0].state == ObstacleState::Moving;
    if (stamp <= onset) result.moving_before_onset |= moving;
    if (moving && result.latency < 0.0) result.latency = stamp - onset;
    if (!moving && result.latency >= 0.0) result.dropped_after_first_moving = true;
    result.final_velocity = objects[0].velocity;
  }
  return result;
}

TEST(ObjectTracker, MovingObjectIsMovingWithinHalfASecondAtAnyScanRate) {
  for (double rate : {10.0, 40.0}) {
    for (double speed : {0.5, 1.0, 1.5}) {
      SCOPED_TRACE(testing::Message() << rate << " Hz, " << speed << " m/s");
      const MotionRunResult result = runOnset(MotionClassificationParams(), rate, speed);
      EXPECT_FALSE(result.moving_before_onset);
      EXPECT_GE(result.latency, 0.0);
      EXPECT_LE(result.latency, 0.5);
      EXPECT_FALSE(result.dropped_after_first_moving);
      EXPECT_FALSE(result.wall_ever_moving);
      EXPECT_FALSE(result.id_changed);
      EXPECT_NEAR(result.final_velocity.x(), speed, 0.02);
      EXPECT_NEAR(result.final_velocity.y(), 0.0, 0.02);
    }
  }
}

TEST(ObjectTracker, VelocityIsInTheFixedFrameWhateverTheSensorPose) {
  const MotionRunResult result = runOnset(MotionClassificationParams(), 10.0, 1.0, Pose2(-1.0, 0.5, M_PI / 2));
  EXPECT_GE(result.latency, 0.0);
  EXPECT_LE(result.latency, 0.5);
  EXPECT_NEAR(result.final_velocity.x(), 1.0, 0.02);
  EXPECT_NEAR(result.final_velocity.y(), 0.0, 0.02);
}

TEST(ObjectTracker, PositionAndVelocityCovarianceOfAConstantVelocityObject) {
  MotionClassificationParams params;
  TrackingRun run(params);
  const Pose2 sensor(0.5, -1.0, 0.7);
  TrackedObject last;
  for (int scan = 0; scan <= 20; ++scan) {
    const double stamp = 0.1 * scan;
    last = run.step(stamp, {translated(kBox, {0.08 * scan, 0.0})}, sensor)[0];
  }
  // Centroid of the four corners, in the fixed frame.
  EXPECT_NEAR(last.position.x(), 2.2 + 0.08 * 20, 1e-5);
  EXPECT_NEAR(last.position.y(), 1.2, 1e-5);
  EXPECT_NEAR(last.velocity.x(), 0.8, 1e-4);
  EXPECT_NEAR(last.velocity.y(), 0.0, 1e-4);
  // No scatter: Cov(v) = 2 sigma^2 / T^2, with T = 0.5 s, the window.
  const double expected = 2.0 * params.position_sigma * params.position_sigma / (0.5 * 0.5);
  EXPECT_NEAR(last.velocity_covariance(0, 0), expected, 1e-6);
  EXPECT_NEAR(last.velocity_covariance(1, 1), expected, 1e-6);
  EXPECT_NEAR(last.velocity_covariance(0, 1), 0.0, 1e-6);
  EXPECT_NEAR(last.displacement, 0.08 * 5, 1e-5);
}

TEST(ObjectTracker, PaperModeFollowsEquation16) {
  TrackingRun run(paperParams());
  const double step = 0.045;  // m per scan
  for (int scan = 0; scan < 20; ++scan) {
    const auto& objects = run.step(0.1 * scan, {translated(kBox, {step * scan, 0.0})});
    const TrackedObject& box = objects[0];
    const std::uint32_t observations = static_cast<std::uint32_t>(scan + 1);
    ASSERT_EQ(box.observations, observations);
    // Displacement summed over the last (at most) 10 scans.
    const double summed = step * std::min(scan, 10);
    EXPECT_NEAR(box.displacement, summed, 1e-5) << "scan " << scan;
    if (observations < 5) {
      EXPECT_EQ(box.state, ObstacleState::Unknown) << "scan " << scan;
    } else if (summed < 0.2) {
      EXPECT_EQ(box.state, ObstacleState::Static) << "scan " << scan;  // 5th: 0.18 m
    } else {
      EXPECT_EQ(box.state, ObstacleState::Moving) << "scan " << scan;  // from the 6th: 0.225 m
    }
  }
}

TEST(ObjectTracker, PaperModeDependsOnTheScanRateTheDefaultDoesNot) {
  // 0.5 m/s: 10 scans span 1 s at 10 Hz (0.5 m > 0.2 m) but 0.25 s at 40 Hz (0.125 m < 0.2 m).
  EXPECT_GE(runOnset(paperParams(), 10.0, 0.5).latency, 0.0);
  EXPECT_LT(runOnset(paperParams(), 40.0, 0.5).latency, 0.0);
  EXPECT_GE(runOnset(MotionClassificationParams(), 40.0, 0.5).latency, 0.0);
}

TEST(ObjectTracker, DisplacementSeenOnlyThroughApparentPointsIsNotMovingByDefault) {
  // Hand-fed: an object whose pairs are all apparent and report 0.1 m per scan (an occlusion
  // shadow's edge sweeping over a background). The paper counts it; the default does not.
  for (ClassificationMode mode : {ClassificationMode::RateIndependent, ClassificationMode::PaperFaithful}) {
    MotionClassificationParams params;
    params.mode = mode;
    ObjectTracker tracker(params);
    const ScanFeatures features = makeFeatures({kBox});
    std::vector<SignificantPointPair> pairs;
    for (std::uint32_t k = 0; k < features.significant_points.size(); ++k) pairs.push_back({k, k, 0.f});
    ObjectDisplacement displacement;
    displacement.mean = Eigen::Vector2d(0.1, 0.0);
    displacement.robust = displacement.mean;
    displacement.pairs = static_cast<std::uint32_t>(pairs.size());
    displacement.real_pairs = 0;
    ObstacleState state = ObstacleState::Unknown;
    tracker.update(0.0, Pose2(), features, {}, {}, {displacement});
    for (int scan = 1; scan < 20; ++scan) {
      state = tracker.update(0.1 * scan, Pose2(), features, features.significant_points, pairs,
                             {displacement})[0].state;
    }
    EXPECT_EQ(state, mode == ClassificationMode::PaperFaithful ? ObstacleState::Moving
                                                               : ObstacleState::Static);
  }
}

TEST(ObjectTracker, AJumpFasterThanAnyObjectIsAChangeOfShapeNotMotion) {
  // A post 3 m ahead whose beams, from one scan on, pass its edge and end on a surface 0.18 m
  // behind: at 40 scans/s that step would be 7 m/s, more than max_object_speed (2.5 m/s). An
  // object at 2 m/s, 5 cm per scan, is followed.
  const WorldObject post = realObject({{3.0, -0.02}, {3.0, 0.02}});
  TrackingRun jumping, fast;
  for (int scan = 0; scan < 40; ++scan) {
    const double stamp = 0.025 * scan;
    const bool behind = scan >= 20;
    const auto& objects = jumping.step(stamp, {translated(post, {behind ? 0.18 : 0.0, 0.0})});
    ASSERT_EQ(objects.size(), 1u);
    if (scan == 20) EXPECT_NE(objects[0].latest_sample.stamp, stamp) << "no displacement from the jump";
    if (behind) {
      EXPECT_NE(objects[0].state, ObstacleState::Moving) << "scan " << scan;
      EXPECT_LT(objects[0].velocity.norm(), 0.05) << "scan " << scan;
    }
    const auto& moving = fast.step(stamp, {translated(post, {0.0, 0.05 * scan})});
    ASSERT_EQ(moving.size(), 1u);
    if (scan >= 20) EXPECT_NEAR(moving[0].velocity.y(), 2.0, 0.05) << "scan " << scan;
  }
}

/// Scans of a post walking along y at 1 m/s, at 40 Hz, unseen in scans [hidden_from, hidden_to)
/// and seen again `offset` (m, along x) from where it walks.
std::vector<std::vector<TrackedObject>> hiddenWalk(const MotionClassificationParams& params, int hidden_from,
                                                   int hidden_to, double offset) {
  const WorldObject post = realObject({{3.0, -0.04}, {2.96, 0.0}, {3.0, 0.04}});
  TrackingRun run(params);
  std::vector<std::vector<TrackedObject>> scans;
  for (int scan = 0; scan < 60; ++scan) {
    const double stamp = 0.025 * scan;
    const bool hidden = scan >= hidden_from && scan < hidden_to;
    const double x = scan >= hidden_to ? offset : 0.0;
    scans.push_back(run.step(stamp, hidden ? std::vector<WorldObject>{}
                                           : std::vector<WorldObject>{translated(post, {x, stamp})}));
  }
  return scans;
}

TEST(ObjectTracker, AMovingObjectHiddenForAMomentKeepsItsTrack) {
  // Hidden for 0.1 s (a leg behind the other), it is seen again where it was heading: the same
  // id, still MOVING at its speed, the gap a displacement that is not real.
  const auto scans = hiddenWalk(MotionClassificationParams(), 30, 34, 0.0);
  ASSERT_EQ(scans[29].size(), 1u);
  ASSERT_EQ(scans[34].size(), 1u);
  EXPECT_EQ(scans[29][0].state, ObstacleState::Moving);
  EXPECT_EQ(scans[34][0].id, scans[29][0].id);
  EXPECT_FALSE(scans[34][0].latest_sample.real);
  EXPECT_NEAR(scans[34][0].latest_sample.duration, 0.125, 1e-9);
  for (int scan = 34; scan < 60; ++scan) {
    EXPECT_EQ(scans[scan][0].state, ObstacleState::Moving) << "scan " << scan;
    EXPECT_NEAR(scans[scan][0].velocity.y(), 1.0, 0.1) << "scan " << scan;
  }
}

TEST(ObjectTracker, ANewObjectFarFromWhereALostTrackWasHeadingStartsItsOwn) {
  MotionClassificationParams params;
  const auto away = hiddenWalk(params, 30, 34, 0.5);  // seen again 0.5 m aside
  EXPECT_NE(away[34][0].id, away[29][0].id);
  EXPECT_EQ(away[34][0].state, ObstacleState::Unknown);
  const auto late = hiddenWalk(params, 30, 42, 0.0);  // hidden for 0.3 s, more than the memory
  EXPECT_NE(late[42][0].id, late[29][0].id);
  params.lost_track_memory = 0.0;  // not kept at all
  const auto forgotten = hiddenWalk(params, 30, 34, 0.0);
  EXPECT_NE(forgotten[34][0].id, forgotten[29][0].id);
}

TEST(ObjectTracker, AYoungTrackMovingFastHiddenForAMomentKeepsItsTrack) {
  // Hidden from 0.125 s to 0.175 s, before it is old enough to be classified, it had moved at
  // 1 m/s over half of min_observation_time: seen again where it was heading, it keeps its id.
  const MotionClassificationParams params;
  const auto scans = hiddenWalk(params, 5, 7, 0.0);
  ASSERT_EQ(scans[4].size(), 1u);
  ASSERT_EQ(scans[7].size(), 1u);
  ASSERT_EQ(scans[4][0].state, ObstacleState::Unknown);
  ASSERT_GE(scans[4][0].gait_duration, 0.5 * params.min_observation_time);
  EXPECT_EQ(scans[7][0].id, scans[4][0].id);
  EXPECT_FALSE(scans[7][0].latest_sample.real);
  // A young track that moved by one jump (2 m/s for one scan, a new object's outline changing)
  // and then stood still is not kept: the object seen again in its place starts a new track.
  const WorldObject post = realObject({{3.0, -0.04}, {2.96, 0.0}, {3.0, 0.04}});
  TrackingRun jumped(params);
  std::vector<std::vector<TrackedObject>> steps;
  for (int scan = 0; scan < 8; ++scan) {
    const bool hidden = scan >= 5 && scan < 7;
    const double y = scan >= 1 ? 0.05 : 0.0;
    steps.push_back(jumped.step(0.025 * scan, hidden ? std::vector<WorldObject>{}
                                                     : std::vector<WorldObject>{translated(post, {0.0, y})}));
  }
  ASSERT_EQ(steps[4].size(), 1u);
  ASSERT_EQ(steps[7].size(), 1u);
  ASSERT_GT(steps[4][0].gait_speed, params.moving_speed) << "the jump alone is fast";
  EXPECT_LT(steps[4][0].gait_steady_speed, params.moving_speed);
  EXPECT_NE(steps[7][0].id, steps[4][0].id);
}

/// A person far away setting off: the stance leg stands at (3, 0) (or whatever `standing` holds,
/// seen in every scan); the swinging leg walks along y at `speed` (m/s) from (3, 0.15) at scan 10,
/// seen only in the scans that `seen` lists, hidden behind the stance leg in the others, its
/// points `apparent` or real. The tracked objects of the swinging leg per scan (none while it is
/// hidden), at 40 Hz.
std::vector<std::vector<TrackedObject>> legSeenInMoments(const std::vector<WorldObject>& standing,
                                                         const std::vector<int>& seen, double speed,
                                                         bool apparent = false) {
  WorldObject leg = realObject({{3.0, -0.04}, {2.96, 0.0}, {3.0, 0.04}});
  for (WorldPoint& point : leg) point.apparent = apparent;
  TrackingRun run;
  std::vector<std::vector<TrackedObject>> swinging;
  for (int scan = 0; scan < 24; ++scan) {
    std::vector<WorldObject> objects = standing;
    const bool leg_seen = std::find(seen.begin(), seen.end(), scan) != seen.end();
    if (leg_seen) objects.push_back(translated(leg, {0.0, 0.15 + speed * 0.025 * (scan - 10)}));
    const auto& tracked = run.step(0.025 * scan, objects);
    swinging.emplace_back();
    if (leg_seen) swinging.back().push_back(tracked.back());
  }
  return swinging;
}

TEST(ObjectTracker, ALegSeenInMomentsBesideTheStanceLegKeepsItsTrack) {
  // Three scans at a time (two displacements, 0.05 s: too young for movesFastWhileYoung), hidden
  // for two: seen again where it was heading, it continues its track over the gap.
  const WorldObject stance_leg = realObject({{3.0, -0.04}, {2.96, 0.0}, {3.0, 0.04}});
  const std::vector<int> moments = {10, 11, 12, 15, 16, 17};
  const auto kept = legSeenInMoments({stance_leg}, moments, 1.6);
  ASSERT_EQ(kept[12].size(), 1u);
  ASSERT_EQ(kept[15].size(), 1u);
  EXPECT_EQ(kept[12][0].state, ObstacleState::Unknown);
  EXPECT_EQ(kept[15][0].id, kept[12][0].id);
  EXPECT_FALSE(kept[15][0].latest_sample.real) << "the gap is no displacement of its points";
  EXPECT_EQ(kept[17][0].id, kept[12][0].id);

  // Not without a small object tracked beside it (alone, or beside a wall), not from one
  // displacement, nor from apparent ones, not when it is slower than the noise of two positions
  // (2 cm per scan, 0.8 m/s), and not after more than half of min_observation_time hidden.
  const auto alone = legSeenInMoments({}, moments, 1.6);
  EXPECT_NE(alone[15][0].id, alone[12][0].id);
  const auto by_a_wall = legSeenInMoments({realObject({{3.1, -0.6}, {3.1, 0.0}, {3.1, 0.6}})}, moments, 1.6);
  EXPECT_NE(by_a_wall[15][0].id, by_a_wall[12][0].id);
  const auto once = legSeenInMoments({stance_leg}, {10, 11, 14, 15}, 2.4);  // 6 cm: beyond the noise
  EXPECT_NE(once[14][0].id, once[11][0].id);
  const auto apparent = legSeenInMoments({stance_leg}, moments, 2.4, true);
  EXPECT_NE(apparent[15][0].id, apparent[12][0].id);
  const auto slow = legSeenInMoments({stance_leg}, moments, 0.8);
  EXPECT_NE(slow[15][0].id, slow[12][0].id);
  const auto late = legSeenInMoments({stance_leg}, {10, 11, 12, 18, 19}, 1.6);
  EXPECT_NE(late[18][0].id, late[12][0].id);
}

TEST(ObjectTracker, SplitKeepsTheIdAndTheHistory) {
  TrackingRun run;
  // Two legs, points farther apart than a scan's motion (0.05 m at 0.5 m/s, 10 Hz).
  const WorldObject left = realObject({{2.0, 1.0}, {2.15, 1.0}});
  const WorldObject right = realObject({{2.45, 1.0}, {2.6, 1.0}});
  WorldObject together = left;
  together.insert(together.end(), right.begin(), right.end());
  TrackedObject before_split;
  int scan = 0;
  for (; scan <= 10; ++scan) {
    before_split = run.step(0.1 * scan, {translated(together, {0.05 * scan, 0.0})})[0];
  }
  ASSERT_EQ(before_split.state, ObstacleState::Moving);
  const Eigen::Vector2d offset(0.05 * scan, 0.0);
  const auto& after = run.step(0.1 * scan, {translated(left, offset), translated(right, offset)});
  ASSERT_EQ(after.size(), 2u);
  EXPECT_EQ(after[0].id, before_split.id);  // tie (two pairs each): the first object keeps it
  EXPECT_NE(after[1].id, before_split.id);
  for (const TrackedObject& part : after) {
    EXPECT_EQ(part.state, ObstacleState::Moving);
    EXPECT_EQ(part.observations, before_split.observations + 1);
    EXPECT_DOUBLE_EQ(part.first_seen, before_split.first_seen);
    EXPECT_NEAR(part.velocity.x(), 0.5, 0.02);
  }
}

TEST(ObjectTracker, MergeKeepsTheIdWithMostPairs) {
  TrackingRun run;
  const WorldObject small = realObject({{2.0, 1.0}, {2.1, 1.05}});
  const WorldObject large = realObject({{2.3, 1.0}, {2.35, 1.1}, {2.4, 1.05}});
  std::uint32_t large_id = 0;
  for (int scan = 0; scan < 5; ++scan) {
    const auto& objects = run.step(0.1 * scan, {small, large});
    ASSERT_EQ(objects.size(), 2u);
    large_id = objects[1].id;
  }
  WorldObject merged = small;
  merged.insert(merged.end(), large.begin(), large.end());
  const auto& objects = run.step(0.5, {merged});
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_EQ(objects[0].id, large_id);
  EXPECT_EQ(objects[0].observations, 6u);
}

TEST(ObjectTracker, AMergedObjectBecomesMovingOnItsDisplacementsSinceTheMerge) {
  // Two posts 0.12 m apart walk along y at 1 m/s, 40 scans/s. Apart, each is MOVING once tracked
  // for min_observation_time (0.2 s). Seen as one object from 0.1 s on, the merged track carries
  // the history of one post, but only its displacements after the merge can make it MOVING: from
  // 0.2 s after it. Its velocity is measured all along.
  const WorldObject left = realObject({{3.0, -0.02}, {3.0, 0.02}});
  const WorldObject right = translated(left, {0.0, 0.12});
  WorldObject together = left;
  together.insert(together.end(), right.begin(), right.end());
  constexpr double kPeriod = 0.025;
  constexpr int kMergeScan = 4;
  TrackingRun apart, merging;
  int apart_moving_from = -1, merged_moving_from = -1;
  for (int scan = 0; scan < 20; ++scan) {
    const double stamp = kPeriod * scan;
    const Eigen::Vector2d walked(0.0, stamp);
    const auto& separate = apart.step(stamp, {translated(left, walked), translated(right, walked)});
    ASSERT_EQ(separate.size(), 2u);
    if (apart_moving_from < 0 && separate[0].state == ObstacleState::Moving) apart_moving_from = scan;
    const auto& seen = scan < kMergeScan
                           ? merging.step(stamp, {translated(left, walked), translated(right, walked)})
                           : merging.step(stamp, {translated(together, walked)});
    ASSERT_EQ(seen.size(), scan < kMergeScan ? 2u : 1u);
    if (merged_moving_from < 0 && seen[0].state == ObstacleState::Moving) merged_moving_from = scan;
    if (scan > kMergeScan + 1) EXPECT_NEAR(seen[0].velocity.y(), 1.0, 0.05) << "scan " << scan;
  }
  EXPECT_EQ(apart_moving_from, 8);  // 0.2 s tracked
  // The merge scan adds no displacement (a change of shape); 0.2 s of them after it.
  EXPECT_EQ(merged_moving_from, kMergeScan + 8);
}

TEST(ObjectTracker, SmallChangesOfShapeDoNotMoveTheCentroidHistory) {
  // A post 3 m ahead stands still, its three points sliding along its outline so that the median
  // of their displacements is 1 cm per scan (0.4 m/s at 40 scans/s) while its centroid stays: it
  // is not MOVING, since its centroid does not move. Every fourth scan a piece 12 cm beyond its
  // end joins it unseen (only the post's track has pairs with it), and in the next it splits off
  // seen (the post's track has pairs with two objects); the centroid jumps by 6.6 cm and back,
  // within the noise of two positions (8.5 cm). Re-referencing the centroid history at the split
  // alone would move its older positions back by 6.6 cm every 0.1 s, a centroid moving at
  // 0.66 m/s, and the post would be MOVING from 0.25 s on.
  const Eigen::Vector2d base[3] = {{3.0, -0.04}, {2.97, 0.0}, {3.0, 0.04}};
  // Offsets (cm, along y) of the three points in the three states the post cycles through: each
  // transition moves two points by +1 cm and one by -2 cm, so the median moves by +1 cm and each
  // point comes back every third scan.
  const double offsets[3][3] = {{0.0, 0.0, 0.0}, {1.0, 1.0, -2.0}, {-1.0, 2.0, -1.0}};
  TrackingRun run;
  for (int scan = 0; scan < 60; ++scan) {
    const double stamp = 0.025 * scan;
    std::vector<Eigen::Vector2d> points;
    for (int k = 0; k < 3; ++k) points.push_back(base[k] + Eigen::Vector2d(0.0, 0.01 * offsets[scan % 3][k]));
    WorldObject post = realObject(points);
    std::vector<WorldObject> objects;
    const WorldObject piece = realObject({{3.0, 0.16}, {3.0, 0.17}});
    if (scan % 4 == 2) {  // joined
      post.insert(post.end(), piece.begin(), piece.end());
      objects = {post};
    } else if (scan % 4 == 3) {  // split off
      objects = {post, piece};
    } else {
      objects = {post};
    }
    const auto& tracked = run.step(stamp, objects);
    ASSERT_FALSE(tracked.empty());
    EXPECT_NE(tracked[0].state, ObstacleState::Moving) << "scan " << scan;
  }
}

TEST(ObjectTracker, ObjectsAppearAndDisappear) {
  TrackingRun run;
  const WorldObject other = translated(kBox, {-4.0, 0.0});
  const std::uint32_t box_id = run.step(0.0, {kBox})[0].id;
  const auto& both = run.step(0.1, {kBox, other});
  ASSERT_EQ(both.size(), 2u);
  EXPECT_EQ(both[0].id, box_id);
  EXPECT_NE(both[1].id, box_id);
  EXPECT_EQ(both[1].state, ObstacleState::Unknown);
  EXPECT_EQ(both[1].observations, 1u);
  const std::uint32_t other_id = both[1].id;
  const auto& only_other = run.step(0.2, {other});
  ASSERT_EQ(only_other.size(), 1u);
  EXPECT_EQ(only_other[0].id, other_id);
  const auto& back = run.step(0.3, {kBox, other});  // the box's track ended: a new id
  EXPECT_NE(back[0].id, box_id);
  EXPECT_EQ(back[1].id, other_id);
}

TEST(ObjectTracker, ResetForgetsTracks) {
  TrackingRun run;
  std::uint32_t id = 0;
  for (int scan = 0; scan < 5; ++scan) id = run.step(0.1 * scan, {kBox})[0].id;
  run.tracker().reset();
  const ScanFeatures features = makeFeatures({kBox});
  const auto& objects = run.tracker().update(0.0, Pose2(), features, {}, {}, {ObjectDisplacement()});
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_GT(objects[0].id, id);
  EXPECT_EQ(objects[0].observations, 1u);
  EXPECT_EQ(objects[0].state, ObstacleState::Unknown);
}

}  // namespace
}  // namespace laser_moving_obstacles
