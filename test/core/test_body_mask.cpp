// The robot's own body learned per beam: returns that keep their range while the scanner moves.

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "laser_moving_obstacles/core/body_mask.h"
#include "laser_moving_obstacles/core/scan_perception.h"
#include "synthetic_room.h"

using namespace laser_moving_obstacles;
using namespace laser_moving_obstacles::testing_support;

namespace {

constexpr std::size_t kBodyFirst = 40, kBodyLast = 80;  // a bumper seen at 0.3-0.35 m
constexpr double kRate = 10.0;                          // Hz

/// The furnished room from a sensor driving at `speed` along x and turning at `turn_rate`, with
/// the robot's bumper in beams kBodyFirst..kBodyLast, 1 cm noise on everything.
std::vector<float> sceneAt(int k, double speed, double turn_rate, Pose2& pose) {
  SyntheticScanner scanner;
  scanner.noise_sigma = 0.01;
  scanner.seed = static_cast<unsigned>(k + 1);
  pose = Pose2(-2.0 + speed * k / kRate, 0.3, turn_rate * k / kRate);
  std::vector<float> ranges = scanner.scan(seenFrom(furnishedRoom(), pose));
  std::mt19937 random(k + 100);
  std::normal_distribution<double> noise(0.0, 0.01);
  for (std::size_t beam = kBodyFirst; beam <= kBodyLast; ++beam)
    ranges[beam] = static_cast<float>(0.3 + 0.05 * (beam - kBodyFirst) / (kBodyLast - kBodyFirst) + noise(random));
  return ranges;
}

/// Runs `scans` scans through a BodyMask; the scan at which it was learned, or -1.
int learn(BodyMask& mask, int scans, double speed, double turn_rate) {
  const SyntheticScanner scanner;
  for (int k = 0; k < scans; ++k) {
    Pose2 pose;
    const std::vector<float> ranges = sceneAt(k, speed, turn_rate, pose);
    if (mask.observe(ScanView(ranges, scanner.geometry), pose, RangeNoiseModel())) return k;
  }
  return -1;
}

TEST(BodyMask, TheBeamsOnTheRobotAreLearnedOnceItHasDrivenAMetre) {
  BodyMask mask;
  const int learned_at = learn(mask, 40, 0.5, 0.0);
  EXPECT_EQ(learned_at, 20);  // 1 m at 0.5 m/s and 10 Hz
  ASSERT_TRUE(mask.learned());
  const std::vector<float>& body = mask.bodyRanges();
  for (std::size_t beam = kBodyFirst; beam <= kBodyLast; ++beam) {
    EXPECT_GT(body[beam], 0.3f + 0.05f * (beam - kBodyFirst) / (kBodyLast - kBodyFirst) + 0.03f) << beam;
    EXPECT_LT(body[beam], 0.5f) << beam;
  }
  // The room's walls and furniture changed their ranges as the robot drove: not the body; the
  // body's neighbours only cover what they see no farther than its edge.
  EXPECT_LE(mask.maskedBeams(), kBodyLast - kBodyFirst + 3);
}

TEST(BodyMask, TurningAQuarterTurnInPlaceLearnsItToo) {
  BodyMask mask;
  EXPECT_GT(learn(mask, 40, 0.0, 1.0), 0);
  EXPECT_EQ(mask.maskedBeams(), kBodyLast - kBodyFirst + 3);
}

TEST(BodyMask, AStandingRobotLearnsNothing) {
  BodyMask mask;
  EXPECT_EQ(learn(mask, 100, 0.0, 0.0), -1);
  EXPECT_FALSE(mask.learned());
  EXPECT_TRUE(mask.bodyRanges().empty());
}

TEST(BodyMask, NothingFartherThanBodyMaxRangeIsTheBody) {
  BodyMaskParams params;
  params.max_range = 0.25;  // the bumper is at 0.3 m
  BodyMask mask(params);
  EXPECT_GT(learn(mask, 40, 0.5, 0.0), 0);
  EXPECT_EQ(mask.maskedBeams(), 0u);
}

TEST(BodyMask, AnotherScanGeometryStartsTheLearningAgain) {
  BodyMask mask;
  const SyntheticScanner scanner;
  Pose2 pose;
  std::vector<float> ranges = sceneAt(0, 0.5, 0.0, pose);
  mask.observe(ScanView(ranges, scanner.geometry), Pose2(), RangeNoiseModel());
  ranges.resize(500);
  // Had the first scan counted, 1 m of travel would complete the learning here.
  EXPECT_FALSE(mask.observe(ScanView(ranges, scanner.geometry), Pose2(0.6, 0, 0), RangeNoiseModel()));
  EXPECT_FALSE(mask.observe(ScanView(ranges, scanner.geometry), Pose2(1.1, 0, 0), RangeNoiseModel()));
  EXPECT_TRUE(mask.observe(ScanView(ranges, scanner.geometry), Pose2(1.7, 0, 0), RangeNoiseModel()));
}

TEST(BodyMask, ThePerceptionReadsTheBodyAsTooCloseAndKeepsTheRest) {
  BodyMask mask;
  ASSERT_GT(learn(mask, 40, 0.5, 0.0), 0);
  const SyntheticScanner scanner;
  Pose2 pose;
  const std::vector<float> ranges = sceneAt(50, 0.5, 0.0, pose);
  ScanPerception perception;
  const ScanFeatures& before = perception.process(ScanView(ranges, scanner.geometry));
  std::size_t body_points = 0;
  for (std::size_t beam = kBodyFirst; beam <= kBodyLast; ++beam) body_points += before.beam_status[beam] == BeamStatus::Valid;
  EXPECT_EQ(body_points, kBodyLast - kBodyFirst + 1);
  const std::size_t objects_before = before.objects.size();

  perception.setBodyRanges(mask.bodyRanges());
  const ScanFeatures& after = perception.process(ScanView(ranges, scanner.geometry));
  for (std::size_t beam = kBodyFirst; beam <= kBodyLast; ++beam)
    EXPECT_EQ(after.beam_status[beam], BeamStatus::TooClose) << beam;
  EXPECT_EQ(after.objects.size(), objects_before - 1);  // the bumper's object is gone
  for (std::size_t beam = kBodyLast + 5; beam < ranges.size(); beam += 50)
    EXPECT_EQ(after.beam_status[beam], before.beam_status[beam]) << beam;
}

}  // namespace

/// Drives 3 windows (60 scans at 0.5 m/s) with beams `edge` seeing the bumper's edge at 0.36 m in
/// the scans `shows(k)` says, the room behind it otherwise; the mask's range at `edge` after each
/// window.
std::vector<float> edgeRangesAfterWindows(std::size_t edge, bool (*shows)(int)) {
  const SyntheticScanner scanner;
  BodyMask mask;
  std::vector<float> after;
  for (int k = 0; k < 60; ++k) {
    Pose2 pose;
    std::vector<float> ranges = sceneAt(k, 0.5, 0.0, pose);
    if (shows(k)) ranges[edge] = 0.36f;
    if (mask.observe(ScanView(ranges, scanner.geometry), pose, RangeNoiseModel())) after.push_back(mask.bodyRanges()[edge]);
  }
  return after;
}

TEST(BodyMask, AWobblingBodyEdgeStaysMaskedAndAPillarLeftBehindLeavesIt) {
  constexpr std::size_t kEdge = kBodyLast + 5;  // beyond the widening of the bumper's own edge
  // The edge shows in every scan of the first window, then in one scan of three: it sees past
  // its body range in two of three, and is still the body.
  const std::vector<float> wobbling = edgeRangesAfterWindows(kEdge, [](int k) { return k < 20 || k % 3 == 0; });
  ASSERT_GE(wobbling.size(), 2u);
  for (const float range : wobbling) EXPECT_GT(range, 0.36f);
  // A pillar kept at 0.36 m for the first window, then left behind: the beam sees past it from
  // then on, and it leaves the mask.
  const std::vector<float> pillar = edgeRangesAfterWindows(kEdge, [](int k) { return k < 20; });
  ASSERT_GE(pillar.size(), 2u);
  EXPECT_GT(pillar.front(), 0.36f);
  EXPECT_EQ(pillar.back(), 0.f);
}
