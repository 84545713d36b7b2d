// Stamp-ordered merge of the filter's input streams (see event_merger.hpp).
#include "fastslam/event_merger.hpp"

namespace ddslam::fastslam {

EventMerger::EventMerger(double max_wait_s, bool with_scans, double jump_back_s)
    : max_wait_s_(max_wait_s), jump_back_s_(jump_back_s), active_{true, true, with_scans} {}

bool EventMerger::Push(Event event, double now_s, bool* restarted) {
  const auto k = static_cast<size_t>(event.kind);
  if (restarted != nullptr) *restarted = false;
  if (newest_s_[k] && event.stamp_s < *newest_s_[k]) {
    if (event.stamp_s >= *newest_s_[k] - jump_back_s_) return false;
    const bool continues = behind_count_[k] > 0 && event.stamp_s > behind_last_s_[k];
    behind_count_[k] = continues ? behind_count_[k] + 1 : 1;
    behind_last_s_[k] = event.stamp_s;
    if (behind_count_[k] < kStepBackToFollow) return false;
    queues_[k].clear();  // the old timeline's tail
    if (restarted != nullptr) *restarted = true;
  }
  behind_count_[k] = 0;
  newest_s_[k] = event.stamp_s;
  event.arrival_s = now_s;
  queues_[k].push_back(std::move(event));
  return true;
}

size_t EventMerger::queued() const {
  size_t n = 0;
  for (const auto& q : queues_) n += q.size();
  return n;
}

bool EventMerger::Late(const std::deque<Event>& queue, double now_s) const {
  return max_wait_s_ >= 0 && !queue.empty() && now_s - queue.front().arrival_s >= max_wait_s_;
}

int EventMerger::Oldest() const {
  int oldest = -1;
  for (size_t k = 0; k < kKinds; ++k) {
    if (queues_[k].empty()) continue;
    if (oldest < 0 || queues_[k].front().stamp_s < queues_[static_cast<size_t>(oldest)].front().stamp_s) {
      oldest = static_cast<int>(k);
    }
  }
  return oldest;
}

std::optional<EventMerger::Event> EventMerger::Pop(double now_s) {
  const int oldest = Oldest();
  if (oldest < 0) return std::nullopt;
  auto& queue = queues_[static_cast<size_t>(oldest)];
  const double stamp = queue.front().stamp_s;
  // Safe if every other active stream either holds a later event (then its future ones are later
  // still), has already passed this stamp, or, live, if this one has waited too long.
  bool safe = true;
  for (size_t k = 0; k < kKinds; ++k) {
    if (static_cast<int>(k) == oldest || !active_[k] || !queues_[k].empty()) continue;
    safe = safe && newest_s_[k] && *newest_s_[k] >= stamp;
  }
  if (!safe && !Late(queue, now_s)) return std::nullopt;
  Event e = std::move(queue.front());
  queue.pop_front();
  return e;
}

std::vector<EventMerger::Event> EventMerger::Flush() {
  std::vector<Event> out;
  for (int k = Oldest(); k >= 0; k = Oldest()) {
    auto& queue = queues_[static_cast<size_t>(k)];
    out.push_back(std::move(queue.front()));
    queue.pop_front();
  }
  return out;
}

}  // namespace ddslam::fastslam
