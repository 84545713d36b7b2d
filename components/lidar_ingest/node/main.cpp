// The lidar_ingest process: /scan_raw (a driver's or the replay's LaserScan) in, /scan out —
// validated, REP 117 special values, optional crop/downsample/clip — and the laser mounting pose on
// /tf_static (base_link -> laser), once, latched.
#include <limits>

#include "common/component.hpp"
#include "common/log.hpp"
#include "common/msg_conversions.hpp"
#include "lidar_ingest/scan_filter.hpp"
#include "sensor_msgs.h"
#include "tf2_msgs.h"
#include "transport/node.hpp"

namespace ddslam::lidar_ingest {
namespace {

using transport::QosProfile;

// Everything lidar_ingest reads from configuration (config/lidar_ingest.yaml).
struct NodeConfig {
  std::string input_topic = std::string(transport::topics::kScanRaw);
  std::string output_topic = std::string(transport::topics::kScan);
  std::string frame_id;  // empty: keep the input's
  std::string base_frame = "base_link";
  grid::Pose2 mount;  // laser pose on base_link
  ScanFilterConfig filter;
};

NodeConfig Load(const ConfigTree& tree) {
  NodeConfig c;
  const ConfigSection s(tree, "lidar_ingest");
  GetTopic(s, "input_topic", c.input_topic);
  GetTopic(s, "output_topic", c.output_topic);
  s.Get("frame_id", c.frame_id);
  s.Get("base_frame", c.base_frame);
  std::vector<double> mount = {0, 0, 0};
  s.Get("mount", mount, 3);
  c.mount = {mount[0], mount[1], mount[2]};
  s.Get("crop_angle_min_rad", c.filter.crop_angle_min_rad, -10.0, 10.0);
  s.Get("crop_angle_max_rad", c.filter.crop_angle_max_rad, -10.0, 10.0);
  s.GetInt("downsample", c.filter.downsample, 1, 1000);
  s.Get("clip_max_range_m", c.filter.clip_max_range_m, 0.0, 10000.0);
  if (c.filter.crop_angle_min_rad >= c.filter.crop_angle_max_rad) {
    s.Fail("crop_angle_max_rad", "must be greater than crop_angle_min_rad");
  }
  return c;
}

int Run(NodeConfig& config, ComponentContext& context) {
  transport::Node node(context.transport());
  context.OnStop([&node] { node.Stop(); });
  auto out = node.CreatePublisher<sensor_msgs::msg::dds_::LaserScan_>(config.output_topic, QosProfile::kSensor);
  auto tf_static =
      node.CreatePublisher<tf2_msgs::msg::dds_::TFMessage_>(transport::topics::kTfStatic, QosProfile::kLatched);
  RateLimitedLog bad_input;
  uint64_t forwarded = 0, dropped = 0;
  bool mount_published = false;
  node.Subscribe<sensor_msgs::msg::dds_::LaserScan_>(
      config.input_topic, QosProfile::kSensor, [&](const sensor_msgs::msg::dds_::LaserScan_& in, const auto&) {
        const std::string problem = msgs::CheckLaserScan(in);
        if (!problem.empty()) {
          ++dropped;
          bad_input.Warn(config.input_topic, ": dropped a scan: ", problem);
          return;
        }
        PlanarScan scan{in.angle_min(), in.angle_increment(), in.range_min(),
                        in.range_max(), in.ranges(),          in.intensities()};
        const PlanarScan filtered = FilterScan(scan, config.filter);
        if (filtered.ranges_m.empty()) {
          ++dropped;
          bad_input.Warn(config.input_topic, ": the crop leaves no beam of a scan from ", in.angle_min(), " to ",
                         in.angle_max(), " rad");
          return;
        }
        sensor_msgs::msg::dds_::LaserScan_ msg = in;
        if (!config.frame_id.empty()) msg.header().frame_id(config.frame_id);
        msg.angle_min(static_cast<float>(filtered.angle_min_rad));
        msg.angle_max(static_cast<float>(filtered.angle_max_rad()));
        msg.angle_increment(static_cast<float>(filtered.angle_increment_rad));
        msg.time_increment(in.time_increment() * static_cast<float>(config.filter.downsample));
        msg.range_max(static_cast<float>(filtered.range_max_m));
        msg.ranges(filtered.ranges_m);
        msg.intensities(filtered.intensities);
        if (!mount_published) {  // the mount, in the laser's own frame name, stamped with the first scan
          geometry_msgs::msg::dds_::TransformStamped_ t;
          t.header().stamp(in.header().stamp());
          t.header().frame_id(config.base_frame);
          t.child_frame_id(msg.header().frame_id());
          t.transform().translation().x(config.mount.x_m);
          t.transform().translation().y(config.mount.y_m);
          t.transform().rotation(msgs::QuaternionOfYaw(config.mount.yaw_rad));
          tf2_msgs::msg::dds_::TFMessage_ tf;
          tf.transforms().push_back(t);
          tf_static->Publish(tf);
          mount_published = true;
        }
        if (out->Publish(msg)) ++forwarded;
      });
  LogInfo("forwarding ", config.input_topic, " -> ", config.output_topic);
  node.Spin();
  // Lossless graphs: what has arrived is forwarded, and acknowledged, before leaving.
  while (node.SpinSome() > 0) {
  }
  out->WaitForAcknowledgments(std::chrono::seconds(30));
  LogInfo("forwarded ", forwarded, " scans, dropped ", dropped);
  return kExitOk;
}

}  // namespace
}  // namespace ddslam::lidar_ingest

int main(int argc, char** argv) {
  using ddslam::lidar_ingest::NodeConfig;
  return ddslam::RunComponent<NodeConfig>(
      argc, argv,
      {"lidar_ingest", "Validates and filters laser scans: /scan_raw -> /scan, mount on /tf_static.", "",
       ddslam::lidar_ingest::Load, ddslam::lidar_ingest::Run});
}
