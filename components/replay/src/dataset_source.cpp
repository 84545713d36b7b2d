// Which reader a dataset takes (see dataset_source.hpp).
#include "replay/dataset_source.hpp"

#include <algorithm>

#include "rosbag/bag_reader.hpp"

namespace ddslam::replay {

namespace {

datasets::Dataset ReadAnyDataset(const std::string& path, const DatasetRequest& request) {
  if ((request.format == "auto" || request.format == "rosbag2") && rosbag::IsRosbag(path)) {
    if (request.options.robot != 1) throw datasets::DatasetError(path + ": a rosbag2 recording has one robot");
    rosbag::BagDatasetOptions bag = request.bag;
    bag.laser_mount = request.options.laser_mount;
    bag.skip_bad_messages = bag.skip_bad_messages || request.options.skip_bad_lines;
    return rosbag::ReadBagDataset(path, bag);
  }
  if (request.format == "rosbag2")
    throw datasets::DatasetError(path + ": not a rosbag2 bag (directory, .mcap or .db3) nor a ROS 1 .bag");
  const datasets::Format format =
      request.format != "auto" ? datasets::ParseFormat(request.format) : datasets::DetectFormat(path);
  return datasets::ReadDataset(path, format, request.options);
}

}  // namespace

bool IsOdometry(const datasets::Record& record) {
  if (const auto* forwarded = std::get_if<datasets::ForwardedRecord>(&record))
    return forwarded->kind == datasets::ForwardedRecord::Kind::kOdometry;
  return std::holds_alternative<datasets::OdometryRecord>(record) ||
         std::holds_alternative<datasets::WheelTicksRecord>(record);
}

bool IsImu(const datasets::Record& record) {
  if (const auto* forwarded = std::get_if<datasets::ForwardedRecord>(&record))
    return forwarded->kind == datasets::ForwardedRecord::Kind::kImu;
  return std::holds_alternative<datasets::ImuRecord>(record);
}

namespace {

// The records `leave_out` picks removed, and how many said in the notes as `what` withheld.
void Withhold(datasets::Dataset& data, bool (*leave_out)(const datasets::Record&), const std::string& what) {
  const size_t before = data.records.size();
  data.records.erase(std::remove_if(data.records.begin(), data.records.end(), leave_out), data.records.end());
  const std::string note = what + " withheld (" + std::to_string(before - data.records.size()) + " records)";
  data.notes = data.notes.empty() ? note : data.notes + "; " + note;
}

}  // namespace

datasets::Dataset LoadDataset(const std::string& path, const DatasetRequest& request) {
  datasets::Dataset data = ReadAnyDataset(path, request);
  if (request.withhold_odometry) Withhold(data, IsOdometry, "odometry");
  if (request.withhold_imu) Withhold(data, IsImu, "IMU");
  return data;
}

std::string DatasetFormatName(const std::string& path, const std::string& format) {
  if ((format == "auto" || format == "rosbag2") && rosbag::IsRosbag(path)) return "rosbag2";
  return datasets::FormatName(format != "auto" ? datasets::ParseFormat(format) : datasets::DetectFormat(path));
}

}  // namespace ddslam::replay
