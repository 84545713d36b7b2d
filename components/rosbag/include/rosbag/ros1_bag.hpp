#pragma once
// ROS 1 bag files (format 2.0) behind BagReader: the bag header, connection records, chunks (none,
// bz2, lz4) of connection and message records, and the index (index data after each chunk, the
// connections and chunk infos at index_pos), checked against the chunks. Each connection's message
// definition is parsed and must give its md5sum; its messages come out as the ROS 2 CDR of the same
// message (ros1_message.hpp), its type in ROS 2's spelling, so a ROS 1 bag reads as a rosbag2 one.
#include <memory>
#include <string>

#include "rosbag/bag_reader.hpp"

namespace ddslam::rosbag {

// Whether the file starts as a ROS 1 bag does ("#ROSBAG V").
bool IsRos1Bag(const std::string& path);

// Opens a ROS 1 bag; throws BagError naming the file and the record (its offset and op). With
// options.allow_truncated a bag without an index (a recording that was not closed) or with a
// cut-off end is read chunk by chunk up to its last whole chunk, and Notes() says so.
std::unique_ptr<BagReader> OpenRos1Bag(const std::string& path, const BagOptions& options = {});

}  // namespace ddslam::rosbag
