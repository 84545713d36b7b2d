// A run's subscriptions (see run_collector.hpp).
#include "run/run_collector.hpp"

#include <algorithm>

#include "common/topics.hpp"
#include "ddslam_msgs.h"
#include "geometry_msgs.h"
#include "nav_msgs.h"
#include "runtime/msg_conversions.hpp"

namespace ddslam::run {

RunCollector::RunCollector(transport::Node& node, RunRecord& record, bool tinyslam, bool fastslam_grid)
    : record_(record), tinyslam_(tinyslam), fastslam_grid_(fastslam_grid) {
  SubscribeDrops(node);
  SubscribeBackend(node);
}

size_t RunCollector::DroppedUpstream() const {
  return tinyslam_ ? scans_dropped_ : odometry_dropped_ + frames_dropped_ + (fastslam_grid_ ? scans_dropped_ : 0);
}

void RunCollector::SubscribeDrops(transport::Node& node) {
  node.Subscribe<ddslam_msgs::msg::dds_::DetectorStatus_>(
      topics::kArucoStatus, transport::QosProfile::kState,
      [this](const ddslam_msgs::msg::dds_::DetectorStatus_& s, const transport::MessageInfo&) {
        frames_dropped_ = std::max(frames_dropped_, static_cast<size_t>(s.frames_dropped()));
      });
  for (const auto& [topic, count] : {std::pair{topics::kLidarIngestStatus, &scans_dropped_},
                                     std::pair{topics::kOdometryStatus, &odometry_dropped_}}) {
    size_t* dropped = count;
    node.Subscribe<ddslam_msgs::msg::dds_::FrontEndStatus_>(
        std::string(topic), transport::QosProfile::kState,
        [dropped](const ddslam_msgs::msg::dds_::FrontEndStatus_& s, const transport::MessageInfo&) {
          *dropped = std::max(*dropped, static_cast<size_t>(s.dropped_count()));
        });
  }
}

void RunCollector::SubscribeBackend(transport::Node& node) {
  // The odometry process's output, scored beside the dataset's own odometry (a gyro changes it).
  node.Subscribe<nav_msgs::msg::dds_::Odometry_>(
      topics::kOdom, transport::QosProfile::kLossless,
      [this](const nav_msgs::msg::dds_::Odometry_& m, const transport::MessageInfo&) {
        record_.odometry.push_back({msgs::ToSeconds(m.header().stamp()), msgs::ToPose2(m.pose().pose())});
      });
  node.Subscribe<geometry_msgs::msg::dds_::PoseWithCovarianceStamped_>(
      topics::kPose, transport::QosProfile::kLossless,
      [this](const geometry_msgs::msg::dds_::PoseWithCovarianceStamped_& p, const transport::MessageInfo&) {
        record_.trajectory.push_back({msgs::ToSeconds(p.header().stamp()), msgs::ToPose2(p.pose().pose())});
      });
  node.Subscribe<ddslam_msgs::msg::dds_::SlamStatus_>(
      topics::kSlamStatus, transport::QosProfile::kLossless,
      [this](const ddslam_msgs::msg::dds_::SlamStatus_& s, const transport::MessageInfo&) {
        if (s.update_time_s() > 0) record_.update_times_s.push_back(s.update_time_s());
        record_.processed = s.processed_count();
        record_.skipped = s.skipped_count();
        record_.rejected = s.rejected_count();
        events_ = static_cast<size_t>(s.processed_count()) + s.skipped_count() + s.rejected_count();
        waiting_ = s.waiting_count();
      });
  node.Subscribe<nav_msgs::msg::dds_::Path_>(
      topics::kTrajectory, transport::QosProfile::kState, [this](const nav_msgs::msg::dds_::Path_& m, const auto&) {
        final_path_.clear();
        for (const auto& p : m.poses()) {
          final_path_.push_back({msgs::ToSeconds(p.header().stamp()), msgs::ToPose2(p.pose())});
        }
      });
  node.Subscribe<nav_msgs::msg::dds_::OccupancyGrid_>(topics::kMap, transport::QosProfile::kLatched,
                                                      [this](const auto&, const auto&) { have_map_ = true; });
  node.Subscribe<ddslam_msgs::msg::dds_::LandmarkMap_>(topics::kLandmarkMap, transport::QosProfile::kLatched,
                                                       [this](const auto& m, const auto&) {
                                                         record_.landmarks.clear();
                                                         for (const auto& l : m.landmarks())
                                                           record_.landmarks[l.id()] = {l.x_m(), l.y_m()};
                                                       });
}

}  // namespace ddslam::run
