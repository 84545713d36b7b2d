#pragma once
// What one replay does: the dataset, its pacing (a rate, or lossless back-pressure), the part of it,
// whose subscribers it waits for, and how to read it. Declared once (ReplayKeys) under `replay:`,
// for the replay process, `ddslam replay`'s flags and the replay graph alike.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "grid/geometry.hpp"
#include "keys/key_set.hpp"

namespace ddslam::replay {

// The replay's settings (units in the names).
struct ReplayConfig {
  std::string dataset;    // a log, an MRCLAM directory, a world, a bag, an image folder or a video
  double rate = 1.0;      // 1: real time, paced by the stamps
  bool lossless = false;  // as fast as the slowest lossless subscriber takes (rate ignored)
  double start_s = 0;     // skip this much of the data's time
  double duration_s = 0;  // then send this much (0: to the end)
  // Paced replays on one clock (`ddslam run --robots` at a rate): the data's stamp clock_origin_s
  // goes out at the wall-clock time clock_start_unix_s (Unix seconds), each record at clock_start +
  // (stamp - clock_origin) / rate, so replays started apart send in one stamp order; a replay
  // starting late sends what is due at once. 0: each replay paces from its own start.
  double clock_start_unix_s = 0;
  double clock_origin_s = 0;
  bool quiet = false;  // no progress line
  bool skip_bad_lines = false;
  int64_t wait_subscribers = -1;  // per waited-for topic (-1: 1 when lossless, else 0)
  double wait_s = 30;
  std::string format = "auto";
  int robot = 1;                           // MRCLAM: which robot
  bool file_order = false;                 // CARMEN / CoreSLAM: as logged, not in stamp order
  std::string wait_for = "all";            // "all" or "/a,/b": whose subscribers are waited for
  double synthetic_scan_period_s = 0.1;    // CARMEN logs with degenerate stamps
  std::optional<grid::Pose2> laser_mount;  // CARMEN / CoreSLAM: in place of the format's
  std::string calibration;                 // image folders and videos: their camera_info
  bool compressed = false;                 // ... jpeg on /camera/image_raw/compressed
  double image_rate_hz = 10;               // ... folders without a stamps file
  std::string stamps_file;
  std::string scan_topic, odom_topic, image_topic;  // rosbag2: the topics to take ("": by type)
  bool withhold_imu = false;                        // the dataset's IMU samples are not sent
  bool withhold_odometry = false;                   // the dataset's odometry is not sent (scans alone)

  // The topics named by wait_for ({} for "all").
  std::vector<std::string> WaitForTopics() const;
  // Subscribers each waited-for topic needs before the first sample.
  // A paced replay (not lossless): whether it is on the shared clock, and when the record stamped
  // `stamp_s` goes out: on the shared clock, in Unix seconds (clock_start + (stamp - clock_origin) /
  // rate); else in seconds after the replay's start, whose first record is stamped `first_s`.
  bool OnSharedClock() const { return clock_start_unix_s > 0; }
  double PacedSendTime_s(double stamp_s, double first_s) const {
    return OnSharedClock() ? clock_start_unix_s + (stamp_s - clock_origin_s) / rate : (stamp_s - first_s) / rate;
  }
  size_t SubscribersWanted() const {
    return static_cast<size_t>(wait_subscribers >= 0 ? wait_subscribers : (lossless ? 1 : 0));
  }
};

const keys::KeySet<ReplayConfig>& ReplayKeys();
// The keys with their defaults, for `ddslam config list` and the docs.
keys::ComponentKeys DeclaredKeys();

}  // namespace ddslam::replay
