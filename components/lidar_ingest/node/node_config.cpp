// The one place the lidar_ingest parameters are read from configuration.
#include "node_config.hpp"

#include "common/component.hpp"

namespace ddslam::lidar_ingest {

NodeConfig LoadNodeConfig(const ConfigTree& tree) {
  NodeConfig c;
  const ConfigSection s(tree, "lidar_ingest");
  GetTopic(s, "input_topic", c.input_topic);
  GetTopic(s, "output_topic", c.output_topic);
  s.Get("frame_id", c.frame_id);
  s.Get("base_frame", c.base_frame);
  s.Get("publish_mount", c.publish_mount);
  GetPose2(s, "mount", c.mount);
  s.Get("crop_angle_min_rad", c.filter.crop_angle_min_rad, -10.0, 10.0);
  s.Get("crop_angle_max_rad", c.filter.crop_angle_max_rad, -10.0, 10.0);
  s.GetInt("downsample", c.filter.downsample, 1, 1000);
  s.Get("clip_max_range_m", c.filter.clip_max_range_m, 0.0, 10000.0);
  if (c.filter.crop_angle_min_rad >= c.filter.crop_angle_max_rad) {
    s.Fail("crop_angle_max_rad", "must be greater than crop_angle_min_rad");
  }
  return c;
}

}  // namespace ddslam::lidar_ingest
