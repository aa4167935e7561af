// Runs the detector's pipeline over the scans of a bag as fast as the CPU allows.
//
//   process_bag --input IN.bag [--output OUT.bag] [--scan-topic T] [--per-scan] [--limit N]
//
// Prints, per scan with --per-scan, what the perception found, and at the end
// "N scans, X scans/s, Y us/scan median". With --output, writes the `markers` of every scan,
// stamped like the scan.
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <ros/time.h>
#include <sensor_msgs/LaserScan.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "laser_moving_obstacles/core/scan_perception.h"
#include "laser_moving_obstacles/ros/scan_conversion.h"
#include "laser_moving_obstacles/ros/scan_markers.h"

using namespace laser_moving_obstacles;

namespace {

struct Options {
  std::string input, output, scan_topic;
  bool per_scan = false;
  long limit = -1;
};

void usage(const char* program) {
  std::fprintf(stderr,
               "usage: %s --input IN.bag [--output OUT.bag] [--scan-topic TOPIC] [--per-scan] [--limit N]\n"
               "  --scan-topic  LaserScan topic to read (default: the bag's first LaserScan topic)\n"
               "  --per-scan    print what was found in each scan\n"
               "  --limit N     stop after N scans\n",
               program);
}

bool parse(int argc, char** argv, Options& options) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&](std::string& out) {
      if (i + 1 >= argc) return false;
      out = argv[++i];
      return true;
    };
    std::string number;
    if (arg == "--input") {
      if (!value(options.input)) return false;
    } else if (arg == "--output") {
      if (!value(options.output)) return false;
    } else if (arg == "--scan-topic") {
      if (!value(options.scan_topic)) return false;
    } else if (arg == "--per-scan") {
      options.per_scan = true;
    } else if (arg == "--limit") {
      if (!value(number)) return false;
      options.limit = std::strtol(number.c_str(), nullptr, 10);
    } else if (arg == "-h" || arg == "--help") {
      return false;
    } else {
      std::fprintf(stderr, "unknown argument: %s\n", arg.c_str());
      return false;
    }
  }
  return !options.input.empty();
}

std::string firstLaserScanTopic(const rosbag::Bag& bag) {
  rosbag::View view(bag);
  for (const rosbag::ConnectionInfo* connection : view.getConnections()) {
    if (connection->datatype == "sensor_msgs/LaserScan") return connection->topic;
  }
  return std::string();
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  if (!parse(argc, argv, options)) {
    usage(argv[0]);
    return 2;
  }
  ros::Time::init();
  try {
    rosbag::Bag input(options.input, rosbag::bagmode::Read);
    if (options.scan_topic.empty()) options.scan_topic = firstLaserScanTopic(input);
    if (options.scan_topic.empty()) {
      std::fprintf(stderr, "%s holds no sensor_msgs/LaserScan topic\n", options.input.c_str());
      return 1;
    }
    rosbag::Bag output;
    if (!options.output.empty()) output.open(options.output, rosbag::bagmode::Write);

    ScanPerception perception;
    std::vector<double> microseconds;
    std::size_t skipped = 0;
    const auto wall_start = std::chrono::steady_clock::now();
    rosbag::View view(input, rosbag::TopicQuery(options.scan_topic));
    for (const rosbag::MessageInstance& message : view) {
      if (options.limit >= 0 && static_cast<long>(microseconds.size()) >= options.limit) break;
      const sensor_msgs::LaserScan::ConstPtr scan = message.instantiate<sensor_msgs::LaserScan>();
      if (!scan) continue;
      const std::string problem = describeLaserScanProblem(*scan);
      if (!problem.empty()) {
        if (skipped++ == 0) std::fprintf(stderr, "skipping scan at %.3f: %s\n", scan->header.stamp.toSec(), problem.c_str());
        continue;
      }
      const auto start = std::chrono::steady_clock::now();
      const ScanFeatures& features = perception.process(viewOf(*scan));
      const double elapsed =
          std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
      microseconds.push_back(elapsed);

      if (options.per_scan) {
        std::size_t apparent = 0;
        for (const SignificantPoint& point : features.significant_points) apparent += point.apparent;
        std::printf("scan %5zu  t=%.3f  %4zu beams  %3zu segments  %4zu simplified points  "
                    "%3zu real + %3zu apparent significant points  %7.1f us\n",
                    microseconds.size() - 1, scan->header.stamp.toSec(), scan->ranges.size(),
                    features.objects.size(), features.polyline_beams.size(),
                    features.significant_points.size() - apparent, apparent, elapsed);
      }
      if (!options.output.empty()) {
        std_msgs::Header header = scan->header;
        header.frame_id = withoutLeadingSlash(header.frame_id);
        output.write("markers", message.getTime(), makeScanMarkers(features, header, 0.0));
      }
    }
    const double wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    if (skipped > 0) std::fprintf(stderr, "%zu scans skipped\n", skipped);
    if (microseconds.empty()) {
      std::fprintf(stderr, "no scan processed on %s\n", options.scan_topic.c_str());
      return 1;
    }
    std::vector<double> sorted = microseconds;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    std::printf("%zu scans, %.0f scans/s, %.1f us/scan median\n", microseconds.size(),
                microseconds.size() / wall_seconds, sorted[sorted.size() / 2]);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "process_bag: %s\n", error.what());
    return 1;
  }
  return 0;
}
