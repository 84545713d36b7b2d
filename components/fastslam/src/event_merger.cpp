// Stamp-ordered merge of odometry and observations (see event_merger.hpp).
#include "fastslam/event_merger.hpp"

namespace ddslam::fastslam {

bool EventMerger::Push(Event event) {
  auto& newest = event.is_odometry ? newest_odometry_s_ : newest_observation_s_;
  if (newest && event.stamp_s < *newest) return false;
  newest = event.stamp_s;
  (event.is_odometry ? odometry_ : observations_).push_back(std::move(event));
  return true;
}

bool EventMerger::Late(const std::deque<Event>& queue) const {
  return max_wait_s_ >= 0 && !queue.empty() && queue.back().stamp_s - queue.front().stamp_s > max_wait_s_;
}

std::optional<EventMerger::Event> EventMerger::Pop() {
  const auto take = [](std::deque<Event>& queue) {
    Event e = std::move(queue.front());
    queue.pop_front();
    return e;
  };
  if (!odometry_.empty() && !observations_.empty()) {
    return odometry_.front().stamp_s <= observations_.front().stamp_s ? take(odometry_) : take(observations_);
  }
  // One queue holds events: safe if the other stream has already passed their stamp (its future
  // stamps cannot be earlier), or, live, if they have waited too long.
  if (!odometry_.empty() &&
      ((newest_observation_s_ && odometry_.front().stamp_s <= *newest_observation_s_) || Late(odometry_))) {
    return take(odometry_);
  }
  if (!observations_.empty() &&
      ((newest_odometry_s_ && observations_.front().stamp_s <= *newest_odometry_s_) || Late(observations_))) {
    return take(observations_);
  }
  return std::nullopt;
}

std::vector<EventMerger::Event> EventMerger::Flush() {
  std::vector<Event> out;
  while (!odometry_.empty() || !observations_.empty()) {
    const bool odometry_first =
        observations_.empty() || (!odometry_.empty() && odometry_.front().stamp_s <= observations_.front().stamp_s);
    auto& queue = odometry_first ? odometry_ : observations_;
    out.push_back(std::move(queue.front()));
    queue.pop_front();
  }
  return out;
}

}  // namespace ddslam::fastslam
