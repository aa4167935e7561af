#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <string>

#include "laser_moving_obstacles/core/detector_params_file.h"

using namespace laser_moving_obstacles;

// config/default.yaml is what users read and launch files load: it must say what the code does.
TEST(DefaultParameters, ConfigFileMatchesTheCodesDefaults) {
  const std::string path = std::string(LMO_SOURCE_DIR) + "/config/default.yaml";
  DetectorParams from_file;
  const ParamsFileResult result = loadDetectorParamsFile(path, from_file);
  ASSERT_TRUE(result.error.empty()) << result.error;
  const std::set<std::string> node_settings = {"odom_frame", "base_frame", "use_wheel_odometry", "publish_tf",
                                               "tf_ownership_wait", "marker_lifetime"};
  for (const std::string& key : result.unknown_keys) {
    EXPECT_TRUE(node_settings.count(key)) << "config/default.yaml sets unknown parameter " << key;
  }

  std::map<std::string, double> file_values, code_values;
  auto collect = [](std::map<std::string, double>& into) {
    return [&into](const char* name, auto& field) { into[name] = static_cast<double>(field); };
  };
  forEachParameter(from_file, collect(file_values));
  DetectorParams defaults;
  forEachParameter(defaults, collect(code_values));
  ASSERT_EQ(file_values.size(), code_values.size());
  for (const auto& [name, code_value] : code_values) {
    // Angles are written in the file with 9 decimals: a rounder value changes the runs (a scan
    // near a segmentation threshold breaks up differently, and tracks follow).
    EXPECT_NEAR(file_values[name], code_value, 1e-9 * std::max(1.0, std::fabs(code_value))) << name;
  }
}

TEST(DefaultParameters, BrokenFilesAreReportedWithTheirPath) {
  DetectorParams params;
  const ParamsFileResult missing = loadDetectorParamsFile("/nonexistent/params.yaml", params);
  EXPECT_NE(missing.error.find("/nonexistent/params.yaml"), std::string::npos);
}
