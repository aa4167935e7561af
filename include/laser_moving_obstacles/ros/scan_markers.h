#pragma once

#include <geometry_msgs/Point.h>
#include <std_msgs/ColorRGBA.h>
#include <std_msgs/Header.h>
#include <visualization_msgs/MarkerArray.h>

#include "laser_moving_obstacles/core/scan_features.h"

namespace laser_moving_obstacles {

/// Namespaces of the markers that show one scan's perception.
namespace marker_namespace {
constexpr const char* kSegments = "segments";
constexpr const char* kPolylines = "polylines";
constexpr const char* kRealPoints = "real_significant_points";
constexpr const char* kApparentPoints = "apparent_significant_points";
}  // namespace marker_namespace

std_msgs::ColorRGBA colourRGBA(float r, float g, float b, float a = 1.f);

/// A planar point (Eigen 2-vector, float or double) as a message, z = 0.
template <class Vector2>
geometry_msgs::Point toPointMessage(const Vector2& p) {
  geometry_msgs::Point point;
  point.x = p.x();
  point.y = p.y();
  return point;
}

/// Markers in the scan's frame: segment points coloured per object, simplified polylines as line
/// lists, real significant points in green and apparent ones in orange. Always the same four
/// markers (ids 0-3), so each message replaces the previous one in RViz. `upside_down`: the
/// features are in the scan's frame turned upright (ScanOrientation), which the markers' pose
/// turns back.
visualization_msgs::MarkerArrayPtr makeScanMarkers(const ScanFeatures& features,
                                                   const std_msgs::Header& header,
                                                   double lifetime_seconds, bool upside_down = false);

}  // namespace laser_moving_obstacles
