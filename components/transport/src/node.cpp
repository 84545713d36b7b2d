// The single-threaded executor of a Node.
#include "transport/node.hpp"

#include <algorithm>

namespace ddslam::transport {
namespace {
// Samples taken from one subscription per round, so one busy topic cannot starve the others.
constexpr size_t kBatchPerSubscription = 64;
}  // namespace

Node::Node(const TransportConfig& config)
    : config_(config), wake_(std::make_shared<WakeSignal>()), participant_(CreateParticipant(config)) {
  participant_->NotifyOnDiscovery(wake_);
}

Node::~Node() {
  // Endpoints first, then the participant they belong to.
  subscriptions_.clear();
  participant_.reset();
}

const SampleReader& Node::SubscribeRaw(std::string_view topic, const std::string& dds_type, const EndpointQos& qos,
                                       RawCallback callback) {
  auto entry = std::make_unique<RawSubscription>();
  entry->reader = participant_->CreateReader({DdsTopicName(Resolve(topic)), dds_type, qos}, wake_);
  entry->callback = std::move(callback);
  const SampleReader& reader = *entry->reader;
  subscriptions_.push_back(std::move(entry));
  return reader;
}

void Node::AddTimer(std::chrono::nanoseconds period, std::function<void()> callback) {
  timers_.push_back({period, std::chrono::steady_clock::now() + period, std::move(callback)});
}

std::chrono::steady_clock::time_point Node::RunDueTimers() {
  auto next = std::chrono::steady_clock::time_point::max();
  const auto now = std::chrono::steady_clock::now();
  for (Timer& t : timers_) {
    if (now >= t.next) {
      t.callback();
      // Skip missed periods rather than running a burst.
      while (t.next <= now) t.next += t.period;
    }
    next = std::min(next, t.next);
  }
  return next;
}

size_t Node::SpinSome(bool include_paused) {
  size_t taken = 0;
  for (auto& s : subscriptions_) {
    if (!include_paused && s->paused && s->paused()) continue;
    taken += s->Drain(kBatchPerSubscription);
  }
  return taken;
}

void Node::Spin() {
  SpinUntil([] { return false; }, std::chrono::nanoseconds::max());
}

bool Node::SpinUntil(const std::function<bool()>& done, std::chrono::nanoseconds timeout) {
  const auto start = std::chrono::steady_clock::now();
  const auto deadline = timeout >= std::chrono::steady_clock::time_point::max() - start
                            ? std::chrono::steady_clock::time_point::max()
                            : start + timeout;
  while (!stopped_.load()) {
    const uint64_t seen = wake_->Generation();
    const size_t taken = SpinSome();
    const auto next_timer = RunDueTimers();
    if (done()) return true;
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) return false;
    if (taken > 0) continue;
    // Bounded so that time_point arithmetic inside the wait cannot overflow.
    wake_->WaitUntil(seen, std::min({deadline, next_timer, now + std::chrono::hours(1)}));
  }
  return done();
}

void Node::Stop() {
  stopped_.store(true);
  wake_->Notify();
}

}  // namespace ddslam::transport
