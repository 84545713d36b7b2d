// The replay graph's settings for one run (see graph_overrides.hpp).
#include "run/graph_overrides.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace ddslam::run {

int ChooseDomain(const RunOptions& o, const char* domain_env, int pid) {
  if (o.domain) return *o.domain;
  return domain_env != nullptr ? std::atoi(domain_env) : 101 + pid % 120;
}

std::string SetValue(const std::vector<std::string>& sets, const std::string& key) {
  std::string value;
  const auto trim = [](std::string text) {
    const auto first = text.find_first_not_of(" \t'\""), last = text.find_last_not_of(" \t'\"");
    return first == std::string::npos ? std::string() : text.substr(first, last - first + 1);
  };
  for (const std::string& set : sets) {
    const auto equals = set.find('=');
    if (equals != std::string::npos && trim(set.substr(0, equals)) == key) value = trim(set.substr(equals + 1));
  }
  return value;
}

std::vector<std::string> GraphOverrides(const RunOptions& o, const DatasetSummary& dataset, int domain) {
  const bool tinyslam = o.backend == "tinyslam";
  std::vector<std::string> overrides{"dataset=" + o.dataset,    "slam.backend=" + o.backend,
                                     "replay.rate=lossless",    "replay.robot=" + std::to_string(o.robot_or_first()),
                                     "vendor=" + o.vendor,      "domain_id=" + std::to_string(domain),
                                     "dds.discovery=localhost", "map_server.save_on_shutdown=false"};
  for (const char* topic :
       {"scan_raw", "points", "odom_raw", "joint_states", "scan", "odom", "landmarks", "pose", "slam/status",
        "camera/image_raw", "camera/image_raw/compressed", "camera/camera_info", "imu"}) {
    overrides.push_back(std::string("dds.topic_qos.") + topic + "=lossless");
  }
  // No camera frames: no aruco process (bringup/replay.yaml's `if: $(camera)`), which the README's
  // first command does not build.
  if (!dataset.has_camera) overrides.push_back("camera=false");
  if (dataset.grid_for_fastslam) overrides.push_back("fastslam.grid.enabled=true");
  // On a synthetic clock a robot moving 1 m between scans 0.1 s apart looks like an odometry
  // restart to the backends' speed check, which then drops the odometry and the scans waiting for it.
  // Sorted by stamp, a pose logged late stands among later ones: a jump the speed check would take
  // for a restarted source (and act on as the two topics' messages happen to interleave), where a log
  // at rest has no source to restart.
  if (dataset.synthetic_clock || dataset.reordered) {
    overrides.push_back(tinyslam ? "tinyslam.odom_max_speed_mps=0" : "fastslam.odom_max_speed_mps=0");
  }
  // The replay waits for the subscribers of what the backend takes (tinyslam never reads /landmarks),
  // the laser mount included; with lidar_ingest slicing a 3D lidar's clouds, /points for /scan_raw.
  const std::string laser_topic = SetValue(o.sets, "lidar_ingest.source") == "cloud" ? "points" : "scan_raw";
  // An IMU in the data gives the heading: the odometry process fuses its gyro with the wheels, or with
  // no odometry tinyslam turns its constant-velocity prediction by it. Whoever reads it is waited for.
  const bool imu_read =
      dataset.has_imu && (dataset.has_odometry ? SetValue(o.sets, "odometry.imu.use") != "off" : tinyslam);
  if (imu_read) overrides.push_back(dataset.has_odometry ? "odometry.imu.use=rate" : "tinyslam.motion.source=imu");
  // Lossless, an odometry sample waits for the IMU's samples up to its stamp however late they come
  // (at a replay's speed 0.25 s of wall time is many seconds of data); only an IMU that ended early
  // leaves the last ones waiting this long.
  if (imu_read && dataset.has_odometry) overrides.push_back("odometry.imu.max_wait_s=2");
  // ... and the IMU, which can run far ahead of the odometry, is kept until the odometry has used it.
  if (imu_read) {
    overrides.push_back(dataset.has_odometry ? "odometry.imu.history_s=1000000"
                                             : "tinyslam.motion.imu.history_s=1000000");
  }
  // Relative names: a graph in a namespace (dds.namespace) resolves them in it.
  const std::string extra_waits = std::string(imu_read ? ",imu" : "") +
                                  (o.sightings_to_merge && dataset.has_robot_sightings ? ",robot_sightings" : "");
  overrides.push_back(tinyslam ? "replay.wait_for=" + laser_topic + ",odom_raw,joint_states,tf_static" + extra_waits
                               : "replay.wait_for=" + laser_topic +
                                     ",odom_raw,joint_states,landmarks,tf_static,"
                                     "camera/image_raw,camera/image_raw/compressed,camera/camera_info" +
                                     extra_waits);
  if (o.skip_bad_lines) overrides.push_back("replay.bad_lines=skip");
  if (o.withhold_odometry) overrides.push_back("replay.withhold_odometry=true");
  if (o.withhold_imu) overrides.push_back("replay.withhold_imu=true");
  // No odometry in the data (or withheld) nor an IMU: tinyslam predicts each scan from its own last poses.
  if (tinyslam && !dataset.has_odometry && !imu_read) overrides.push_back("tinyslam.motion.source=scans");
  if (o.laser_mount) {
    char mount[96];
    std::snprintf(mount, sizeof mount, "replay.laser_mount=%.9g,%.9g,%.9g", o.laser_mount->x_m, o.laser_mount->y_m,
                  o.laser_mount->yaw_rad);
    overrides.push_back(mount);
  }
  if (!o.scan_topic.empty()) overrides.push_back("replay.scan_topic=" + o.scan_topic);
  if (!o.odom_topic.empty()) overrides.push_back("replay.odom_topic=" + o.odom_topic);
  if (!o.image_topic.empty()) overrides.push_back("replay.image_topic=" + o.image_topic);
  // Recording: the replay also waits for the recorder on each input topic, so nothing is sent before it listens.
  if (o.record) overrides.push_back("replay.wait_subscribers=2");
  overrides.push_back(tinyslam ? "tinyslam.process_every_scan=true" : "fastslam.process_every_message=true");
  overrides.insert(overrides.end(), o.sets.begin(), o.sets.end());
  return overrides;
}

}  // namespace ddslam::run
