// RepeatFilter: a sample handed over twice by the middleware is dropped, nothing else is.
#include "transport/repeat_filter.hpp"

#include <gtest/gtest.h>

namespace ddslam::transport {
namespace {

ReceivedSample Sample(uint64_t writer, int64_t stamp_ns, std::vector<uint8_t> bytes) {
  ReceivedSample s;
  s.writer_id = writer;
  s.source_timestamp_ns = stamp_ns;
  s.cdr = std::move(bytes);
  return s;
}

TEST(RepeatFilter, TheSameSampleOfOneWriterTwiceIsARepeat) {
  RepeatFilter filter;
  EXPECT_FALSE(filter.IsRepeat(Sample(1, 100, {0, 1, 0, 0, 7})));
  EXPECT_FALSE(filter.IsRepeat(Sample(1, 200, {0, 1, 0, 0, 8})));
  EXPECT_TRUE(filter.IsRepeat(Sample(1, 100, {0, 1, 0, 0, 7})));
  EXPECT_TRUE(filter.IsRepeat(Sample(1, 200, {0, 1, 0, 0, 8})));
}

TEST(RepeatFilter, ADifferentStampBytesOrWriterIsANewSample) {
  RepeatFilter filter;
  EXPECT_FALSE(filter.IsRepeat(Sample(1, 100, {0, 1, 0, 0, 7})));
  EXPECT_FALSE(filter.IsRepeat(Sample(1, 101, {0, 1, 0, 0, 7})));  // the same message again, later
  EXPECT_FALSE(filter.IsRepeat(Sample(1, 100, {0, 1, 0, 0, 9})));  // other bytes, same stamp
  EXPECT_FALSE(filter.IsRepeat(Sample(2, 100, {0, 1, 0, 0, 7})));  // another writer
}

TEST(RepeatFilter, ALargeSampleIsJudgedByItsStampSizeAndLeadingBytes) {
  RepeatFilter filter;
  std::vector<uint8_t> cloud(1 << 20, 7);
  EXPECT_FALSE(filter.IsRepeat(Sample(3, 500, cloud)));
  EXPECT_TRUE(filter.IsRepeat(Sample(3, 500, cloud)));
  cloud.push_back(7);  // one byte longer: another sample
  EXPECT_FALSE(filter.IsRepeat(Sample(3, 500, cloud)));
  cloud[0] = 8;  // other leading bytes: another sample
  EXPECT_FALSE(filter.IsRepeat(Sample(3, 500, cloud)));
}

TEST(RepeatFilter, OnlyTheLastSamplesOfEachWriterAreRemembered) {
  RepeatFilter filter;
  const ReceivedSample first = Sample(5, 1, {42});
  EXPECT_FALSE(filter.IsRepeat(first));
  for (int64_t stamp = 2; stamp < 2 + static_cast<int64_t>(RepeatFilter::kSamplesPerWriter) - 1; ++stamp) {
    EXPECT_FALSE(filter.IsRepeat(Sample(5, stamp, {42})));
  }
  EXPECT_TRUE(filter.IsRepeat(first));  // still inside the window
  EXPECT_FALSE(filter.IsRepeat(Sample(5, 1000, {42})));
  EXPECT_FALSE(filter.IsRepeat(first));  // pushed out by one more sample
}

TEST(RepeatFilter, ManyWritersStartTheMemoryAgainWithoutLosingNewSamples) {
  RepeatFilter filter;
  for (uint64_t writer = 0; writer < RepeatFilter::kMaxWriters; ++writer) {
    EXPECT_FALSE(filter.IsRepeat(Sample(writer, 1, {1})));
  }
  EXPECT_TRUE(filter.IsRepeat(Sample(0, 1, {1})));
  EXPECT_FALSE(filter.IsRepeat(Sample(RepeatFilter::kMaxWriters, 1, {1})));  // forgets the others
  EXPECT_FALSE(filter.IsRepeat(Sample(0, 1, {1})));
}

TEST(RepeatFilter, HashBytesIsFnv1a) {
  const uint8_t a[] = {'a'};
  EXPECT_EQ(HashBytes(nullptr, 0), 14695981039346656037ull);
  EXPECT_EQ(HashBytes(a, 1), 0xaf63dc4c8601ec8cull);  // FNV-1a 64 of "a", the published test vector
}

}  // namespace
}  // namespace ddslam::transport
