#pragma once
// A typed writer: serializes a generated message class to CDR and hands the bytes to the backend.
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
  Publisher(Participant& participant, std::string_view ros_topic, QosProfile profile,
            std::shared_ptr<WakeSignal> wake = nullptr)
      : topic_(ros_topic),
        writer_(participant.CreateWriter({DdsTopicName(ros_topic), DdsTypeName<Message>(), WriterQos(profile)},
                                         std::move(wake))) {}

  // False when the middleware refused the sample or a lossless write blocked past its limit.
  bool Publish(const Message& message) {
    SerializeCdr(message, buffer_);
    return writer_->Write(buffer_.data(), buffer_.size());
  }

  size_t MatchedCount() const { return writer_->MatchedCount(); }
  // Blocks until matched reliable readers acknowledged every sample, or the timeout; false on timeout.
  bool WaitForAcknowledgments(std::chrono::milliseconds timeout) { return writer_->WaitForAcknowledgments(timeout); }
  const std::string& topic() const { return topic_; }
  // Size of the last published sample in bytes (header included).
  size_t last_sample_bytes() const { return buffer_.size(); }

 private:
  std::string topic_;
  std::unique_ptr<SampleWriter> writer_;
  std::vector<uint8_t> buffer_;
};

}  // namespace ddslam::transport
