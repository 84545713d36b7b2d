#pragma once
// A bounds-checked cursor over a byte buffer, shared by the ROS 1 <-> CDR converters: reads advance
// it, optionally aligned to the item's size counted from `origin` (CDR: after the 4-byte
// encapsulation header; ROS 1: never aligned), and a read past the end throws Ros1Error naming what.
#include <cstddef>
#include <cstdint>
#include <string>

#include "ros1_records.hpp"
#include "rosbag/ros1_message.hpp"

namespace ddslam::rosbag {

class ByteCursor {
 public:
  ByteCursor(const uint8_t* data, size_t size, size_t origin)
      : data_(data), size_(size), pos_(origin), origin_(origin) {}

  // The next `n` bytes, after skipping padding to a multiple of `align` from the origin.
  const uint8_t* Take(size_t n, size_t align, const std::string& what) {
    while (align > 1 && (pos_ - origin_) % align != 0 && pos_ < size_) ++pos_;
    if (n > size_ - pos_)
      throw Ros1Error(what + ": " + std::to_string(n) + " bytes at offset " + std::to_string(pos_) + ", " +
                      std::to_string(size_ - pos_) + " left");
    const uint8_t* p = data_ + pos_;
    pos_ += n;
    return p;
  }
  uint32_t U32(size_t align, const std::string& what) { return ros1::LoadU32(Take(4, align, what)); }
  size_t left() const { return size_ - pos_; }
  size_t pos() const { return pos_; }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t pos_;
  size_t origin_;
};

}  // namespace ddslam::rosbag
