#pragma once
// A typed reader: every received sample is checked against the message's IDL before Fast CDR
// deserializes it; malformed samples are counted and logged (rate-limited), never delivered.
#include <atomic>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "common/log.hpp"
#include "transport/backend.hpp"
#include "transport/cdr.hpp"
#include "transport/cdr_walker.hpp"
#include "transport/idl_schema.hpp"
#include "transport/qos.hpp"
#include "transport/repeat_filter.hpp"
#include "transport/topic_names.hpp"
#include "transport/type_name.hpp"

namespace ddslam::transport {

// What comes with each delivered message.
struct MessageInfo {
  int64_t source_timestamp_ns = 0;
  size_t serialized_bytes = 0;
};

// Checks and deserializes one CDR sample of `Message`; returns false (and says why) if malformed.
template <typename Message>
bool DecodeSample(const idl::StructDef& schema, const ReceivedSample& sample, Message& out, std::string& why) {
  const idl::WalkResult check = idl::ValidateCdr(schema, sample.cdr.data(), sample.cdr.size());
  if (!check.ok) {
    why = check.Describe();
    return false;
  }
  return DeserializeCdr(sample.cdr.data(), sample.cdr.size(), out, &why);
}

// Receives messages of one type on one ROS topic. The wake signal is raised on arrivals.
template <typename Message>
class Subscriber {
 public:
  using Callback = std::function<void(const Message&, const MessageInfo&)>;

  Subscriber(Participant& participant, std::string_view ros_topic, QosProfile profile,
             std::shared_ptr<WakeSignal> wake = nullptr)
      : topic_(ros_topic), schema_(idl::Schema::Builtin().Find(DdsTypeName<Message>())) {
    if (schema_ == nullptr) throw std::logic_error("no IDL schema for " + DdsTypeName<Message>());
    reader_ = participant.CreateReader({DdsTopicName(ros_topic), DdsTypeName<Message>(), ReaderQos(profile)},
                                       std::move(wake));
  }

  // Takes up to `max` pending samples and calls `callback` for each valid one, in arrival order.
  // Returns the number of samples taken (valid or not).
  size_t TakeAll(const Callback& callback, size_t max = SIZE_MAX) {
    pending_.clear();
    const size_t taken = reader_->Take(pending_, max);
    Message message;
    std::string why;
    for (const ReceivedSample& sample : pending_) {
      if (repeats_.IsRepeat(sample)) {
        repeated_.fetch_add(1);
        repeat_log_.Warn("topic ", topic_, ": dropped a sample the middleware delivered a second time");
        continue;
      }
      if (!DecodeSample(*schema_, sample, message, why)) {
        rejected_.fetch_add(1);
        bad_sample_log_.Warn("topic ", topic_, ": dropped a malformed ", idl::RosTypeName(DdsTypeName<Message>()),
                             " sample (", sample.cdr.size(), " bytes): ", why);
        continue;
      }
      callback(message, MessageInfo{sample.source_timestamp_ns, sample.cdr.size()});
    }
    return taken;
  }

  size_t MatchedCount() const { return reader_->MatchedCount(); }
  uint64_t rejected_count() const { return rejected_.load(); }
  uint64_t repeated_count() const { return repeated_.load(); }
  const std::string& topic() const { return topic_; }

 private:
  std::string topic_;
  const idl::StructDef* schema_;
  std::unique_ptr<SampleReader> reader_;
  std::vector<ReceivedSample> pending_;
  std::atomic<uint64_t> rejected_{0};
  RateLimitedLog bad_sample_log_;
  RepeatFilter repeats_;
  std::atomic<uint64_t> repeated_{0};
  RateLimitedLog repeat_log_;
};

}  // namespace ddslam::transport
