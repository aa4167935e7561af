// Runs the whole per-scan pipeline (perception and detection, ICP included) over a long stream of
// simulated 40 Hz UTM-30LX scans of an office with people, and prints the resident memory as it
// goes, to show it stays flat.
//
//   memory_soak [--scans N]      (default 100000; about 3 minutes)
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "laser_moving_obstacles/core/motion_detector.h"
#include "laser_moving_obstacles/core/scan_perception.h"
#include "synthetic_room.h"

using namespace laser_moving_obstacles;

namespace {

/// kB of resident memory of this process.
long residentKilobytes() {
  std::ifstream statm("/proc/self/statm");
  long pages_total = 0, pages_resident = 0;
  statm >> pages_total >> pages_resident;
  return pages_resident * (sysconf(_SC_PAGESIZE) / 1024);
}

}  // namespace

int main(int argc, char** argv) {
  long scans = 100000;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--scans") == 0 && i + 1 < argc) {
      scans = std::strtol(argv[++i], nullptr, 10);
    } else {
      std::fprintf(stderr, "usage: %s [--scans N]\n", argv[0]);
      return 2;
    }
  }
  const ScanGeometry geometry = testing_support::SyntheticScanner().geometry;
  ScanPerception perception;
  MotionDetector detector;
  const long report_every = std::max(1L, scans / 10);
  long baseline = 0;
  std::size_t objects = 0;
  for (long scan = 0; scan < scans; ++scan) {
    const double stamp = scan / 40.0;
    const std::vector<float> ranges = testing_support::officeScan(stamp, 0.01, static_cast<unsigned>(scan + 1));
    const ScanFeatures& features = perception.process(ScanView(ranges, geometry));
    objects += detector.process(features, stamp).objects.size();
    if ((scan + 1) % report_every == 0) {
      const long resident = residentKilobytes();
      if (baseline == 0) baseline = resident;
      std::printf("%8ld scans  %7ld kB resident  (%+ld kB since scan %ld)\n", scan + 1, resident,
                  resident - baseline, report_every);
      std::fflush(stdout);
    }
  }
  std::printf("%.1f tracked objects per scan\n", static_cast<double>(objects) / std::max(1L, scans));
  return 0;
}
