// The obstacle array as users read it: one obstacle per person, with its legs as parts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "feature_builder.h"
#include "laser_moving_obstacles/ros/detection_messages.h"

namespace laser_moving_obstacles {
namespace {

using testing_support::makeFeatures;
using testing_support::realObject;

/// Two legs and a wall, each with a polyline through its significant points.
ScanFeatures legsAndWall() {
  ScanFeatures features = makeFeatures({realObject({{2.0, -0.05}, {2.0, 0.05}}),
                                        realObject({{2.0, 0.25}, {2.0, 0.35}}),
                                        realObject({{5.0, -1.0}, {5.0, 0.0}, {5.0, 1.0}})});
  for (ScanObject& object : features.objects) {
    object.polyline.begin = static_cast<std::uint32_t>(features.polyline_beams.size());
    for (std::uint32_t k = object.significant_points.begin; k < object.significant_points.end; ++k) {
      const SignificantPoint& point = features.significant_points[k];
      if (features.points.size() <= point.beam) features.points.resize(point.beam + 1);
      features.points[point.beam] = point.position;
      features.polyline_beams.push_back(point.beam);
    }
    object.polyline.end = static_cast<std::uint32_t>(features.polyline_beams.size());
  }
  return features;
}

TrackedObject tracked(std::uint32_t id, std::uint32_t object, ObstacleState state, const Eigen::Vector2d& position) {
  TrackedObject result;
  result.id = id;
  result.object = object;
  result.state = state;
  result.position = position;
  return result;
}

class DetectionMessagesTest : public ::testing::Test {
 protected:
  DetectionMessagesTest() : features_(legsAndWall()) {
    frames_.fixed_frame = "odom";
    result_.objects = {tracked(1, 0, ObstacleState::Moving, {2.0, 0.0}),
                       tracked(2, 1, ObstacleState::Moving, {2.0, 0.3}),
                       tracked(3, 2, ObstacleState::Static, {5.0, 0.0})};
    result_.hidden_objects = {tracked(4, 0, ObstacleState::Moving, {2.1, 0.1}),
                              tracked(5, 0, ObstacleState::Moving, {7.0, 0.0})};
    TrackedPerson person;
    person.track = tracked(10, 0, ObstacleState::Moving, {2.0, 0.15});
    person.track.velocity = Eigen::Vector2d(1.0, 0.0);
    person.parts = {0, 1};
    person.hidden_parts = {0};
    result_.people = {person};
  }

  ScanFeatures features_;
  DetectionResult result_;
  DetectorFrames frames_;
};

TEST_F(DetectionMessagesTest, APersonIsOneObstacleAndItsLegsAreOnlyItsParts) {
  const MovingObstacleArrayPtr array = makeObstacleArray(features_, result_, frames_, ros::Time(3.0));
  std::vector<std::uint32_t> ids;
  for (const MovingObstacle& obstacle : array->obstacles) ids.push_back(obstacle.id);
  EXPECT_EQ(ids, (std::vector<std::uint32_t>{3, 10, 5}));

  const MovingObstacle& person = array->obstacles[1];
  EXPECT_EQ(person.state, MovingObstacle::MOVING);
  EXPECT_DOUBLE_EQ(person.position.y, 0.15);
  EXPECT_DOUBLE_EQ(person.velocity.x, 1.0);
  ASSERT_EQ(person.parts.size(), 3u);
  EXPECT_EQ(person.parts[0].id, 1u);
  EXPECT_EQ(person.parts[1].id, 2u);
  EXPECT_EQ(person.parts[2].id, 4u);
  EXPECT_EQ(person.parts[0].outline.size(), 2u);
  EXPECT_TRUE(person.parts[2].outline.empty()) << "a hidden leg has no outline";
  EXPECT_EQ(person.significant_points.size(), 4u) << "both legs' significant points";
  EXPECT_EQ(person.apparent.size(), person.significant_points.size());
  EXPECT_EQ(person.outline.size(), 4u);
  EXPECT_EQ(array->obstacles[0].parts.size(), 0u);
  EXPECT_EQ(array->obstacles[0].outline.size(), 3u);
  EXPECT_TRUE(array->obstacles[2].outline.empty());
}

TEST_F(DetectionMessagesTest, MarkersDrawEachLegOfAPersonOnItsOwn) {
  const MovingObstacleArrayPtr array = makeObstacleArray(features_, result_, frames_, ros::Time(3.0));
  visualization_msgs::MarkerArray markers;
  std::int32_t ids_in_use = 0;
  appendObstacleMarkers(*array, "laser", 0.0, markers, ids_in_use);
  const auto outlines = std::find_if(markers.markers.begin(), markers.markers.end(), [](const visualization_msgs::Marker& m) {
    return m.type == visualization_msgs::Marker::LINE_LIST;
  });
  ASSERT_NE(outlines, markers.markers.end());
  // Wall: two segments; each leg: one; nothing joins the legs.
  EXPECT_EQ(outlines->points.size(), 2u * (2 + 1 + 1));
}

TEST_F(DetectionMessagesTest, MarkersOfObjectsNoLongerMovingAreDeletedOneByOneNeverAllAtOnce) {
  const MovingObstacleArrayPtr moving = makeObstacleArray(features_, result_, frames_, ros::Time(3.0));
  const auto count = [](const visualization_msgs::MarkerArray& markers, std::uint8_t action) {
    return std::count_if(markers.markers.begin(), markers.markers.end(),
                         [&](const visualization_msgs::Marker& m) { return m.action == action; });
  };
  std::int32_t ids_in_use = 0;
  visualization_msgs::MarkerArray first;
  appendObstacleMarkers(*moving, "laser", 0.0, first, ids_in_use);
  const long arrows_and_labels = count(first, visualization_msgs::Marker::ADD) - 1;  // but the outlines
  ASSERT_GT(arrows_and_labels, 0);
  EXPECT_EQ(ids_in_use, arrows_and_labels + 1);
  EXPECT_EQ(count(first, visualization_msgs::Marker::DELETE), 0);

  // Nothing MOVING in the next scan: the arrows and labels go, by id; the outlines are replaced.
  MovingObstacleArray still = *moving;
  for (MovingObstacle& obstacle : still.obstacles) obstacle.state = MovingObstacle::STATIC;
  visualization_msgs::MarkerArray second;
  appendObstacleMarkers(still, "laser", 0.0, second, ids_in_use);
  EXPECT_EQ(count(second, visualization_msgs::Marker::ADD), 1);
  EXPECT_EQ(count(second, visualization_msgs::Marker::DELETE), arrows_and_labels);
  EXPECT_EQ(ids_in_use, 1);
  for (const visualization_msgs::MarkerArray* markers : {&first, &second})
    EXPECT_EQ(count(*markers, visualization_msgs::Marker::DELETEALL), 0);
}

TEST_F(DetectionMessagesTest, ObstacleMarkersAreInTheScanFrameWhereverTheSensorIs) {
  frames_.fixed_from_origin = Pose2(1.0, 2.0, 0.5);  // the sensor away from the fixed frame's origin
  const MovingObstacleArrayPtr array = makeObstacleArray(features_, result_, frames_, ros::Time(3.0));
  visualization_msgs::MarkerArray markers;
  std::int32_t ids_in_use = 0;
  appendObstacleMarkers(*array, "laser", 0.0, markers, ids_in_use);
  const geometry_msgs::Pose& sensor = array->sensor_pose;
  const double sensor_yaw = 2.0 * std::atan2(sensor.orientation.z, sensor.orientation.w);
  // A point of the fixed frame, seen from the sensor.
  const auto inSensor = [&](const geometry_msgs::Point& p) {
    const double dx = p.x - sensor.position.x, dy = p.y - sensor.position.y;
    return Eigen::Vector2d(std::cos(sensor_yaw) * dx + std::sin(sensor_yaw) * dy,
                           -std::sin(sensor_yaw) * dx + std::cos(sensor_yaw) * dy);
  };
  std::size_t labels = 0;
  for (const visualization_msgs::Marker& marker : markers.markers) {
    EXPECT_EQ(marker.header.frame_id, "laser");
    if (marker.type == visualization_msgs::Marker::LINE_LIST) {
      // The marker's pose is the fixed frame's in the sensor's: its origin is where the sensor sees it.
      geometry_msgs::Point origin;
      const Eigen::Vector2d expected = inSensor(origin);
      EXPECT_NEAR(marker.pose.position.x, expected.x(), 1e-9);
      EXPECT_NEAR(marker.pose.position.y, expected.y(), 1e-9);
      EXPECT_NEAR(2.0 * std::atan2(marker.pose.orientation.z, marker.pose.orientation.w), -sensor_yaw, 1e-9);
    }
    if (marker.type != visualization_msgs::Marker::TEXT_VIEW_FACING) continue;
    const auto obstacle = std::find_if(array->obstacles.begin(), array->obstacles.end(), [&](const MovingObstacle& o) {
      return marker.text.rfind(std::to_string(o.id) + " ", 0) == 0;
    });
    ASSERT_NE(obstacle, array->obstacles.end()) << marker.text;
    const Eigen::Vector2d expected = inSensor(obstacle->position);
    EXPECT_NEAR(marker.pose.position.x, expected.x(), 1e-9) << marker.text;
    EXPECT_NEAR(marker.pose.position.y, expected.y(), 1e-9) << marker.text;
    ++labels;
  }
  EXPECT_GT(labels, 0u);
}

TEST_F(DetectionMessagesTest, EveryObstacleAndPartCarriesTheReasonForItsStateAndTheLabelSaysIt) {
  result_.objects[0].reason = StateReason::Displacement;
  result_.objects[1].reason = StateReason::Group;
  result_.objects[2].reason = StateReason::StaticSurface;
  result_.hidden_objects[0].reason = result_.hidden_objects[1].reason = StateReason::Hidden;
  result_.people[0].track.reason = StateReason::Parts;
  const MovingObstacleArrayPtr array = makeObstacleArray(features_, result_, frames_, ros::Time(3.0));
  ASSERT_EQ(array->obstacles.size(), 3u);
  EXPECT_EQ(array->obstacles[0].reason, MovingObstacle::REASON_STATIC_SURFACE);
  const MovingObstacle& person = array->obstacles[1];
  EXPECT_EQ(person.reason, MovingObstacle::REASON_PARTS);
  ASSERT_EQ(person.parts.size(), 3u);
  EXPECT_EQ(person.parts[0].reason, MovingObstacle::REASON_DISPLACEMENT);
  EXPECT_EQ(person.parts[1].reason, MovingObstacle::REASON_GROUP);
  EXPECT_EQ(person.parts[2].reason, MovingObstacle::REASON_HIDDEN);
  EXPECT_EQ(array->obstacles[2].reason, MovingObstacle::REASON_HIDDEN);

  visualization_msgs::MarkerArray markers;
  std::int32_t ids_in_use = 0;
  appendObstacleMarkers(*array, "laser", 0.0, markers, ids_in_use);
  std::vector<std::string> labels;
  for (const visualization_msgs::Marker& marker : markers.markers)
    if (marker.type == visualization_msgs::Marker::TEXT_VIEW_FACING) labels.push_back(marker.text);
  EXPECT_EQ(labels, (std::vector<std::string>{"10 parts", "5 hidden"}));
}

}  // namespace
}  // namespace laser_moving_obstacles

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
