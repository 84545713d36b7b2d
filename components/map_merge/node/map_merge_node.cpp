// The map_merge process: its inputs, the landmark half, placements, outputs (see map_merge_node.hpp).
#include "map_merge_node.hpp"

#include <cmath>
#include <fstream>

#include "grid/map_io.hpp"
#include "runtime/msg_conversions.hpp"
#include "transport/topic_names.hpp"

namespace ddslam::map_merge {
namespace {

using transport::QosProfile;

// A landmark of a robot's map fit to merge: finite, with a positive-definite covariance.
bool Usable(const ddslam_msgs::msg::dds_::Landmark_& l) {
  const auto& c = l.covariance();
  for (double v : {l.x_m(), l.y_m(), c[0], c[1], c[2], c[3]}) {
    if (!std::isfinite(v)) return false;
  }
  return c[0] > 0 && c[3] > 0 && c[0] * c[3] - c[1] * c[2] > 0;
}

}  // namespace

MapMergeNode::MapMergeNode(const NodeConfig& config, transport::Node& node)
    : config_(config),
      map_pub_(node.CreatePublisher<ddslam_msgs::msg::dds_::LandmarkMap_>(config.output_topic, QosProfile::kLatched)),
      status_pub_(
          node.CreatePublisher<ddslam_msgs::msg::dds_::MapMergeStatus_>(config.status_topic, QosProfile::kLatched)),
      tf_pub_(node.CreatePublisher<tf2_msgs::msg::dds_::TFMessage_>(config.tf_topic, QosProfile::kState)) {
  if (config.merge_grids) {
    grid_pub_ =
        node.CreatePublisher<nav_msgs::msg::dds_::OccupancyGrid_>(config.grid_output_topic, QosProfile::kLatched);
  }
  for (size_t i = 0; i < config.robots.size(); ++i) {
    const std::string ns = transport::NormalizeNamespace(config.robots[i]);
    robots_.push_back(ns.substr(1));
    maps_.push_back({robots_.back(), {}});
    robot_frames_.push_back(transport::NamespacedFrame(ns, config.robot_map_frame));
    const std::string topic = transport::ResolveTopicName(ns, config.robot_landmark_topic);
    node.Subscribe<ddslam_msgs::msg::dds_::LandmarkMap_>(
        topic, QosProfile::kLatched,
        [this, i](const ddslam_msgs::msg::dds_::LandmarkMap_& m, const transport::MessageInfo&) { OnRobotMap(i, m); });
    std::string grid_topic = "(grids not merged)";
    if (config.merge_grids) {
      grid_topic = transport::ResolveTopicName(ns, config.robot_grid_topic);
      node.Subscribe<nav_msgs::msg::dds_::OccupancyGrid_>(
          grid_topic, QosProfile::kLatched,
          [this, i](const nav_msgs::msg::dds_::OccupancyGrid_& m, const transport::MessageInfo&) {
            OnRobotGrid(i, m);
          });
    }
    std::string sightings_topic = "(sightings not used)";
    if (config.use_sightings) {
      sightings_topic = transport::ResolveTopicName(ns, config.robot_sightings_topic);
      node.Subscribe<ddslam_msgs::msg::dds_::LandmarkObservationArray_>(
          sightings_topic, QosProfile::kLossless,
          [this, i](const ddslam_msgs::msg::dds_::LandmarkObservationArray_& m, const transport::MessageInfo&) {
            OnRobotSightings(i, m);
          });
      node.Subscribe<nav_msgs::msg::dds_::Path_>(
          transport::ResolveTopicName(ns, config.robot_trajectory_topic), QosProfile::kState,
          [this, i](const nav_msgs::msg::dds_::Path_& m, const transport::MessageInfo&) { OnRobotTrajectory(i, m); });
    }
    LogInfo(robots_.back(), ": landmarks from ", topic, ", grid from ", grid_topic, ", sightings from ",
            sightings_topic, ", frame ", robot_frames_.back());
  }
  grids_.resize(robots_.size());
  grid_placements_.resize(robots_.size());
  trajectories_.resize(robots_.size());
  sighting_alignments_.resize(robots_.size());
  placed_by_sightings_.assign(robots_.size(), false);
  said_.resize(robots_.size());
  node.AddTimer(std::chrono::nanoseconds(static_cast<int64_t>(config.update_period_s * 1e9)), [this] { MergeNow(); });
  LogInfo("merging ", robots_.size(), " robots' maps -> ", map_pub_->topic(),
          grid_pub_ ? " and " + grid_pub_->topic() : std::string(), " (frame ", config.map_frame, "), ",
          config.map_frame, " -> robotN/", config.robot_map_frame, " on ", tf_pub_->topic(), ", status on ",
          status_pub_->topic());
}

void MapMergeNode::OnRobotMap(size_t robot, const ddslam_msgs::msg::dds_::LandmarkMap_& msg) {
  std::vector<LandmarkEstimate> landmarks;
  size_t dropped = 0;
  for (const auto& l : msg.landmarks()) {
    if (!Usable(l)) {
      ++dropped;
      continue;
    }
    LandmarkEstimate e;
    e.id = l.id();
    e.x_m = l.x_m();
    e.y_m = l.y_m();
    for (int k = 0; k < 4; ++k) e.covariance_m2[k] = l.covariance()[static_cast<size_t>(k)];
    e.observations = l.observation_count();
    landmarks.push_back(e);
  }
  if (dropped > 0) {
    bad_input_.Warn(robots_[robot], ": dropped ", dropped, " landmarks not finite or without a positive covariance");
  }
  maps_[robot].landmarks = std::move(landmarks);
  stamp_s_ = std::max(stamp_s_, msgs::ToSeconds(msg.header().stamp()));
  ++maps_received_;
  merged_ = MergeLandmarkMaps(maps_, config_.alignment);
  sightings_changed_ = grids_changed_ = true;  // both are placed against the robots the landmarks place
  PublishLandmarks();
  PublishPlacements();
}

std::vector<Placement> MapMergeNode::Placements(bool with_grids) const {
  std::vector<Placement> out(robots_.size());
  for (size_t i = 0; i < out.size(); ++i) {
    if (i < merged_.alignments.size() && merged_.alignments[i].aligned) {
      const RobotAlignment& a = merged_.alignments[i];
      out[i] = {true, a.robot_in_merged, "landmarks", static_cast<double>(a.inliers), ""};
    } else if (placed_by_sightings_[i]) {
      const RobotAlignment& a = sighting_alignments_[i];
      out[i] = {true, a.robot_in_merged, "sightings", static_cast<double>(a.inliers), ""};
    } else if (!with_grids) {
      continue;
    } else if (grid_placements_[i].placed) {
      out[i] = grid_placements_[i];
    } else {
      out[i].why_apart = grid_placements_[i].why_apart;
      if (!sighting_alignments_[i].why_apart.empty()) {
        out[i].why_apart = "sightings: " + sighting_alignments_[i].why_apart +
                           (out[i].why_apart.empty() ? "" : "; grid: " + out[i].why_apart);
      }
      if (i < merged_.alignments.size() && !maps_[i].landmarks.empty()) {
        out[i].why_apart =
            "landmarks: " + merged_.alignments[i].why_apart + (out[i].why_apart.empty() ? "" : "; " + out[i].why_apart);
      }
      if (out[i].why_apart.empty()) out[i].why_apart = "no map yet";
    }
  }
  return out;
}

void MapMergeNode::SayWhatChanged(const std::vector<Placement>& placements) {
  for (size_t i = 0; i < placements.size(); ++i) {
    const Placement& p = placements[i];
    if (p.source == said_[i]) continue;
    said_[i] = p.source;
    if (p.placed) {
      LogInfo(robots_[i], ": placed by its ", p.source, " (support ", p.support, "): ", config_.map_frame, " -> ",
              robot_frames_[i], " = (", p.in_merged.x_m, ", ", p.in_merged.y_m, ", ", p.in_merged.yaw_rad, ")");
    } else {
      LogWarn(robots_[i], ": kept apart again: ", p.why_apart);
    }
  }
}

void MapMergeNode::PublishLandmarks() {
  ddslam_msgs::msg::dds_::LandmarkMap_ out;
  out.header().stamp(msgs::ToTime(stamp_s_));
  out.header().frame_id(config_.map_frame);
  for (const LandmarkEstimate& e : merged_.landmarks) {
    ddslam_msgs::msg::dds_::Landmark_ l;
    l.id(e.id);
    l.x_m(e.x_m);
    l.y_m(e.y_m);
    for (int k = 0; k < 4; ++k) l.covariance()[static_cast<size_t>(k)] = e.covariance_m2[k];
    l.observation_count(e.observations);
    out.landmarks().push_back(l);
  }
  map_pub_->Publish(out);
}

void MapMergeNode::PublishPlacements() {
  const std::vector<Placement> placements = Placements();
  SayWhatChanged(placements);
  const auto stamp = msgs::ToTime(stamp_s_);
  tf2_msgs::msg::dds_::TFMessage_ tf;
  ddslam_msgs::msg::dds_::MapMergeStatus_ status;
  status.header().stamp(stamp);
  status.header().frame_id(config_.map_frame);
  for (size_t i = 0; i < placements.size(); ++i) {
    const Placement& p = placements[i];
    if (p.placed) tf.transforms().push_back(msgs::ToTransform(stamp, config_.map_frame, robot_frames_[i], p.in_merged));
    ddslam_msgs::msg::dds_::RobotAlignment_ r;
    r.robot(robots_[i]);
    r.aligned(p.placed);
    r.source(p.source);
    r.x_m(p.in_merged.x_m);
    r.y_m(p.in_merged.y_m);
    r.yaw_rad(p.in_merged.yaw_rad);
    r.support(p.support);
    r.why_apart(p.why_apart);
    status.robots().push_back(r);
  }
  status.merged_landmarks(static_cast<uint32_t>(merged_.landmarks.size()));
  status.landmark_maps_received(static_cast<uint32_t>(maps_received_));
  status.grids_received(static_cast<uint32_t>(grids_received_));
  status.grid_searches(static_cast<uint32_t>(grid_searches_));
  if (!tf.transforms().empty()) tf_pub_->Publish(tf);
  status_pub_->Publish(status);
}

void MapMergeNode::Save() const {
  std::ofstream landmarks(config_.save_dir + "/landmarks.csv");
  landmarks << "id,x_m,y_m,cov_xx,cov_xy,cov_yy\n";
  for (const LandmarkEstimate& e : merged_.landmarks) {
    landmarks << e.id << "," << e.x_m << "," << e.y_m << "," << e.covariance_m2[0] << "," << e.covariance_m2[1] << ","
              << e.covariance_m2[3] << "\n";
  }
  std::ofstream alignments(config_.save_dir + "/alignments.csv");
  alignments << "robot,aligned,x_m,y_m,yaw_rad,sigma_x_m,sigma_y_m,sigma_yaw_rad,shared,inliers,rms_m,source,support,"
                "by_sightings,sightings_x_m,sightings_y_m,sightings_yaw_rad,sightings,sightings_inliers,why_apart\n";
  const std::vector<Placement> placements = Placements();
  for (size_t i = 0; i < placements.size(); ++i) {
    const Placement& p = placements[i];
    const RobotAlignment a = i < merged_.alignments.size() ? merged_.alignments[i] : RobotAlignment{};
    const bool by_landmarks = p.source == "landmarks";
    alignments << robots_[i] << "," << (p.placed ? 1 : 0) << "," << p.in_merged.x_m << "," << p.in_merged.y_m << ","
               << p.in_merged.yaw_rad << "," << (by_landmarks ? std::sqrt(a.covariance[0]) : 0.0) << ","
               << (by_landmarks ? std::sqrt(a.covariance[4]) : 0.0) << ","
               << (by_landmarks ? std::sqrt(a.covariance[8]) : 0.0) << "," << a.shared << "," << a.inliers << ","
               << a.rms_m << "," << p.source << "," << p.support << ",";
    const RobotAlignment& s = sighting_alignments_[i];
    alignments << (s.aligned ? 1 : 0) << "," << s.robot_in_merged.x_m << "," << s.robot_in_merged.y_m << ","
               << s.robot_in_merged.yaw_rad << "," << s.shared << "," << s.inliers << ",\"" << p.why_apart << "\"\n";
  }
  if (!landmarks || !alignments) LogError("cannot write the merged map to ", config_.save_dir);
  if (merged_grid_.width > 0) {
    try {
      grid::SaveMap(merged_grid_, config_.save_dir + "/map");
    } catch (const std::exception& e) {
      LogError("cannot write the merged grid to ", config_.save_dir, ": ", e.what());
    }
  }
}

void MapMergeNode::Finish() {
  sightings_changed_ = grids_changed_ = true;  // whatever came last
  MergeNow();
  const std::vector<Placement> placements = Placements();
  size_t placed = 0;
  for (const Placement& p : placements) placed += p.placed ? 1 : 0;
  LogInfo("merged ", merged_.landmarks.size(), " landmarks and a ", merged_grid_.width, " x ", merged_grid_.height,
          " grid; ", placed, " of ", robots_.size(), " robots placed (", maps_received_, " landmark maps, ",
          grids_received_, " grids, ", sightings_.size(), " sightings of robots received, ", grid_searches_,
          " whole-map searches)");
  if (unknown_robot_sightings_ > 0) {
    LogInfo(unknown_robot_sightings_, " sightings of robots not in map_merge.robots were not used");
  }
  for (size_t i = 0; i < robots_.size(); ++i) {
    const RobotAlignment& s = sighting_alignments_[i];
    if (!s.aligned) continue;
    LogInfo(robots_[i], ": by sightings alone (", s.inliers, " of the ",
            std::min(s.shared, config_.sightings.max_pairs), " taken of ", s.shared, " agree): ", config_.map_frame,
            " -> ", robot_frames_[i], " = (", s.robot_in_merged.x_m, ", ", s.robot_in_merged.y_m, ", ",
            s.robot_in_merged.yaw_rad, ")");
  }
  for (size_t i = 0; i < placements.size(); ++i) {
    if (!placements[i].placed) LogInfo(robots_[i], ": apart: ", placements[i].why_apart);
  }
  if (!config_.save_dir.empty()) Save();
}

}  // namespace ddslam::map_merge
