#pragma once
// Records DDS topics into an MCAP file as `ros2 bag record` would (ros2 profile, cdr messages,
// ros2msg schemas from the IDL, the writers' offered QoS in each channel's metadata). Topics are
// added by name and type up front (nothing sent after the match is lost) or found through
// discovery (every ROS topic with --all). Samples are checked against their IDL and malformed ones
// are counted, not recorded, so the file always replays. Runs on the node's spinning thread.
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "rosbag/mcap_writer.hpp"
#include "transport/idl_schema.hpp"
#include "transport/node.hpp"

namespace ddslam::rosbag {

// What the recorder should take.
struct RecorderOptions {
  std::vector<std::string> topics;  // recorded when they appear (with `all`: in addition)
  bool all = false;                 // every ROS topic discovery shows
  McapWriterOptions writer;
};

class Recorder {
 public:
  // Creates the file; throws std::runtime_error naming it.
  Recorder(const std::string& path, RecorderOptions options, transport::Node& node);
  ~Recorder();

  // Subscribes to `topic` of `dds_type` now, with a reader fit for the given writer QoS.
  void Add(const std::string& topic, const std::string& dds_type, transport::QosProfile profile);
  // Looks at discovery and subscribes to wanted topics that appeared; the node's timer calls it.
  void Discover();
  // Finishes the file (idempotent); throws std::runtime_error on a write error.
  void Close();

  uint64_t recorded() const { return writer_.message_count(); }
  uint64_t malformed() const { return malformed_; }
  size_t topic_count() const { return channels_.size(); }
  // "TOPIC (TYPE)" of topics that were not recorded because ddslam has no IDL for their type.
  const std::set<std::string>& unknown_types() const { return unknown_; }

 private:
  void OnSample(const std::string& topic, uint16_t channel, const idl::StructDef& type,
                const transport::ReceivedSample& sample);

  RecorderOptions options_;
  transport::Node& node_;
  McapWriter writer_;
  std::map<std::string, uint16_t> schemas_;   // DDS type -> schema id
  std::map<std::string, uint16_t> channels_;  // ROS topic -> channel id
  std::set<std::string> unknown_;
  uint64_t malformed_ = 0;
};

}  // namespace ddslam::rosbag
