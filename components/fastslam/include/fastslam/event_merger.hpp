#pragma once
// Orders the two input streams of the filter, odometry and landmark observations, by stamp. They
// arrive on separate topics, so one may run ahead of the other; an event is released only when no
// event of the other stream can still come before it (each stream's stamps never decrease). Live,
// a stream that falls silent would hold the other back: with a finite `max_wait_s`, an event that
// is that far (data time) behind the newest event of its own stream is released anyway.
#include <deque>
#include <optional>
#include <vector>

#include "fastslam/models.hpp"

namespace ddslam::fastslam {

class EventMerger {
 public:
  // One input event: an odometry pose or the observations of one instant.
  struct Event {
    double stamp_s = 0;
    bool is_odometry = false;
    grid::Pose2 odometry;
    std::vector<Observation> observations;
  };

  // max_wait_s < 0: never release early (lossless replay: results independent of arrival order).
  explicit EventMerger(double max_wait_s) : max_wait_s_(max_wait_s) {}

  // False (and the event dropped) if its stamp is before the previous one of its stream.
  bool Push(Event event);
  // The next event that is safe to process, oldest first; at equal stamps odometry first.
  std::optional<Event> Pop();
  // Everything still queued, in stamp order (at the end of the data).
  std::vector<Event> Flush();
  size_t queued() const { return odometry_.size() + observations_.size(); }

 private:
  bool Late(const std::deque<Event>& queue) const;

  double max_wait_s_;
  std::deque<Event> odometry_, observations_;
  std::optional<double> newest_odometry_s_, newest_observation_s_;
};

}  // namespace ddslam::fastslam
