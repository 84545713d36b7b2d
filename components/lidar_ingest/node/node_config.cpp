// The one place the lidar_ingest parameters are read from configuration.
#include "node_config.hpp"

#include "common/component.hpp"
#include "lidar_ingest/serial_port.hpp"

namespace ddslam::lidar_ingest {

NodeConfig LoadNodeConfig(const ConfigTree& tree) {
  NodeConfig c;
  const ConfigSection s(tree, "lidar_ingest");
  std::string source = "topic";
  s.Get("source", source);
  if (source.rfind("lds01:", 0) == 0 && source.size() > 6) {
    c.source = NodeConfig::Source::kLds01;
    c.serial_device = source.substr(6);
  } else if (source.rfind("scip2:", 0) == 0 && source.size() > 6) {
    c.source = NodeConfig::Source::kScip2;
    c.serial_device = source.substr(6);
  } else if (source != "topic") {
    s.Fail("source",
           "expected 'topic', 'lds01:DEVICE' or 'scip2:DEVICE' (e.g. lds01:/dev/ttyUSB0), got '" + source + "'");
  }
  const ConfigSection scip = s.Sub("scip2");
  scip.GetInt("first_step", c.scip2.first_step, 0, 100000);
  scip.GetInt("last_step", c.scip2.last_step, 0, 100000);
  scip.GetInt("front_step", c.scip2.front_step, 0, 100000);
  scip.GetInt("steps_per_turn", c.scip2.steps_per_turn, 1, 100000);
  scip.Get("scan_period_s", c.scip2.scan_period_s, 0.001, 10.0);
  scip.Get("range_min_m", c.scip2.range_min_m, 0.0, 100.0);
  scip.Get("range_max_m", c.scip2.range_max_m, 0.01, 1000.0);
  if (c.scip2.last_step < c.scip2.first_step || c.scip2.last_step > 9999) {
    scip.Fail("last_step", "must be in [first_step, 9999]");
  }
  if (c.scip2.range_max_m <= c.scip2.range_min_m) scip.Fail("range_max_m", "must be greater than range_min_m");
  s.GetInt("serial_baud", c.serial_baud, 1, 4000000);
  if (!IsSupportedBaud(c.serial_baud)) {
    s.Fail("serial_baud", "not a termios baud rate (9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600)");
  }
  s.Get("reconnect_period_s", c.reconnect_period_s, 0.01, 3600.0);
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
  const ConfigSection timing = s.Sub("beam_timing");
  timing.Get("sweep_s", c.beam_timing.sweep_s, 0.0, 1.0);
  timing.Get("reverse_chronological", c.beam_timing.reverse_chronological);
  timing.Get("stamped_at_last_beam", c.beam_timing.stamped_at_last_beam);
  timing.GetEnum("driver", c.beam_timing.driver,
                 {{"declared", BeamTimingDriver::kDeclared},
                  {"lds01_ros2", BeamTimingDriver::kLds01Ros2},
                  {"auto", BeamTimingDriver::kAuto}});
  if (c.beam_timing.driver != BeamTimingDriver::kDeclared && c.beam_timing.Rewrites()) {
    timing.Fail("driver",
                "names a driver's timing: sweep_s, reverse_chronological and stamped_at_last_beam must be left unset");
  }
  if (c.filter.crop_angle_min_rad >= c.filter.crop_angle_max_rad) {
    s.Fail("crop_angle_max_rad", "must be greater than crop_angle_min_rad");
  }
  return c;
}

}  // namespace ddslam::lidar_ingest
