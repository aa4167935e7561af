// rawlog_dump: writes the 2D laser scans and odometry increments of an MRPT rawlog as a line-based
// text stream that the Python package reads (laser_moving_obstacles.datasets.rawlog).
//
//   rawlog_dump INPUT.rawlog
//
// Stream, one record per line, fields separated by spaces:
//   RAWLOG_DUMP 1
//   SCAN <entry> <stamp s> <label> <x> <y> <z> <yaw> <pitch> <roll> <aperture rad>
//        <max_range m> <n> <range_0> ... <range_n-1> <validity: n characters 0/1>
//   ODOM <entry> <stamp s or nan> <dx> <dy> <dphi>      (mean of the pose change, robot frame)
//   OTHER <entry> <class name>                          (an object that carries neither)
//   ERROR <entry> <message>                             (unreadable entry: the stream stops here)
//   END <entries read>
// <entry> counts the serialized objects of the file from 0. Beams are written right to left
// (counter-clockwise), whatever the order of the file. Exit status: 0 on a clean end, 2 when the
// file cannot be opened, 3 after an ERROR line; killed by a signal (MRPT crashing on a corrupt
// entry), the lines written before stand. Memory beyond what the program has loaded is limited
// to kMemoryBase plus kMemoryPerFileByte per byte of the file: a corrupt length that announces
// gigabytes ends the stream with an ERROR line (std::bad_alloc) instead of exhausting the machine.

#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt/core/Clock.h>

#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <exception>
#include <string>

#include "laser_moving_obstacles/core/error_message.h"

namespace {

constexpr rlim_t kMemoryBase = 256ul << 20;  // bytes: decoding buffers, MRPT's object registry
constexpr rlim_t kMemoryPerFileByte = 64;    // a compressed rawlog holds at most this much per byte

/// Caps the address space at what is mapped now plus the budget for a file of `file_bytes`.
void limitMemory(off_t file_bytes) {
  std::ifstream statm("/proc/self/statm");
  rlim_t mapped_pages = 0;
  if (!(statm >> mapped_pages)) return;
  const rlim_t limit = mapped_pages * static_cast<rlim_t>(sysconf(_SC_PAGESIZE)) + kMemoryBase +
                       kMemoryPerFileByte * static_cast<rlim_t>(std::max<off_t>(file_bytes, 0));
  rlimit current{};
  if (getrlimit(RLIMIT_AS, &current) != 0 || current.rlim_cur <= limit) return;
  const rlimit capped{limit, current.rlim_max};
  setrlimit(RLIMIT_AS, &capped);
}

std::string withoutSpaces(std::string text) {
  for (char& c : text) {
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') c = '_';
  }
  return text.empty() ? std::string("unnamed") : text;
}

void printStamp(mrpt::Clock::time_point stamp) {
  if (stamp == mrpt::Clock::time_point()) {  // INVALID_TIMESTAMP, spelled the same in 2.5 and 2.14
    std::printf(" nan");
  } else {
    std::printf(" %.9f", mrpt::Clock::toDouble(stamp));
  }
}

void writeScan(std::size_t entry, const mrpt::obs::CObservation2DRangeScan& scan) {
  const std::size_t n = scan.getScanSize();
  const mrpt::poses::CPose3D& pose = scan.sensorPose;
  std::printf("SCAN %zu", entry);
  printStamp(scan.timestamp);
  std::printf(" %s %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g %zu",
              withoutSpaces(scan.sensorLabel).c_str(), pose.x(), pose.y(), pose.z(), pose.yaw(),
              pose.pitch(), pose.roll(), static_cast<double>(scan.aperture),
              static_cast<double>(scan.maxRange), n);
  std::string validity(n, '0');
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = scan.rightToLeft ? k : n - 1 - k;
    std::printf(" %.9g", static_cast<double>(scan.getScanRange(i)));
    validity[k] = scan.getScanRangeValidity(i) ? '1' : '0';
  }
  std::printf(" %s\n", n > 0 ? validity.c_str() : "-");
}

void writeOdometry(std::size_t entry, const mrpt::obs::CActionRobotMovement2D& movement) {
  if (!movement.poseChange) return;
  const mrpt::poses::CPose2D change = movement.poseChange->getMeanVal();
  std::printf("ODOM %zu", entry);
  printStamp(movement.timestamp);
  std::printf(" %.9g %.9g %.9g\n", change.x(), change.y(), change.phi());
}

void writeObject(std::size_t entry, const mrpt::serialization::CSerializable::Ptr& object) {
  using namespace mrpt::obs;
  if (auto frame = std::dynamic_pointer_cast<CSensoryFrame>(object)) {
    for (const auto& observation : *frame) {
      if (auto scan = std::dynamic_pointer_cast<CObservation2DRangeScan>(observation)) {
        writeScan(entry, *scan);
      }
    }
  } else if (auto actions = std::dynamic_pointer_cast<CActionCollection>(object)) {
    for (std::size_t i = 0; i < actions->size(); ++i) {
      if (auto movement = std::dynamic_pointer_cast<CActionRobotMovement2D>(actions->get(i))) {
        writeOdometry(entry, *movement);
      }
    }
  } else if (auto scan = std::dynamic_pointer_cast<CObservation2DRangeScan>(object)) {
    writeScan(entry, *scan);
  } else if (auto movement = std::dynamic_pointer_cast<CActionRobotMovement2D>(object)) {
    writeOdometry(entry, *movement);
  } else {
    std::printf("OTHER %zu %s\n", entry, object ? object->GetRuntimeClass()->className : "null");
  }
}


}  // namespace

int main(int argc, char** argv) {
  const std::string argument = argc == 2 ? argv[1] : "";
  if (argument == "-h" || argument == "--help") {
    std::printf("usage: rawlog_dump INPUT.rawlog\n"
                "Writes the 2D laser scans and odometry of an MRPT rawlog (plain or gzip) as text lines.\n");
    return 0;
  }
  if (argc != 2) {
    std::fprintf(stderr, "usage: rawlog_dump INPUT.rawlog\n");
    return 2;
  }
  mrpt::io::CFileGZInputStream file;
  bool opened = false;
  try {  // MRPT throws, not returns false, for a file it cannot read the size of
    opened = file.open(argv[1]);
  } catch (const std::exception&) {
    opened = false;
  }
  if (!opened) {
    std::fprintf(stderr, "rawlog_dump: %s: cannot open: %s\n", argv[1], std::strerror(errno ? errno : ENOENT));
    return 2;
  }
  struct stat file_status{};
  if (stat(argv[1], &file_status) == 0) limitMemory(file_status.st_size);
  auto archive = mrpt::serialization::archiveFrom(file);
  // Line by line: when MRPT's deserializer crashes on a corrupt entry, the lines before are out.
  std::setvbuf(stdout, nullptr, _IOLBF, 1 << 16);
  std::printf("RAWLOG_DUMP 1\n");
  std::size_t entry = 0;
  for (;; ++entry) {
    mrpt::serialization::CSerializable::Ptr object;
    try {
      archive >> object;
    } catch (const mrpt::serialization::CExceptionEOF&) {
      break;
    } catch (const std::exception& error) {
      // A truncated last object reads as a plain error in some MRPT versions: report it as such.
      std::printf("ERROR %zu %s\n", entry, laser_moving_obstacles::conciseErrorMessage(error.what()).c_str());
      std::fflush(stdout);
      return 3;
    }
    writeObject(entry, object);
  }
  std::printf("END %zu\n", entry);
  return 0;
}
