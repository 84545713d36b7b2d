#pragma once
// Writes ROS 1 bag files (format 2.0) as rosbag record does: the bag header padded to 4096 bytes,
// chunks (none, bz2 or lz4) of connection and message records, each chunk followed by its index
// data, then the connections and chunk infos at index_pos. The messages are given in ROS 1's
// serialization (ros1_message.hpp converts from ROS 2 CDR).
#include <cstdint>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace ddslam::rosbag {

// One ROS 1 connection: what its connection record says.
struct Ros1ConnectionInfo {
  std::string topic;
  std::string type;        // ROS 1 spelling, e.g. sensor_msgs/LaserScan
  std::string md5sum;      // Ros1Definition::Md5() of the definition
  std::string definition;  // the message_definition text
  bool latching = false;
};

class Ros1BagWriter {
 public:
  // Throws BagError when the file cannot be written or the compression is unknown.
  Ros1BagWriter(const std::string& path, const std::string& compression = "none",
                uint32_t chunk_threshold_bytes = 768 * 1024);
  ~Ros1BagWriter();  // closes (errors there are swallowed: call Close() to see them)

  uint32_t AddConnection(const Ros1ConnectionInfo& connection);
  void Write(uint32_t connection, int64_t time_ns, const std::vector<uint8_t>& ros1_bytes);
  // Writes the last chunk and the index and fills in the bag header.
  void Close();

 private:
  struct IndexEntry {
    int64_t time_ns;
    uint32_t offset;
  };
  void FlushChunk();
  void WriteRecord(std::vector<uint8_t>& out, const std::vector<std::pair<std::string, std::string>>& fields,
                   const std::vector<uint8_t>& data);

  std::string path_;
  std::string compression_;
  uint32_t chunk_threshold_;
  std::ofstream out_;
  bool closed_ = false;
  std::vector<Ros1ConnectionInfo> connections_;
  std::vector<bool> in_chunk_file_;  // connection record written in some chunk already
  std::vector<uint8_t> chunk_;       // the open chunk, uncompressed
  std::map<uint32_t, std::vector<IndexEntry>> chunk_index_;
  int64_t chunk_start_ns_ = 0;
  int64_t chunk_end_ns_ = 0;
  struct ChunkRecordInfo {
    uint64_t position;
    int64_t start_ns;
    int64_t end_ns;
    std::map<uint32_t, uint32_t> counts;
  };
  std::vector<ChunkRecordInfo> chunks_;
};

// ROS 1 message definitions (message_definition text as genmsg writes it) for the types a test
// or tool writes: sensor_msgs/LaserScan, nav_msgs/Odometry, tf2_msgs/TFMessage (also as
// tf/tfMessage), sensor_msgs/Imu, sensor_msgs/PointCloud2. Empty for any other type.
std::string Ros1DefinitionText(const std::string& ros1_type);

}  // namespace ddslam::rosbag
