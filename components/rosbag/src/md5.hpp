#pragma once
// MD5 (RFC 1321): what ROS 1 names a message definition by (the md5sum of a bag's connection).
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

namespace ddslam::rosbag {

// The 16-byte MD5 digest of `size` bytes.
std::array<uint8_t, 16> Md5(const uint8_t* data, size_t size);
// The digest as 32 lowercase hex digits, as ROS 1 writes it.
std::string Md5Hex(const std::string& text);

}  // namespace ddslam::rosbag
