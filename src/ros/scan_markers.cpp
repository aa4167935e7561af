#include "laser_moving_obstacles/ros/scan_markers.h"

#include <array>

namespace laser_moving_obstacles {

std_msgs::ColorRGBA colourRGBA(float r, float g, float b, float a) {
  std_msgs::ColorRGBA c;
  c.r = r;
  c.g = g;
  c.b = b;
  c.a = a;
  return c;
}

namespace {

visualization_msgs::Marker makeMarker(const std_msgs::Header& header, const char* ns, int id,
                                      int type, double scale, double lifetime_seconds) {
  visualization_msgs::Marker marker;
  marker.header = header;
  marker.ns = ns;
  marker.id = id;
  marker.type = type;
  marker.action = visualization_msgs::Marker::ADD;
  marker.pose.orientation.w = 1.0;
  marker.scale.x = scale;
  marker.scale.y = scale;
  marker.scale.z = scale;
  marker.lifetime = ros::Duration(lifetime_seconds);
  return marker;
}

}  // namespace

visualization_msgs::MarkerArrayPtr makeScanMarkers(const ScanFeatures& features,
                                                   const std_msgs::Header& header,
                                                   double lifetime_seconds, bool upside_down) {
  static const std::array<std_msgs::ColorRGBA, 6> kObjectColours = {
      colourRGBA(0.12f, 0.47f, 0.71f), colourRGBA(0.58f, 0.40f, 0.74f), colourRGBA(0.09f, 0.75f, 0.81f),
      colourRGBA(0.55f, 0.34f, 0.29f), colourRGBA(0.89f, 0.47f, 0.76f), colourRGBA(0.50f, 0.50f, 0.50f)};

  visualization_msgs::MarkerArrayPtr markers(new visualization_msgs::MarkerArray);
  markers->markers.reserve(4);

  visualization_msgs::Marker segments = makeMarker(header, marker_namespace::kSegments, 0,
                                                   visualization_msgs::Marker::POINTS, 0.02, lifetime_seconds);
  segments.points.reserve(features.segment_beams.size());
  segments.colors.reserve(features.segment_beams.size());
  visualization_msgs::Marker polylines = makeMarker(header, marker_namespace::kPolylines, 1,
                                                    visualization_msgs::Marker::LINE_LIST, 0.01, lifetime_seconds);
  polylines.color = colourRGBA(0.1f, 0.1f, 0.1f);
  polylines.points.reserve(2 * features.polyline_beams.size());
  for (std::size_t o = 0; o < features.objects.size(); ++o) {
    const ScanObject& object = features.objects[o];
    const std_msgs::ColorRGBA& object_colour = kObjectColours[o % kObjectColours.size()];
    for (std::uint32_t i = object.beams.begin; i < object.beams.end; ++i) {
      segments.points.push_back(toPointMessage(features.point(features.segment_beams[i])));
      segments.colors.push_back(object_colour);
    }
    for (std::uint32_t i = object.polyline.begin; i + 1 < object.polyline.end; ++i) {
      polylines.points.push_back(toPointMessage(features.point(features.polyline_beams[i])));
      polylines.points.push_back(toPointMessage(features.point(features.polyline_beams[i + 1])));
    }
  }

  visualization_msgs::Marker real = makeMarker(header, marker_namespace::kRealPoints, 2,
                                               visualization_msgs::Marker::SPHERE_LIST, 0.06, lifetime_seconds);
  real.color = colourRGBA(0.17f, 0.63f, 0.17f);
  visualization_msgs::Marker apparent = makeMarker(header, marker_namespace::kApparentPoints, 3,
                                                   visualization_msgs::Marker::SPHERE_LIST, 0.06, lifetime_seconds);
  apparent.color = colourRGBA(1.0f, 0.50f, 0.05f);
  for (const SignificantPoint& point : features.significant_points) {
    (point.apparent ? apparent : real).points.push_back(toPointMessage(point.position));
  }

  markers->markers.push_back(std::move(segments));
  markers->markers.push_back(std::move(polylines));
  markers->markers.push_back(std::move(real));
  markers->markers.push_back(std::move(apparent));
  if (upside_down) {
    for (visualization_msgs::Marker& marker : markers->markers) {
      marker.pose.orientation.w = 0.0;  // roll pi: the upright frame's (x, y) is the scan's (x, -y)
      marker.pose.orientation.x = 1.0;
    }
  }
  return markers;
}

}  // namespace laser_moving_obstacles
