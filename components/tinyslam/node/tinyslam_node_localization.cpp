// The tinyslam process in localization mode (see tinyslam_node.hpp): the fixed map from a file or
// /map, initial poses from config and /initialpose, each scan tracked by the Localizer.
#include <cmath>
#include <cstdio>

#include "common/topics.hpp"
#include "runtime/msg_conversions.hpp"
#include "runtime/node_runner.hpp"
#include "tinyslam_node.hpp"

namespace ddslam::tinyslam {

using transport::QosProfile;
namespace gm = geometry_msgs::msg::dds_;

namespace {
// At most this many scans wait for the map; older ones are dropped (counted as skipped).
constexpr size_t kMaxScansWaitingForMap = 1000;
}  // namespace

void TinySlamNode::SetUpLocalization(transport::Node& node) {
  state_ = LocalizationStateName(LocalizationState::kLost);
  LogInfo("localization mode: the map is not changed; checkpoints and resume are off (a restart relocalises)");
  node.Subscribe<gm::PoseWithCovarianceStamped_>(
      config_.initial_pose_topic, QosProfile::kState,
      [this](const gm::PoseWithCovarianceStamped_& m, const transport::MessageInfo&) { OnInitialPose(m); });
  if (!config_.localization_map_yaml.empty()) {
    grid::OccupancyMap map;
    try {
      map = grid::LoadMap(config_.localization_map_yaml);
    } catch (const grid::MapIoError& e) {
      throw InputError(std::string("tinyslam.localization.map_yaml: ") + e.what());
    }
    StartLocalization(map, config_.localization_map_yaml);
    return;
  }
  LogInfo("localization mode: waiting for the map on ", config_.localization_map_topic,
          " (map_server.load_map_yaml publishes one; or set tinyslam.localization.map_yaml)");
  node.Subscribe<nav_msgs::msg::dds_::OccupancyGrid_>(
      config_.localization_map_topic, QosProfile::kLatched,
      [this](const nav_msgs::msg::dds_::OccupancyGrid_& m, const transport::MessageInfo&) {
        OnMap(m);
        PublishCountersIfChanged();
      });
}

void TinySlamNode::OnMap(const nav_msgs::msg::dds_::OccupancyGrid_& msg) {
  std::string problem = msgs::CheckOccupancyGrid(msg);
  if (problem.empty() && msg.header().frame_id() != config_.map_frame) {
    problem = "it is in frame '" + msg.header().frame_id() + "' (tinyslam.map_frame is '" + config_.map_frame + "')";
  }
  if (!problem.empty()) {
    RefuseMap(msg, problem);
    return;
  }
  const grid::OccupancyMap map = msgs::ToOccupancyMap(msg);
  if (localization_map_ && localization_map_->data == map.data && localization_map_->width == map.width &&
      localization_map_->height == map.height && localization_map_->resolution_m == map.resolution_m &&
      localization_map_->origin.x_m == map.origin.x_m && localization_map_->origin.y_m == map.origin.y_m) {
    return;  // the same map again (map_server republishes it)
  }
  StartLocalization(map, config_.localization_map_topic);
}

void TinySlamNode::StartLocalization(const grid::OccupancyMap& map, const std::string& source) {
  TinySlamConfig core = config_.core;
  core.map.resolution_m = map.resolution_m;
  std::unique_ptr<Localizer> localizer;
  try {
    const int64_t cells = static_cast<int64_t>(map.width) * map.height;
    if (cells > core.localization.max_map_cells) {
      throw std::invalid_argument(std::to_string(map.width) + " x " + std::to_string(map.height) +
                                  " cells is more than tinyslam.localization.max_map_cells (" +
                                  std::to_string(core.localization.max_map_cells) + ")");
    }
    localizer = std::make_unique<Localizer>(
        core,
        MatchGridFromMap(map, core.map.unknown_match_value, core.localization.map_blur_sigma_cells * map.resolution_m));
  } catch (const std::invalid_argument& e) {
    if (source != config_.localization_map_topic)
      throw InputError(source + ": cannot localize on this map: " + e.what());
    LogWarn(source, ": dropped a map: ", e.what());
    return;
  }
  // A new map: the pose goes on from where it was, searched around; otherwise the configured one.
  if (localizer_ && localizer_->state() != LocalizationState::kLost) {
    localizer->SetInitialPose(localizer_->pose(), Eigen::Matrix3d::Zero());
  } else if (config_.localization_initial_pose) {
    localizer->SetInitialPose(*config_.localization_initial_pose, Eigen::Matrix3d::Zero());
  }
  localizer_ = std::move(localizer);
  localization_map_ = map;
  state_ = LocalizationStateName(localizer_->state());
  LogInfo("localizing on ", source, ": ", map.width, " x ", map.height, " cells at ", map.resolution_m, " m, ",
          config_.localization_initial_pose ? "searched around the configured initial pose"
                                            : "searched over the whole map at the first scan");
  if (map_pub_) PublishMap();
  std::deque<ScanPairing::Pair> waiting = std::move(waiting_for_map_);
  waiting_for_map_.clear();
  for (const ScanPairing::Pair& pair : waiting) ProcessLocalized(pair);
}

// Maps are few and each refusal matters, so each is logged, but a map published again unchanged
// (same stamp and size) only once.
void TinySlamNode::RefuseMap(const nav_msgs::msg::dds_::OccupancyGrid_& msg, const std::string& problem) {
  const std::string key = std::to_string(msg.header().stamp().sec()) + "." +
                          std::to_string(msg.header().stamp().nanosec()) + " " + std::to_string(msg.info().width()) +
                          "x" + std::to_string(msg.info().height()) + " " + msg.header().frame_id();
  if (key == last_refused_map_) return;
  last_refused_map_ = key;
  LogWarn(config_.localization_map_topic, ": dropped a map: ", problem);
}

void TinySlamNode::OnInitialPose(const gm::PoseWithCovarianceStamped_& msg) {
  if (const std::string problem = msgs::CheckInitialPose(msg, config_.map_frame, "tinyslam.map_frame");
      !problem.empty()) {
    bad_input_.Warn(config_.initial_pose_topic, ": dropped an initial pose: ", problem);
    return;
  }
  const grid::Pose2 pose = msgs::ToPose2(msg.pose().pose());
  const Eigen::Matrix3d covariance =
      Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(msgs::PlanarCovariance(msg).data());
  LogInfo(config_.initial_pose_topic, ": initial pose (", pose.x_m, ", ", pose.y_m, ", ", pose.yaw_rad,
          "): searched around at the next scan");
  if (localizer_) {
    localizer_->SetInitialPose(pose, covariance);
  } else {
    config_.localization_initial_pose = pose;  // for the map when it comes
  }
}

namespace {
// A stamp in seconds with milliseconds, in full (a log's 9.76e+08 hides which scan it was).
std::string StampText(double stamp_s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", stamp_s);
  return text;
}
}  // namespace

void TinySlamNode::ProcessLocalized(const ScanPairing::Pair& pair) {
  if (!localizer_) {
    if (waiting_for_map_.size() >= kMaxScansWaitingForMap) {
      waiting_for_map_.pop_front();
      ++skipped_;
    }
    waiting_for_map_.push_back(pair);
    return;
  }
  const Scan& scan = pair.scan;
  const auto start = std::chrono::steady_clock::now();
  const Localizer::Update update = localizer_->AddScan(scan, pair.odom_pose, pair.sweep_motion);
  const double took_s = SecondsSince(start);
  if (!Count(update.accepted, update.rejection, took_s, scan.stamp_s)) return;
  const std::string state = LocalizationStateName(update.state);
  if (update.hypotheses > 1 && last_hypotheses_ == 0) {
    hypotheses_log_.Info("localization: the whole-map search at the scan of ", StampText(scan.stamp_s), " s fits ",
                         update.hypotheses, " places; lost until the scans tell them apart");
  }
  last_hypotheses_ = update.hypotheses;
  if (state != state_) {
    LogInfo("localization: ", state_, " -> ", state, " at the scan of ", StampText(scan.stamp_s), " s",
            update.localized ? ", pose (" + std::to_string(update.pose.x_m) + ", " + std::to_string(update.pose.y_m) +
                                   ", " + std::to_string(update.pose.yaw_rad) + ")"
                             : std::string());
    state_ = state;
  }
  const auto stamp = msgs::ToTime(scan.stamp_s);
  if (update.localized) {
    PublishPose(update.pose, update.covariance, stamp);
    tf_pub_->Publish(msgs::ToTfMessage(
        msgs::ToTransform(stamp, config_.map_frame, config_.odom_frame, grid::MapToOdom(update.pose, pair.odom_pose))));
    trajectory_.Append(scan.stamp_s, update.pose);
  }
  PublishStatus(stamp, took_s, update.match_score);
  if (!last_map_stamp_s_ || scan.stamp_s - *last_map_stamp_s_ >= config_.map_publish_period_s) {
    last_map_stamp_s_ = scan.stamp_s;
    PublishTrajectory(false);
  }
}

void TinySlamNode::RejectScansWaitingForMap() {
  if (waiting_for_map_.empty()) return;
  LogWarn(waiting_for_map_.size(), " scans not used: no map came on ", config_.localization_map_topic);
  rejected_ += waiting_for_map_.size();
  waiting_for_map_.clear();
}

}  // namespace ddslam::tinyslam
