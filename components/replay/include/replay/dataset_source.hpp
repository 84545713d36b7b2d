#pragma once
// Any dataset ddslam replays: a rosbag2 recording (directory, .mcap or .db3) or one of the
// datasets library's formats, read the one way for the replay and `ddslam run`.
#include <string>

#include "bag_dataset.hpp"
#include "datasets/dataset.hpp"

namespace ddslam::replay {

// How to read it: `format` is "auto" or a datasets format name (bags are detected by content).
struct DatasetRequest {
  std::string format = "auto";
  datasets::DatasetOptions options;
  rosbag::BagDatasetOptions bag;  // bag.skip_bad_messages follows options.skip_bad_lines
  // The dataset's odometry records (poses, velocities, wheel ticks, a bag's Odometry messages) are
  // left out, said in the notes: a run from scans alone on data that has odometry.
  bool withhold_odometry = false;
  // Likewise its IMU samples (a world's imu, a bag's Imu messages).
  bool withhold_imu = false;
};

// Whether a record is odometry (what withhold_odometry leaves out).
bool IsOdometry(const datasets::Record& record);
// Whether a record is an IMU sample (what withhold_imu leaves out).
bool IsImu(const datasets::Record& record);

// Throws datasets::DatasetError naming the file.
datasets::Dataset LoadDataset(const std::string& path, const DatasetRequest& request);

// "rosbag2" for bags, else the datasets format name.
std::string DatasetFormatName(const std::string& path, const std::string& format = "auto");

}  // namespace ddslam::replay
