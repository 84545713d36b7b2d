// Maps a CARMEN log with the installed ddslam cores (no DDS): tinySLAM over its scans and odometry.
//   carmen_map LOG.clf[.gz] OUT.tum
#include <cstdio>
#include <exception>
#include <variant>

#include "datasets/dataset.hpp"
#include "eval/trajectory.hpp"
#include "tinyslam/tiny_slam.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: carmen_map LOG.clf[.gz] OUT.tum\n");
    return 2;
  }
  try {
    const ddslam::datasets::Dataset log = ddslam::datasets::ReadDataset(argv[1], ddslam::datasets::Format::kCarmen);
    ddslam::tinyslam::TinySlam slam{ddslam::tinyslam::TinySlamConfig{}};
    ddslam::eval::Trajectory trajectory;
    ddslam::grid::Pose2 odometry;
    for (const ddslam::datasets::Record& record : log.records) {
      if (const auto* pose = std::get_if<ddslam::datasets::OdometryRecord>(&record)) odometry = pose->pose;
      if (const auto* scan = std::get_if<ddslam::datasets::LaserRecord>(&record)) {
        const auto update = slam.AddScan(*scan, odometry);
        if (update.accepted) trajectory.push_back({scan->stamp_s, update.pose});
      }
    }
    slam.Finish();
    ddslam::eval::WriteTum(argv[2], trajectory);
    std::printf("%zu poses; map %d x %d cells\n", trajectory.size(), slam.map()->width(), slam.map()->height());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "carmen_map: %s\n", e.what());
    return 1;
  }
}
