#pragma once
// What `ddslam run` is asked to do: a dataset through the replay graph with one backend.
#include <optional>
#include <string>
#include <vector>

#include "grid/geometry.hpp"

namespace ddslam::run {

// The run's inputs (the CLI's flags).
struct RunOptions {
  std::string dataset;  // absolute
  std::string backend = "tinyslam";
  std::string out_dir;  // absolute
  std::string vendor = "cyclonedds";
  std::optional<int> domain;  // from --set dds.domain_id (or the graph's domain_id); else chosen
  int robot = -1;             // -1: not given (1)
  std::vector<std::string> sets;
  bool verbose = false;
  bool skip_bad_lines = false;
  std::optional<grid::Pose2> laser_mount;  // CARMEN / CoreSLAM logs
  bool record = false;                     // DIR/run.mcap: every topic of the run
  bool withhold_odometry = false;          // --no-odometry: the data's odometry is not sent (scans alone)
  bool withhold_imu = false;               // --no-imu: the data's IMU samples are not sent (wheels alone)
  std::string scan_topic;                  // rosbag2 recordings: the topics to take (empty: by type)
  std::string odom_topic;
  std::string image_topic;
  // --sightings-to-merge (given by --robots to each robot's run): the replay waits for map_merge's
  // subscription to robot_sightings, so the merge hears every sighting of the other robots.
  bool sightings_to_merge = false;

  int robot_or_first() const { return robot < 0 ? 1 : robot; }
};

}  // namespace ddslam::run
