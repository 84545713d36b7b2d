#pragma once
// A typed writer: serializes a generated message class to CDR and hands the bytes to the backend.
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "transport/backend.hpp"
#include "transport/cdr.hpp"
#include "transport/qos.hpp"
#include "transport/topic_names.hpp"
#include "transport/type_name.hpp"

namespace ddslam::transport {

// Publishes messages of one type on one ROS topic. Not thread-safe: publish from one thread.
template <typename Message>
class Publisher {
 public:
  // `cancelled` (optional) ends a lossless publisher's wait for its first subscriber early.
  Publisher(Participant& participant, std::string_view ros_topic, QosProfile profile,
            std::shared_ptr<WakeSignal> wake = nullptr, std::function<bool()> cancelled = nullptr)
      : topic_(ros_topic),
        lossless_(profile == QosProfile::kLossless),
        wake_(wake ? wake : std::make_shared<WakeSignal>()),
        cancelled_(std::move(cancelled)),
        writer_(
            participant.CreateWriter({DdsTopicName(ros_topic), DdsTypeName<Message>(), WriterQos(profile)}, wake_)) {}

  // False when the middleware refused the sample or a lossless write blocked past its limit.
  // A lossless publisher with no subscriber yet waits for one (up to the QoS blocking time): with
  // nobody to acknowledge them, DDS would drop what exceeds the history.
  bool Publish(const Message& message) {
    SerializeCdr(message, buffer_);
    return PublishCdr(buffer_.data(), buffer_.size());
  }
  // Publishes bytes that already are a serialized Message (header included), e.g. a recording's,
  // which the caller has checked against the IDL; the same waits as Publish.
  bool PublishCdr(const uint8_t* cdr, size_t size) {
    if (lossless_ && writer_->MatchedCount() == 0) {
      wake_->WaitFor(WriterQos(QosProfile::kLossless).max_blocking_time,
                     [this] { return writer_->MatchedCount() > 0 || (cancelled_ && cancelled_()); });
      if (writer_->MatchedCount() == 0) return false;
    }
    last_bytes_ = size;
    return writer_->Write(cdr, size);
  }

  size_t MatchedCount() const { return writer_->MatchedCount(); }
  // Blocks until matched reliable readers acknowledged every sample, or the timeout; false on timeout.
  bool WaitForAcknowledgments(std::chrono::milliseconds timeout) { return writer_->WaitForAcknowledgments(timeout); }
  const std::string& topic() const { return topic_; }
  // Size of the last published sample in bytes (header included).
  size_t last_sample_bytes() const { return last_bytes_; }

 private:
  std::string topic_;
  bool lossless_;
  std::shared_ptr<WakeSignal> wake_;
  std::function<bool()> cancelled_;
  std::unique_ptr<SampleWriter> writer_;
  std::vector<uint8_t> buffer_;
  size_t last_bytes_ = 0;
};

}  // namespace ddslam::transport
