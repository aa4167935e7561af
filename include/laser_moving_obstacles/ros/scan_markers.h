#pragma once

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

/// Markers in the scan's frame: segment points coloured per object, simplified polylines as line
/// lists, real significant points in green and apparent ones in orange. Always the same four
/// markers (ids 0-3), so each message replaces the previous one in RViz.
visualization_msgs::MarkerArrayPtr makeScanMarkers(const ScanFeatures& features,
                                                   const std_msgs::Header& header,
                                                   double lifetime_seconds);

}  // namespace laser_moving_obstacles
