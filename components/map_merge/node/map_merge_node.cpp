// The map_merge process (see map_merge_node.hpp).
#include "map_merge_node.hpp"

#include <cmath>
#include <fstream>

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
      tf_pub_(node.CreatePublisher<tf2_msgs::msg::dds_::TFMessage_>(config.tf_topic, QosProfile::kState)) {
  for (size_t i = 0; i < config.robots.size(); ++i) {
    const std::string ns = transport::NormalizeNamespace(config.robots[i]);
    maps_.push_back({ns.substr(1), {}});
    robot_frames_.push_back(transport::NamespacedFrame(ns, config.robot_map_frame));
    const std::string topic = transport::ResolveTopicName(ns, config.robot_landmark_topic);
    node.Subscribe<ddslam_msgs::msg::dds_::LandmarkMap_>(
        topic, QosProfile::kLatched,
        [this, i](const ddslam_msgs::msg::dds_::LandmarkMap_& m, const transport::MessageInfo&) { OnRobotMap(i, m); });
    LogInfo(maps_.back().robot, ": landmarks from ", topic, ", frame ", robot_frames_.back());
  }
  said_aligned_.assign(maps_.size(), false);
  LogInfo("merging ", maps_.size(), " robots' landmark maps -> ", map_pub_->topic(), " (frame ", config.map_frame,
          "), ", config.map_frame, " -> robotN/", config.robot_map_frame, " on ", tf_pub_->topic());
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
    bad_input_.Warn(maps_[robot].robot, ": dropped ", dropped,
                    " landmarks not finite or without a positive covariance");
  }
  maps_[robot].landmarks = std::move(landmarks);
  stamp_s_ = std::max(stamp_s_, msgs::ToSeconds(msg.header().stamp()));
  ++maps_received_;
  merged_ = MergeLandmarkMaps(maps_, config_.alignment);
  SayWhatChanged();
  Publish();
}

void MapMergeNode::SayWhatChanged() {
  for (size_t i = 0; i < merged_.alignments.size(); ++i) {
    const RobotAlignment& a = merged_.alignments[i];
    if (a.aligned == said_aligned_[i]) continue;
    said_aligned_[i] = a.aligned;
    if (a.aligned) {
      LogInfo(a.robot, ": aligned (", a.inliers, " of ", a.shared, " shared landmarks agree, rms ", a.rms_m,
              " m): ", config_.map_frame, " -> ", robot_frames_[i], " = (", a.robot_in_merged.x_m, ", ",
              a.robot_in_merged.y_m, ", ", a.robot_in_merged.yaw_rad, ")");
    } else {
      LogWarn(a.robot, ": kept apart again: ", a.why_apart);
    }
  }
}

void MapMergeNode::Publish() {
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
  tf2_msgs::msg::dds_::TFMessage_ tf;
  for (size_t i = 0; i < merged_.alignments.size(); ++i) {
    const RobotAlignment& a = merged_.alignments[i];
    if (!a.aligned) continue;
    tf.transforms().push_back(
        msgs::ToTransform(msgs::ToTime(stamp_s_), config_.map_frame, robot_frames_[i], a.robot_in_merged));
  }
  if (!tf.transforms().empty()) tf_pub_->Publish(tf);
}

void MapMergeNode::Save() const {
  std::ofstream landmarks(config_.save_dir + "/landmarks.csv");
  landmarks << "id,x_m,y_m,cov_xx,cov_xy,cov_yy\n";
  for (const LandmarkEstimate& e : merged_.landmarks) {
    landmarks << e.id << "," << e.x_m << "," << e.y_m << "," << e.covariance_m2[0] << "," << e.covariance_m2[1] << ","
              << e.covariance_m2[3] << "\n";
  }
  std::ofstream alignments(config_.save_dir + "/alignments.csv");
  alignments << "robot,aligned,x_m,y_m,yaw_rad,sigma_x_m,sigma_y_m,sigma_yaw_rad,shared,inliers,rms_m,why_apart\n";
  for (const RobotAlignment& a : merged_.alignments) {
    alignments << a.robot << "," << (a.aligned ? 1 : 0) << "," << a.robot_in_merged.x_m << "," << a.robot_in_merged.y_m
               << "," << a.robot_in_merged.yaw_rad << "," << std::sqrt(a.covariance[0]) << ","
               << std::sqrt(a.covariance[4]) << "," << std::sqrt(a.covariance[8]) << "," << a.shared << "," << a.inliers
               << "," << a.rms_m << ",\"" << a.why_apart << "\"\n";
  }
  if (!landmarks || !alignments) LogError("cannot write the merged map to ", config_.save_dir);
}

void MapMergeNode::Finish() {
  size_t aligned = 0;
  for (const RobotAlignment& a : merged_.alignments) aligned += a.aligned ? 1 : 0;
  LogInfo("merged ", merged_.landmarks.size(), " landmarks from ", aligned, " of ", maps_.size(), " robots aligned (",
          maps_received_, " maps received)");
  for (const RobotAlignment& a : merged_.alignments) {
    if (!a.aligned) LogInfo(a.robot, ": apart: ", a.why_apart);
  }
  if (!config_.save_dir.empty()) Save();
}

}  // namespace ddslam::map_merge
