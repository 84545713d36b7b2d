// A dataset summarised for a run (see dataset_summary.hpp).
#include "run/dataset_summary.hpp"

#include <fstream>

#include "datasets/carmen.hpp"
#include "datasets/dead_reckoning.hpp"
#include "replay/dataset_source.hpp"

namespace ddslam::run {

// The relations copied uncompressed into the output directory; returns the copy's path.
std::string CopyRelations(const std::string& found, const std::string& out_dir) {
  datasets::LineReader in(found);
  const std::string copy = out_dir + "/reference.relations";
  std::ofstream out(copy);
  for (std::string line; in.Next(line);) out << line << '\n';
  return copy;
}

DatasetSummary Summarise(const RunOptions& o, bool keep_scans) {
  DatasetSummary d;
  replay::DatasetRequest request;
  request.options.robot = o.robot_or_first();
  request.options.skip_bad_lines = o.skip_bad_lines;
  request.options.laser_mount = o.laser_mount;
  request.bag.scan_topic = o.scan_topic;
  request.bag.odom_topic = o.odom_topic;
  request.bag.image_topic = o.image_topic;
  request.withhold_odometry = o.withhold_odometry;
  request.withhold_imu = o.withhold_imu;
  d.format_name = replay::DatasetFormatName(o.dataset);
  const datasets::Dataset data = replay::LoadDataset(o.dataset, request);
  d.format = data.format;
  for (const auto& g : data.ground_truth) d.ground_truth.push_back({g.stamp_s, g.pose});
  for (const auto& g : datasets::DeadReckoning(data)) d.dead_reckoning.push_back({g.stamp_s, g.pose});
  if (keep_scans && data.ground_truth.empty()) d.scans = ReturnsOfScans(data);
  for (const auto& [id, p] : data.landmarks) d.landmarks[id] = p;
  d.notes = data.notes;
  d.synthetic_clock = data.synthetic_clock;
  d.reordered = data.stamp_order.moved() > 0;
  size_t scans = 0, odometry = 0, sightings = 0, imu = 0;
  for (const auto& r : data.records) {
    d.has_robot_sightings = d.has_robot_sightings || std::holds_alternative<datasets::RobotSightingRecord>(r);
    d.has_camera = d.has_camera || std::holds_alternative<datasets::CameraFrameRecord>(r);
    scans += std::holds_alternative<datasets::LaserRecord>(r) ? 1 : 0;
    odometry +=
        std::holds_alternative<datasets::OdometryRecord>(r) || std::holds_alternative<datasets::WheelTicksRecord>(r);
    // A camera frame becomes one /landmarks message (aruco sends one per frame, empty or not).
    sightings +=
        std::holds_alternative<datasets::LandmarkRecord>(r) || std::holds_alternative<datasets::CameraFrameRecord>(r);
    imu += replay::IsImu(r);
    if (const auto* f = std::get_if<datasets::ForwardedRecord>(&r)) {  // a recording's messages
      using Kind = datasets::ForwardedRecord::Kind;
      scans += f->kind == Kind::kScan;
      odometry += f->kind == Kind::kOdometry;
      const bool image = f->kind == Kind::kImage || f->kind == Kind::kCompressedImage;
      sightings += image;
      d.has_camera = d.has_camera || image;
    }
  }
  d.has_odometry = odometry > 0;
  d.has_imu = imu > 0;
  if (o.backend == "fastslam" && !d.has_odometry) {
    throw datasets::DatasetError(o.dataset + ": fastslam needs odometry, and " +
                                 (o.withhold_odometry ? "--no-odometry withholds it" : "the data has none") +
                                 " (tinyslam maps from scans alone)");
  }
  if (o.backend == "fastslam") {
    d.grid_for_fastslam = scans > 0 && sightings > 0;
    d.events = odometry + sightings + (d.grid_for_fastslam ? scans : 0);
    d.event_name = d.grid_for_fastslam ? "odometry, sighting and scan messages" : "odometry + sighting messages";
  } else {
    d.events = scans;
  }
  if (d.events == 0 || data.records.empty()) {
    throw datasets::DatasetError(o.dataset + ": nothing for " + o.backend + " in it (" + std::to_string(scans) +
                                 " scans, " + std::to_string(sightings) + " sighting sets)");
  }
  d.first_s = datasets::StampOf(data.records.front());
  d.last_s = datasets::StampOf(data.records.back());
  return d;
}

}  // namespace ddslam::run
