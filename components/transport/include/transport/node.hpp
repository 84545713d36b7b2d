#pragma once
// A process's DDS presence: one participant plus a single-threaded executor that runs subscription
// callbacks and timers on the thread that calls Spin(). Middleware threads only raise the wake
// signal; Stop() (from any thread) wakes the executor at once.
#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <string_view>
#include <vector>

#include "transport/backend.hpp"
#include "transport/publisher.hpp"
#include "transport/repeat_filter.hpp"
#include "transport/subscriber.hpp"
#include "transport/topic_names.hpp"

namespace ddslam::transport {

class Node {
 public:
  explicit Node(const TransportConfig& config);
  ~Node();
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  Participant& participant() { return *participant_; }
  const TransportConfig& config() const { return config_; }
  const std::shared_ptr<WakeSignal>& wake() const { return wake_; }

  // The fully qualified name of a topic this node names: relative names resolve in the
  // process's namespace (config().ros_namespace), absolute ones stay. Every endpoint below uses it.
  std::string Resolve(std::string_view topic) const { return ResolveTopicName(config_.ros_namespace, topic); }
  // The tf frame id of this process's frame `frame` (robot2/map in namespace /robot2).
  std::string Frame(std::string_view frame) const { return NamespacedFrame(config_.ros_namespace, frame); }

  template <typename Message>
  std::unique_ptr<Publisher<Message>> CreatePublisher(std::string_view topic, QosProfile profile) {
    const std::string name = Resolve(topic);
    return std::make_unique<Publisher<Message>>(*participant_, name, config_.ProfileFor(name, profile), wake_,
                                                [this] { return stopped(); });
  }

  // The callback runs on the spinning thread. The returned subscriber stays owned by the node
  // (for its counters); it lives as long as the node. While `paused()` holds, nothing is taken from
  // the subscription: its samples wait in the reader (a lossless writer then blocks, or, on an
  // unbounded reader, they queue there), so a callback can keep one stream from running ahead of
  // another it is paired with. The drain at the end takes them all the same.
  template <typename Message>
  Subscriber<Message>& Subscribe(std::string_view topic, QosProfile profile,
                                 typename Subscriber<Message>::Callback callback,
                                 std::function<bool()> paused = nullptr) {
    const std::string name = Resolve(topic);
    auto entry = std::make_unique<TypedSubscription<Message>>(*participant_, name, config_.ProfileFor(name, profile),
                                                              wake_, std::move(callback));
    entry->paused = std::move(paused);
    Subscriber<Message>& subscriber = entry->subscriber;
    subscriptions_.push_back(std::move(entry));
    return subscriber;
  }

  // Raw CDR samples of any type on a ROS topic (recorders, bridges): the callback runs on the spinning
  // thread with the bytes as received (not validated). Returns the reader for its match count.
  using RawCallback = std::function<void(const ReceivedSample&)>;
  const SampleReader& SubscribeRaw(std::string_view topic, const std::string& dds_type, const EndpointQos& qos,
                                   RawCallback callback);

  // Calls `callback` every `period` (steady clock) while spinning.
  void AddTimer(std::chrono::nanoseconds period, std::function<void()> callback);

  // Runs callbacks until Stop().
  void Spin();
  // Runs callbacks until `done()` holds (checked after each round) or the timeout; returns done().
  bool SpinUntil(const std::function<bool()>& done, std::chrono::nanoseconds timeout);
  // Runs what is pending now, without waiting; returns the number of samples taken. The final
  // drain (`include_paused`) also takes from paused subscriptions.
  size_t SpinSome(bool include_paused = false);

  void Stop();
  bool stopped() const { return stopped_.load(); }

 private:
  struct SubscriptionBase {
    virtual ~SubscriptionBase() = default;
    virtual size_t Drain(size_t max) = 0;
    std::function<bool()> paused;  // nullptr: never
  };

  template <typename Message>
  struct TypedSubscription : SubscriptionBase {
    TypedSubscription(Participant& p, std::string_view topic, QosProfile profile, std::shared_ptr<WakeSignal> wake,
                      typename Subscriber<Message>::Callback cb)
        : subscriber(p, topic, profile, std::move(wake)), callback(std::move(cb)) {}
    size_t Drain(size_t max) override { return subscriber.TakeAll(callback, max); }
    Subscriber<Message> subscriber;
    typename Subscriber<Message>::Callback callback;
  };

  struct RawSubscription : SubscriptionBase {
    size_t Drain(size_t max) override {
      pending.clear();
      const size_t taken = reader->Take(pending, max);
      for (const ReceivedSample& sample : pending) {
        if (!repeats.IsRepeat(sample)) callback(sample);
      }
      return taken;
    }
    std::unique_ptr<SampleReader> reader;
    RawCallback callback;
    std::vector<ReceivedSample> pending;
    RepeatFilter repeats;  // what the middleware delivers twice is recorded once
  };

  struct Timer {
    std::chrono::nanoseconds period;
    std::chrono::steady_clock::time_point next;
    std::function<void()> callback;
  };

  std::chrono::steady_clock::time_point RunDueTimers();

  TransportConfig config_;
  std::shared_ptr<WakeSignal> wake_;
  std::unique_ptr<Participant> participant_;
  std::vector<std::unique_ptr<SubscriptionBase>> subscriptions_;
  std::vector<Timer> timers_;
  std::atomic<bool> stopped_{false};
};

}  // namespace ddslam::transport
