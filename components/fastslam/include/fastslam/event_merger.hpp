#pragma once
// Orders the input streams of the filter (odometry, landmark observations and, with the grid, laser
// scans) by stamp. They arrive on separate topics, so one may run ahead of another; an event is
// released only when no event of another active stream can still come before it (each stream's
// stamps never decrease). Live, a stream that falls silent would hold the others back: with a
// finite `max_wait_s`, an event that has waited that long (wall-clock time since it arrived,
// whatever the streams' rates and stamps) is released anyway. A stream whose stamp steps back more
// than `jump_back_s` and goes on from there (kStepBackToFollow events in a row, each after the one
// before) restarted (a replayed log, a restarted driver): what it still had queued is dropped and it
// goes on from the new time, as tf2 treats a jump back. Until then such an event is dropped: one
// peer's sample stamped in the past clears nothing.
#include <array>
#include <deque>
#include <limits>
#include <optional>
#include <vector>

#include "fastslam/models.hpp"
#include "fastslam/particle_grid.hpp"

namespace ddslam::fastslam {

class EventMerger {
 public:
  // The streams, in the order events of equal stamps are released.
  enum class Kind { kOdometry = 0, kObservations = 1, kScan = 2 };
  static constexpr size_t kKinds = 3;
  static constexpr int kStepBackToFollow = 3;  // events in a row going on from a step back: a restart

  // One input event: an odometry pose, the observations of one instant, or a scan's rays.
  struct Event {
    double stamp_s = 0;
    Kind kind = Kind::kOdometry;
    grid::Pose2 odometry;
    std::vector<Observation> observations;
    LaserRays rays;
    double arrival_s = 0;  // set by Push: the monotonic wall clock when it arrived
  };

  // max_wait_s < 0: never release early (lossless replay: results independent of arrival order).
  // `with_scans`: the scan stream is active (an inactive stream holds nothing back).
  explicit EventMerger(double max_wait_s, bool with_scans = false,
                       double jump_back_s = std::numeric_limits<double>::infinity());

  // False (and the event dropped) if its stamp is before the previous one of its stream by up to
  // jump_back_s, or further back and not yet the kStepBackToFollow-th in a row going on from there;
  // at that one the stream restarted: `restarted` (if given) is set, the stream's queued events are
  // dropped and this one is taken. `now_s`: a monotonic wall clock (seconds).
  bool Push(Event event, double now_s, bool* restarted = nullptr);
  // The next event that is safe to process at wall-clock time `now_s`, oldest first; at equal
  // stamps in Kind order.
  std::optional<Event> Pop(double now_s);
  // Everything still queued, in stamp order (at the end of the data).
  std::vector<Event> Flush();
  size_t queued() const;

 private:
  // The stream whose head is the oldest (ties: the lower Kind), or -1 when all are empty.
  int Oldest() const;
  bool Late(const std::deque<Event>& queue, double now_s) const;

  double max_wait_s_;
  double jump_back_s_;
  std::array<bool, kKinds> active_;
  std::array<std::deque<Event>, kKinds> queues_;
  std::array<std::optional<double>, kKinds> newest_s_;
  // Per stream: the events in a row since it stepped back, and the last one's stamp.
  std::array<int, kKinds> behind_count_{};
  std::array<double, kKinds> behind_last_s_{};
};

}  // namespace ddslam::fastslam
