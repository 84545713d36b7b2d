// MD5 as RFC 1321 specifies it (section 3: padding, length, four rounds of 16 steps).
#include "md5.hpp"

#include <cmath>
#include <cstring>
#include <vector>

namespace ddslam::rosbag {
namespace {

// Per-step left rotations (RFC 1321 section 3.4).
constexpr uint32_t kShift[64] = {7,  12, 17, 22, 7,  12, 17, 22, 7,  12, 17, 22, 7,  12, 17, 22, 5,  9,  14, 20, 5,  9,
                                 14, 20, 5,  9,  14, 20, 5,  9,  14, 20, 4,  11, 16, 23, 4,  11, 16, 23, 4,  11, 16, 23,
                                 4,  11, 16, 23, 6,  10, 15, 21, 6,  10, 15, 21, 6,  10, 15, 21, 6,  10, 15, 21};

// T[i] = floor(2^32 * |sin(i + 1)|), the RFC's sine table.
const std::array<uint32_t, 64>& SineTable() {
  static const std::array<uint32_t, 64> table = [] {
    std::array<uint32_t, 64> t{};
    for (size_t i = 0; i < t.size(); ++i)
      t[i] = static_cast<uint32_t>(std::floor(std::fabs(std::sin(static_cast<double>(i + 1))) * 4294967296.0));
    return t;
  }();
  return table;
}

uint32_t RotateLeft(uint32_t x, uint32_t n) { return (x << n) | (x >> (32 - n)); }

uint32_t LoadLittleEndian32(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) | static_cast<uint32_t>(p[1]) << 8 | static_cast<uint32_t>(p[2]) << 16 |
         static_cast<uint32_t>(p[3]) << 24;
}

// One 64-byte block into the state (a, b, c, d).
void ProcessBlock(const uint8_t* block, uint32_t state[4]) {
  const std::array<uint32_t, 64>& sine = SineTable();
  uint32_t m[16];
  for (int i = 0; i < 16; ++i) m[i] = LoadLittleEndian32(block + 4 * i);
  uint32_t a = state[0], b = state[1], c = state[2], d = state[3];
  for (uint32_t i = 0; i < 64; ++i) {
    uint32_t f = 0;
    uint32_t g = 0;
    if (i < 16) {
      f = (b & c) | (~b & d);  // F
      g = i;
    } else if (i < 32) {
      f = (d & b) | (~d & c);  // G
      g = (5 * i + 1) % 16;
    } else if (i < 48) {
      f = b ^ c ^ d;  // H
      g = (3 * i + 5) % 16;
    } else {
      f = c ^ (b | ~d);  // I
      g = (7 * i) % 16;
    }
    const uint32_t rotated = RotateLeft(a + f + sine[i] + m[g], kShift[i]);
    a = d;
    d = c;
    c = b;
    b = b + rotated;
  }
  state[0] += a;
  state[1] += b;
  state[2] += c;
  state[3] += d;
}

}  // namespace

std::array<uint8_t, 16> Md5(const uint8_t* data, size_t size) {
  uint32_t state[4] = {0x67452301u, 0xefcdab89u, 0x98badcfeu, 0x10325476u};  // RFC 1321 3.3
  const size_t whole = size - size % 64;
  for (size_t offset = 0; offset < whole; offset += 64) ProcessBlock(data + offset, state);
  // The tail, a 1 bit, zeros to 56 mod 64 bytes, then the length in bits (RFC 1321 3.1, 3.2).
  std::vector<uint8_t> tail(data + whole, data + size);
  tail.push_back(0x80);
  while (tail.size() % 64 != 56) tail.push_back(0);
  const uint64_t bits = static_cast<uint64_t>(size) * 8;
  for (int i = 0; i < 8; ++i) tail.push_back(static_cast<uint8_t>(bits >> (8 * i)));
  for (size_t offset = 0; offset < tail.size(); offset += 64) ProcessBlock(tail.data() + offset, state);
  std::array<uint8_t, 16> digest{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) digest[4 * i + j] = static_cast<uint8_t>(state[i] >> (8 * j));
  return digest;
}

std::string Md5Hex(const std::string& text) {
  static const char* kHex = "0123456789abcdef";
  const std::array<uint8_t, 16> digest = Md5(reinterpret_cast<const uint8_t*>(text.data()), text.size());
  std::string hex;
  for (uint8_t byte : digest) {
    hex.push_back(kHex[byte >> 4]);
    hex.push_back(kHex[byte & 15]);
  }
  return hex;
}

}  // namespace ddslam::rosbag
