// Runs the detector's pipeline (the same ScanPipeline as the nodelet) over the scans of a bag as
// fast as the CPU allows, with the bag's TF for the sensor mounting and the wheel odometry.
//
//   process_bag --input IN.bag [--output OUT.bag] [--scan-topic T]... [--all-scan-topics]
//               [--params P.yaml] [--scan-static] [--markers] [--per-scan] [--limit N]
//
// Writes `moving_obstacles` and `laser_odom` (and `scan_static`, `markers` when asked) stamped
// like the input scans, and ends by printing "N scans, X scans/s, Y us/scan median". With several
// scan topics, each has a pipeline of its own and its outputs under its name
// (`/front_scan/moving_obstacles`), and the summary line starts with the topic.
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
#include <memory>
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
  std::string input, output, params;
  std::vector<std::string> scan_topics;  // empty: the bag's first LaserScan topic
  bool all_scan_topics = false;
  PipelineSettings settings;
  bool scan_static = false, markers = false, per_scan = false;
  long limit = -1;
  bool help = false;
};

void usage(const char* program, std::FILE* stream) {
  std::fprintf(stream,
               "usage: %s --input IN.bag [--output OUT.bag] [--scan-topic TOPIC]... [--all-scan-topics]\n"
               "          [--params P.yaml] [--odom-frame F] [--base-frame F] [--no-wheel-odometry]\n"
               "          [--scan-static] [--markers] [--per-scan] [--limit N]\n"
               "  --scan-topic  LaserScan topic to read, repeatable (default: the bag's first LaserScan topic)\n"
               "  --all-scan-topics  every LaserScan topic of the bag, each through its own pipeline;\n"
               "                with several topics the outputs are under each topic's name\n"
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
    else if (arg == "--scan-topic") {
      ok = value(number);
      options.scan_topics.push_back(number);
    } else if (arg == "--all-scan-topics") options.all_scan_topics = true;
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

/// The bag's LaserScan topics, in the order of their first connection.
std::vector<std::string> laserScanTopics(const rosbag::Bag& bag) {
  std::vector<std::string> topics;
  rosbag::View view(bag);
  for (const rosbag::ConnectionInfo* connection : view.getConnections()) {
    if (connection->datatype == "sensor_msgs/LaserScan" &&
        std::find(topics.begin(), topics.end(), connection->topic) == topics.end()) {
      topics.push_back(connection->topic);
    }
  }
  return topics;
}

/// The topics to read: as asked, or the first; says which were taken and which others the bag has.
std::vector<std::string> chooseScanTopics(const Options& options, const std::vector<std::string>& in_bag) {
  std::vector<std::string> chosen = options.all_scan_topics ? in_bag : options.scan_topics;
  if (chosen.empty() && !in_bag.empty()) chosen.push_back(in_bag.front());
  std::string others;
  for (const std::string& topic : in_bag) {
    if (std::find(chosen.begin(), chosen.end(), topic) == chosen.end()) others += (others.empty() ? "" : ", ") + topic;
  }
  std::string taken;
  for (const std::string& topic : chosen) taken += (taken.empty() ? "" : ", ") + topic;
  if (!others.empty()) {
    std::fprintf(stderr, "process_bag: reading %s; the bag also has %s (--scan-topic T to choose, "
                 "--all-scan-topics for every one)\n", taken.c_str(), others.c_str());
  }
  return chosen;
}

/// Reads the parameter file, if any, into `params`; false after saying what is wrong in one line.
/// Unknown keys are warned about only in a file that is otherwise good.
bool loadParams(const Options& options, DetectorParams& params) {
  ParamsFileResult file;
  if (!options.params.empty()) file = loadDetectorParamsFile(options.params, params);
  if (!file.error.empty()) {
    std::fprintf(stderr, "process_bag: %s\n", file.error.c_str());
    return false;
  }
  const std::string problem = describeDetectorParamsProblem(params);
  if (!problem.empty()) {
    std::fprintf(stderr, "process_bag: %s%sinvalid parameter %s\n", options.params.c_str(),
                 options.params.empty() ? "" : ": ", problem.c_str());
    return false;
  }
  for (const std::string& key : file.unknown_keys) {
    if (!nodeSettingNames().count(key)) std::fprintf(stderr, "process_bag: %s: unknown parameter %s ignored\n",
                                                      options.params.c_str(), key.c_str());
  }
  return true;
}

/// One scan topic's pipeline, the outputs' topic prefix, and what it met.
struct TopicRun {
  TopicRun(const std::string& scan_topic, const std::string& prefix, const DetectorParams& params,
           const PipelineSettings& settings)
      : topic(scan_topic), output_prefix(prefix), pipeline(params, settings) {}

  std::string topic, output_prefix;
  ScanPipeline pipeline;
  std::vector<double> microseconds;
  std::size_t skipped = 0, resets = 0, fallbacks = 0, moving_reports = 0, bad_transforms = 0, refused_priors = 0;
  std::size_t overruled_priors = 0;
  std::string first_bad_transform;
  std::int32_t obstacle_marker_ids = 0;  // in use by the last markers written
};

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

void printScanLine(const TopicRun& run, const sensor_msgs::LaserScan& scan, std::size_t moving, double elapsed) {
  const ScanFeatures& features = run.pipeline.features();
  std::size_t apparent = 0;
  for (const SignificantPoint& point : features.significant_points) apparent += point.apparent;
  std::printf("scan %5zu  t=%.3f  %4zu beams  %3zu segments  %4zu simplified points  "
              "%3zu real + %3zu apparent significant points  %2zu moving  odometry %-10s %7.1f us\n",
              run.microseconds.size() - 1, scan.header.stamp.toSec(), scan.ranges.size(), features.objects.size(),
              features.polyline_beams.size(), features.significant_points.size() - apparent, apparent, moving,
              describe(run.pipeline.result().odometry.status), elapsed);
}

void writeOutputs(TopicRun& run, const rosbag::MessageInstance& message, const sensor_msgs::LaserScan& scan,
                  const Options& options, rosbag::Bag& output) {
  const ros::Time& stamp = scan.header.stamp;
  const std::string& prefix = run.output_prefix;
  const MovingObstacleArrayPtr obstacles = run.pipeline.makeObstacles(stamp);
  output.write(prefix + "/moving_obstacles", message.getTime(), obstacles);
  output.write(prefix + "/laser_odom", message.getTime(), run.pipeline.makeOdometry(stamp));
  if (options.scan_static) {
    output.write(prefix + "/scan_static", message.getTime(), makeStaticScan(scan, run.pipeline.movingBeams()));
  }
  if (options.markers) {
    std_msgs::Header header = scan.header;
    header.frame_id = run.pipeline.frames().sensor_frame;
    visualization_msgs::MarkerArrayPtr markers =
        makeScanMarkers(run.pipeline.features(), header, 0.0, run.pipeline.frames().sensor_upside_down);
    appendObstacleMarkers(*obstacles, header.frame_id, 0.0, *markers, run.obstacle_marker_ids);
    output.write(prefix + "/markers", message.getTime(), markers);
  }
}

/// One scan through its topic's pipeline: counted, printed when asked, its outputs written.
void processScan(TopicRun& run, const rosbag::MessageInstance& message, const sensor_msgs::LaserScan& scan,
                 const tf2::BufferCore& transforms, const Options& options, rosbag::Bag& output) {
  const auto start = std::chrono::steady_clock::now();
  const bool processed = run.pipeline.process(scan, transforms, true);
  const double elapsed = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
  const PipelineNotes& notes = run.pipeline.notes();
  run.resets += notes.time_went_backwards;
  if (notes.body_mask_first)
    std::fprintf(stderr, "robot body learned at scan %zu (t=%.3f): %s\n", run.microseconds.size(),
                 scan.header.stamp.toSec(), notes.body_masked.c_str());
  run.refused_priors += notes.wheel_prior_refused;
  if (!notes.bad_transform.empty() && run.bad_transforms++ == 0) run.first_bad_transform = notes.bad_transform;
  if (!processed) {
    if (run.skipped++ == 0) std::fprintf(stderr, "skipping scan at %.3f: %s\n", scan.header.stamp.toSec(), notes.skipped.c_str());
    return;
  }
  run.microseconds.push_back(elapsed);
  const DetectionResult& result = run.pipeline.result();
  run.fallbacks += isFallback(result.odometry.status);
  run.overruled_priors += result.odometry.prior_overruled;
  const std::size_t moving = result.visibleMovingObstacles();
  run.moving_reports += moving;
  if (options.per_scan) printScanLine(run, scan, moving, elapsed);
  if (!options.output.empty()) writeOutputs(run, message, scan, options, output);
}

/// What a topic's run met, on stderr, and its summary line on stdout ("TOPIC: " first when
/// several topics were read). False when it processed no scan.
bool printSummary(const TopicRun& run, const Options& options, double wall_seconds, bool several) {
  const std::string lead = several ? run.topic + ": " : std::string();
  if (run.skipped > 0) std::fprintf(stderr, "%s%zu scans skipped\n", lead.c_str(), run.skipped);
  if (run.resets > 0)
    std::fprintf(stderr, "%stime went backwards %zu times: the pipeline started over\n", lead.c_str(), run.resets);
  if (run.bad_transforms > 0)
    std::fprintf(stderr, "%s%zu scans met a corrupt transform, treated as missing (first: %s)\n", lead.c_str(),
                 run.bad_transforms, run.first_bad_transform.c_str());
  if (run.refused_priors > 0)
    std::fprintf(stderr, "%s%zu wheel odometry motions faster than the robot can move were ignored\n", lead.c_str(),
                 run.refused_priors);
  if (run.microseconds.empty()) {
    std::fprintf(stderr, "process_bag: %s: no scan processed on %s\n", options.input.c_str(), run.topic.c_str());
    return false;
  }
  std::fprintf(stderr, "%sodometry: %s (%s), %zu fallbacks, %zu wheel motions overruled; %zu MOVING reports\n",
               lead.c_str(), run.pipeline.anchoredToWheelOdometry() ? "wheel odometry prior" : "constant-velocity prior",
               options.settings.use_wheel_odometry ? "TF from the bag" : "wheel odometry disabled", run.fallbacks,
               run.overruled_priors, run.moving_reports);
  if (run.pipeline.result().odometry.wheel_drift.known)
    std::fprintf(stderr, "%swheel odometry drift: %s\n", lead.c_str(),
                 describe(run.pipeline.result().odometry.wheel_drift).c_str());
  std::vector<double> sorted = run.microseconds;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  std::printf("%s%zu scans, %.0f scans/s, %.1f us/scan median\n", lead.c_str(), run.microseconds.size(),
              run.microseconds.size() / wall_seconds, sorted[sorted.size() / 2]);
  return true;
}

/// Every scan of the chosen topics, in the bag's order, through its topic's pipeline. Returns the
/// exit status.
int processBag(const Options& options, const DetectorParams& params, rosbag::Bag& input,
               const std::vector<std::string>& topics) {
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

  std::vector<std::unique_ptr<TopicRun>> runs;
  for (const std::string& topic : topics)
    runs.push_back(std::make_unique<TopicRun>(topic, topics.size() > 1 ? topic : "", params, options.settings));
  const auto wall_start = std::chrono::steady_clock::now();
  rosbag::View view(input, rosbag::TopicQuery(topics));
  for (const rosbag::MessageInstance& message : view) {
    const auto run = std::find_if(runs.begin(), runs.end(), [&](const auto& r) { return r->topic == message.getTopic(); });
    const sensor_msgs::LaserScan::ConstPtr scan = message.instantiate<sensor_msgs::LaserScan>();
    if (run == runs.end() || !scan) continue;
    const auto reached_limit = [&](const auto& r) {
      return options.limit >= 0 && static_cast<long>(r->microseconds.size()) >= options.limit;
    };
    if (std::all_of(runs.begin(), runs.end(), reached_limit)) break;
    if (!reached_limit(*run)) processScan(**run, message, *scan, transforms, options, output);
  }
  const double wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  bool every_topic_processed = true;
  for (const auto& run : runs) every_topic_processed &= !run->microseconds.empty();
  if (!options.output.empty()) {
    output.close();
    if (!every_topic_processed) {
      std::remove(partial_output.c_str());
    } else if (std::rename(partial_output.c_str(), options.output.c_str()) != 0) {
      std::fprintf(stderr, "process_bag: %s: %s\n", options.output.c_str(), std::strerror(errno));
      std::remove(partial_output.c_str());
      return 2;
    }
  }
  for (const auto& run : runs) every_topic_processed &= printSummary(*run, options, wall_seconds, runs.size() > 1);
  return every_topic_processed ? 0 : 2;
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
    if (!loadParams(options, params)) return 2;
    rosbag::Bag input;
    try {
      input.open(options.input, rosbag::bagmode::Read);
    } catch (const std::exception& error) {
      std::fprintf(stderr, "process_bag: %s: not a readable bag: %s\n", options.input.c_str(),
                   conciseErrorMessage(error.what()).c_str());
      return 2;
    }
    const std::vector<std::string> topics = chooseScanTopics(options, laserScanTopics(input));
    if (topics.empty()) {
      std::fprintf(stderr, "process_bag: %s: holds no sensor_msgs/LaserScan topic\n", options.input.c_str());
      return 2;
    }
    return processBag(options, params, input, topics);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "process_bag: %s: %s\n", options.input.c_str(), conciseErrorMessage(error.what()).c_str());
    if (!options.output.empty()) std::remove((options.output + ".partial").c_str());
    return 2;
  }
}
