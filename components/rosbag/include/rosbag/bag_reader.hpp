#pragma once
// rosbag2 recordings (and ROS 1 bag files, ros1_bag.hpp) behind one reader: a bag directory (metadata.yaml and its
// .mcap or .db3 files, read in the order metadata.yaml lists them) or a single .mcap or .db3 file. Messages come in
// file order with their topic, ROS 2 type and CDR bytes as recorded.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rosbag/mcap_reader.hpp"

namespace ddslam::rosbag {

// What a recorder offered for a topic (the parts a replay must honour).
struct RecordedQos {
  bool reliable = true;
  bool transient_local = false;  // latched (e.g. /tf_static, /map)
};

// One recorded topic.
struct BagTopic {
  std::string name;
  std::string type;                  // ROS 2 spelling, e.g. sensor_msgs/msg/LaserScan
  std::string serialization_format;  // "cdr"
  std::string offered_qos_profiles;  // YAML as recorded (may be empty)
  RecordedQos qos;
};

// One recorded message.
struct BagMessage {
  const BagTopic* topic = nullptr;
  int64_t log_time_ns = 0;  // when the recorder received it
  std::vector<uint8_t> cdr;
};

class BagReader {
 public:
  virtual ~BagReader() = default;
  // The next message, or nullopt at the end; throws BagError naming the file and offset or row.
  virtual std::optional<BagMessage> Next() = 0;
  // Every topic seen so far (all of them for sqlite3 and for MCAP files with a summary once read).
  virtual std::vector<const BagTopic*> Topics() const = 0;
  // What the reader noticed without failing (a truncated file read up to its last whole record).
  virtual std::string Notes() const = 0;
};

// Options of OpenBag.
struct BagOptions {
  bool allow_truncated = false;  // read a cut-off MCAP up to its last whole record
};

// Opens a bag directory or file; throws BagError (a missing metadata.yaml key names the key).
std::unique_ptr<BagReader> OpenBag(const std::string& path, const BagOptions& options = {});

// Whether `path` is a rosbag2 directory (has metadata.yaml) or a .mcap / .db3 file (by content).
bool IsRosbag(const std::string& path);

// Reads reliability and durability from an offered_qos_profiles YAML text, in either spelling
// (Humble's numbers or Jazzy's names); the first profile of the list decides, as rosbag2 does.
// Empty or unreadable text gives the defaults (reliable, volatile).
RecordedQos ParseOfferedQos(const std::string& yaml);
// The offered_qos_profiles YAML rosbag2 (Jazzy) writes for one writer with these policies.
std::string OfferedQosYaml(const RecordedQos& qos, uint32_t depth);

}  // namespace ddslam::rosbag
