// Runs the detector's pipeline (the same ScanPipeline as the nodelet) over the scans of a bag as
// fast as the CPU allows, with the bag's TF for the sensor mounting and the wheel odometry.
//
//   process_bag --input IN.bag [--output OUT.bag] [--scan-topic T] [--params P.yaml]
//               [--scan-static] [--markers] [--per-scan] [--limit N]
//
// Writes `moving_obstacles` and `laser_odom` (and `scan_static`, `markers` when asked) stamped
// like the input scans, and ends by printing "N scans, X scans/s, Y us/scan median".
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <ros/time.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2/buffer_core.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>
#include <chrono>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include "laser_moving_obstacles/core/detector_params_file.h"
#include "laser_moving_obstacles/core/error_message.h"
#include "laser_moving_obstacles/ros/scan_conversion.h"
#include "laser_moving_obstacles/ros/scan_markers.h"
#include "laser_moving_obstacles/ros/scan_pipeline.h"

using namespace laser_moving_obstacles;

namespace {

struct Options {
  std::string input, output, scan_topic, params;
  PipelineSettings settings;
  bool scan_static = false, markers = false, per_scan = false;
  long limit = -1;
  bool help = false;
};

void usage(const char* program, std::FILE* stream) {
  std::fprintf(stream,
               "usage: %s --input IN.bag [--output OUT.bag] [--scan-topic TOPIC] [--params P.yaml]\n"
               "          [--odom-frame F] [--base-frame F] [--no-wheel-odometry]\n"
               "          [--scan-static] [--markers] [--per-scan] [--limit N]\n"
               "  --scan-topic  LaserScan topic to read (default: the bag's first LaserScan topic)\n"
               "  --params      YAML file of detector parameters (format of config/default.yaml)\n"
               "  --scan-static also write scan_static; --markers also write markers\n"
               "  --per-scan    print what was found in each scan; --limit N: stop after N scans\n",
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
    bool ok = true;
    if (arg == "--input") ok = value(options.input);
    else if (arg == "--output") ok = value(options.output);
    else if (arg == "--scan-topic") ok = value(options.scan_topic);
    else if (arg == "--params") ok = value(options.params);
    else if (arg == "--odom-frame") ok = value(options.settings.odom_frame);
    else if (arg == "--base-frame") ok = value(options.settings.base_frame);
    else if (arg == "--no-wheel-odometry") options.settings.use_wheel_odometry = false;
    else if (arg == "--scan-static") options.scan_static = true;
    else if (arg == "--markers") options.markers = true;
    else if (arg == "--per-scan") options.per_scan = true;
    else if (arg == "--limit") {
      ok = value(number);
      options.limit = std::strtol(number.c_str(), nullptr, 10);
    } else if (arg == "-h" || arg == "--help") {
      options.help = true;
      return true;
    } else {
      std::fprintf(stderr, "unknown argument: %s\n", arg.c_str());
      return false;
    }
    if (!ok) {
      std::fprintf(stderr, "%s needs a value\n", arg.c_str());
      return false;
    }
  }
  return true;
}

std::string firstLaserScanTopic(const rosbag::Bag& bag) {
  rosbag::View view(bag);
  for (const rosbag::ConnectionInfo* connection : view.getConnections()) {
    if (connection->datatype == "sensor_msgs/LaserScan") return connection->topic;
  }
  return std::string();
}

/// Every transform of the bag's /tf and /tf_static, so lookups can be made at any scan's stamp.
void loadTransforms(const rosbag::Bag& bag, tf2::BufferCore& buffer) {
  rosbag::View view(bag, rosbag::TopicQuery(std::vector<std::string>{"/tf", "/tf_static", "tf", "tf_static"}));
  for (const rosbag::MessageInstance& message : view) {
    const tf2_msgs::TFMessage::ConstPtr transforms = message.instantiate<tf2_msgs::TFMessage>();
    if (!transforms) continue;
    const bool is_static = message.getTopic().find("tf_static") != std::string::npos;
    for (geometry_msgs::TransformStamped transform : transforms->transforms) {
      transform.header.frame_id = withoutLeadingSlash(transform.header.frame_id);
      transform.child_frame_id = withoutLeadingSlash(transform.child_frame_id);
      buffer.setTransform(transform, "bag", is_static);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  const bool parsed = parse(argc, argv, options);
  if (options.help) {
    usage(argv[0], stdout);
    return 0;
  }
  if (!parsed || options.input.empty()) {
    usage(argv[0], stderr);
    return 2;
  }
  ros::Time::init();
  try {
    DetectorParams params;
    if (!options.params.empty()) {
      const ParamsFileResult file = loadDetectorParamsFile(options.params, params);
      if (!file.error.empty()) {
        std::fprintf(stderr, "process_bag: %s\n", file.error.c_str());
        return 2;
      }
      const std::set<std::string>& node_settings = nodeSettingNames();
      for (const std::string& key : file.unknown_keys) {
        if (!node_settings.count(key)) std::fprintf(stderr, "process_bag: %s: unknown parameter %s ignored\n",
                                                    options.params.c_str(), key.c_str());
      }
    }
    const std::string problem = describeDetectorParamsProblem(params);
    if (!problem.empty()) {
      std::fprintf(stderr, "process_bag: %s%sinvalid parameter %s\n", options.params.c_str(),
                   options.params.empty() ? "" : ": ", problem.c_str());
      return 2;
    }

    rosbag::Bag input;
    try {
      input.open(options.input, rosbag::bagmode::Read);
    } catch (const std::exception& error) {
      std::fprintf(stderr, "process_bag: %s: not a readable bag: %s\n", options.input.c_str(),
                   conciseErrorMessage(error.what()).c_str());
      return 2;
    }
    if (options.scan_topic.empty()) options.scan_topic = firstLaserScanTopic(input);
    if (options.scan_topic.empty()) {
      std::fprintf(stderr, "process_bag: %s: holds no sensor_msgs/LaserScan topic\n", options.input.c_str());
      return 2;
    }
    rosbag::View whole(input);
    // Every transform of the bag stays available; in seconds of double, as a bag whose stamps
    // span more than 2^31 s would overflow ros::Duration's arithmetic.
    const double span = std::min(whole.getEndTime().toSec() - whole.getBeginTime().toSec(), 2e9);
    tf2::BufferCore transforms(ros::Duration(span + 10.0));
    loadTransforms(input, transforms);

    rosbag::Bag output;
    // Written under a temporary name, renamed once complete: a failed run leaves no bag that looks whole.
    const std::string partial_output = options.output + ".partial";
    if (!options.output.empty()) output.open(partial_output, rosbag::bagmode::Write);

    ScanPipeline pipeline(params, options.settings);
    std::vector<double> microseconds;
    std::size_t skipped = 0, resets = 0, fallbacks = 0, moving_reports = 0, bad_transforms = 0, refused_priors = 0;
    std::size_t overruled_priors = 0;
    std::string first_bad_transform;
    std::int32_t obstacle_marker_ids = 0;  // in use by the last markers written
    const auto wall_start = std::chrono::steady_clock::now();
    rosbag::View view(input, rosbag::TopicQuery(options.scan_topic));
    for (const rosbag::MessageInstance& message : view) {
      if (options.limit >= 0 && static_cast<long>(microseconds.size()) >= options.limit) break;
      const sensor_msgs::LaserScan::ConstPtr scan = message.instantiate<sensor_msgs::LaserScan>();
      if (!scan) continue;
      const auto start = std::chrono::steady_clock::now();
      const bool processed = pipeline.process(*scan, transforms, true);
      const double elapsed =
          std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
      resets += pipeline.notes().time_went_backwards;
      if (pipeline.notes().body_mask_first)
        std::fprintf(stderr, "robot body learned at scan %zu (t=%.3f): %s\n", microseconds.size(), scan->header.stamp.toSec(),
                     pipeline.notes().body_masked.c_str());
      refused_priors += pipeline.notes().wheel_prior_refused;
      if (!pipeline.notes().bad_transform.empty() && bad_transforms++ == 0)
        first_bad_transform = pipeline.notes().bad_transform;
      if (!processed) {
        if (skipped++ == 0) {
          std::fprintf(stderr, "skipping scan at %.3f: %s\n", scan->header.stamp.toSec(),
                       pipeline.notes().skipped.c_str());
        }
        continue;
      }
      microseconds.push_back(elapsed);
      const DetectionResult& result = pipeline.result();
      fallbacks += isFallback(result.odometry.status);
      overruled_priors += result.odometry.prior_overruled;
      const std::size_t moving = result.visibleMovingObstacles();
      moving_reports += moving;

      if (options.per_scan) {
        const ScanFeatures& features = pipeline.features();
        std::size_t apparent = 0;
        for (const SignificantPoint& point : features.significant_points) apparent += point.apparent;
        std::printf("scan %5zu  t=%.3f  %4zu beams  %3zu segments  %4zu simplified points  "
                    "%3zu real + %3zu apparent significant points  %2zu moving  odometry %-10s %7.1f us\n",
                    microseconds.size() - 1, scan->header.stamp.toSec(), scan->ranges.size(),
                    features.objects.size(), features.polyline_beams.size(),
                    features.significant_points.size() - apparent, apparent, moving,
                    describe(result.odometry.status), elapsed);
      }
      if (!options.output.empty()) {
        const ros::Time& stamp = scan->header.stamp;
        const MovingObstacleArrayPtr obstacles = pipeline.makeObstacles(stamp);
        output.write("/moving_obstacles", message.getTime(), obstacles);
        output.write("/laser_odom", message.getTime(), pipeline.makeOdometry(stamp));
        if (options.scan_static) {
          output.write("/scan_static", message.getTime(), makeStaticScan(*scan, pipeline.movingBeams()));
        }
        if (options.markers) {
          std_msgs::Header header = scan->header;
          header.frame_id = pipeline.frames().sensor_frame;
          visualization_msgs::MarkerArrayPtr markers = makeScanMarkers(pipeline.features(), header, 0.0, pipeline.frames().sensor_upside_down);
          appendObstacleMarkers(*obstacles, header.frame_id, 0.0, *markers, obstacle_marker_ids);
          output.write("/markers", message.getTime(), markers);
        }
      }
    }
    const double wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    if (!options.output.empty()) {
      output.close();
      if (microseconds.empty()) {
        std::remove(partial_output.c_str());
      } else if (std::rename(partial_output.c_str(), options.output.c_str()) != 0) {
        std::fprintf(stderr, "process_bag: %s: %s\n", options.output.c_str(), std::strerror(errno));
        std::remove(partial_output.c_str());
        return 2;
      }
    }
    if (skipped > 0) std::fprintf(stderr, "%zu scans skipped\n", skipped);
    if (resets > 0) std::fprintf(stderr, "time went backwards %zu times: the pipeline started over\n", resets);
    if (bad_transforms > 0)
      std::fprintf(stderr, "%zu scans met a corrupt transform, treated as missing (first: %s)\n", bad_transforms,
                   first_bad_transform.c_str());
    if (refused_priors > 0)
      std::fprintf(stderr, "%zu wheel odometry motions faster than the robot can move were ignored\n", refused_priors);
    if (microseconds.empty()) {
      std::fprintf(stderr, "process_bag: %s: no scan processed on %s\n", options.input.c_str(), options.scan_topic.c_str());
      return 2;
    }
    std::fprintf(stderr, "odometry: %s (%s), %zu fallbacks, %zu wheel motions overruled; %zu MOVING reports\n",
                 pipeline.anchoredToWheelOdometry() ? "wheel odometry prior" : "constant-velocity prior",
                 options.settings.use_wheel_odometry ? "TF from the bag" : "wheel odometry disabled", fallbacks,
                 overruled_priors, moving_reports);
    if (pipeline.result().odometry.wheel_drift.known)
      std::fprintf(stderr, "wheel odometry drift: %s\n", describe(pipeline.result().odometry.wheel_drift).c_str());
    std::vector<double> sorted = microseconds;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    std::printf("%zu scans, %.0f scans/s, %.1f us/scan median\n", microseconds.size(),
                microseconds.size() / wall_seconds, sorted[sorted.size() / 2]);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "process_bag: %s: %s\n", options.input.c_str(), conciseErrorMessage(error.what()).c_str());
    if (!options.output.empty()) std::remove((options.output + ".partial").c_str());
    return 2;
  }
  return 0;
}
