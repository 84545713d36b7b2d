#pragma once
// Drops a sample the middleware hands over a second time. A reliable transient-local reader of
// Cyclone DDS has been seen to take one sample twice (the 300-sample lossless interop case under
// ASan: 300 distinct samples and one repeat); a lossless pipeline must process each sample once.
#include <array>
#include <cstddef>
#include <cstdint>
#include <unordered_map>

#include "transport/backend.hpp"

namespace ddslam::transport {

// Remembers the last samples of each writer by (source timestamp, size, hash of the first bytes): a
// sample equal to one of them is a repeat. One writer stamps two writes alike only when the
// middleware repeats one, so the stamp decides and the size and leading bytes confirm; hashing at
// most kHashedBytes keeps the check O(1) for a 1 MB cloud or an image (it runs on every sample).
class RepeatFilter {
 public:
  static constexpr size_t kSamplesPerWriter = 64;  // more than any profile's history depth but sensor's
  static constexpr size_t kMaxWriters = 256;       // beyond: forget every writer and start again
  static constexpr size_t kHashedBytes = 256;      // the CDR header and stamp, and more

  // True when `sample` repeats one of the last kSamplesPerWriter of its writer; remembers it if not.
  bool IsRepeat(const ReceivedSample& sample);

 private:
  struct Key {
    int64_t source_timestamp_ns = 0;
    size_t size = 0;
    uint64_t bytes_hash = 0;
    bool operator==(const Key& other) const {
      return source_timestamp_ns == other.source_timestamp_ns && size == other.size && bytes_hash == other.bytes_hash;
    }
  };
  struct WriterWindow {
    std::array<Key, kSamplesPerWriter> recent{};
    size_t count = 0;  // samples remembered (at most kSamplesPerWriter)
    size_t next = 0;   // slot the next sample overwrites
  };
  std::unordered_map<uint64_t, WriterWindow> writers_;
};

// 64-bit FNV-1a of `size` bytes (the writer identities and the sample contents above).
uint64_t HashBytes(const uint8_t* bytes, size_t size);

}  // namespace ddslam::transport
