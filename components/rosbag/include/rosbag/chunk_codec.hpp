#pragma once
// Chunk compression ("", "zstd", "lz4" as the LZ4 frame format: MCAP; "bz2", "lz4": ROS 1 bags) and the CRC-32 MCAP
// uses (zlib's polynomial), bounded so a chunk that claims more than it holds cannot allocate its claim.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace ddslam::rosbag {

// A malformed or unsupported chunk; what() says why.
class CodecError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// CRC-32 (IEEE 802.3, as zlib) of `size` bytes, continuing `crc` (0 to start).
uint32_t Crc32(const uint8_t* data, size_t size, uint32_t crc = 0);

// Whether the compression name is one this build reads and writes.
bool KnownCompression(const std::string& compression);

// Compresses `size` bytes into `out` (replaced). "" copies.
void Compress(const std::string& compression, const uint8_t* data, size_t size, std::vector<uint8_t>& out);

// Decompresses into `out` (replaced), which must come to exactly `uncompressed_size` bytes: output
// grows as it is produced, so a false size fails without allocating it. Throws CodecError.
void Decompress(const std::string& compression, const uint8_t* data, size_t size, uint64_t uncompressed_size,
                std::vector<uint8_t>& out);

}  // namespace ddslam::rosbag
