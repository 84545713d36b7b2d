// Repeated samples from one writer (see repeat_filter.hpp).
#include "transport/repeat_filter.hpp"

#include <algorithm>

namespace ddslam::transport {

uint64_t HashBytes(const uint8_t* bytes, size_t size) {
  uint64_t hash = 14695981039346656037ull;  // FNV-1a offset basis
  for (size_t i = 0; i < size; ++i) {
    hash ^= bytes[i];
    hash *= 1099511628211ull;  // FNV prime
  }
  return hash;
}

bool RepeatFilter::IsRepeat(const ReceivedSample& sample) {
  if (writers_.size() >= kMaxWriters && writers_.count(sample.writer_id) == 0) writers_.clear();
  WriterWindow& window = writers_[sample.writer_id];
  const Key key{sample.source_timestamp_ns, sample.cdr.size(),
                HashBytes(sample.cdr.data(), std::min(sample.cdr.size(), kHashedBytes))};
  const auto remembered_end = window.recent.begin() + static_cast<std::ptrdiff_t>(window.count);
  if (std::find(window.recent.begin(), remembered_end, key) != remembered_end) return true;
  window.recent[window.next] = key;
  window.next = (window.next + 1) % kSamplesPerWriter;
  window.count = std::min(window.count + 1, kSamplesPerWriter);
  return false;
}

}  // namespace ddslam::transport
