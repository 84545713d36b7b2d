// The lidar_ingest process's keys: the source (a topic or a serial lidar), the mount, the filter and
// the driver's beam timing.
#include "node_config.hpp"

#include "common/key_loader.hpp"
#include "lidar_ingest/serial_port.hpp"
#include "runtime/component.hpp"

namespace ddslam::lidar_ingest {

const ProcessInfo<NodeConfig> kProcess{"lidar_ingest",
                                       "Validates and filters laser scans: /scan_raw -> /scan, mount on /tf_static.",
                                       &LoadNodeConfig, &NodeKeys};

namespace {

using keys::Range;

const keys::KeySet<Scip2Config>& Scip2Keys() {
  using S = Scip2Config;
  static const auto keys =
      keys::KeySet<S>()
          .Number("first_step", &S::first_step, Range::Closed(0, 100000), "", "The first step asked for.")
          .Number("last_step", &S::last_step, Range::Closed(0, 9999), "", "The last step asked for.")
          .Number("front_step", &S::front_step, Range::Closed(0, 100000), "", "The step pointing forward.")
          .Number("steps_per_turn", &S::steps_per_turn, Range::Closed(1, 100000), "", "Steps in a full turn.")
          .Number("scan_period_s", &S::scan_period_s, Range::Closed(0.001, 10.0), "s", "One turn of the mirror.")
          .Number("range_min_m", &S::range_min_m, Range::Closed(0.0, 100.0), "m", "Shorter values are error codes.")
          .Number("range_max_m", &S::range_max_m, Range::Closed(0.01, 1000.0), "m", "The sensor's longest range.")
          .Require("last_step", "must be in [first_step, 9999]", [](const S& s) { return s.last_step >= s.first_step; })
          .Require("range_max_m", "must be greater than range_min_m",
                   [](const S& s) { return s.range_max_m > s.range_min_m; });
  return keys;
}

const keys::KeySet<BeamTimingConfig>& BeamTimingKeys() {
  using B = BeamTimingConfig;
  static const auto keys =
      keys::KeySet<B>()
          .Choice("driver", &B::driver,
                  {{"declared", BeamTimingDriver::kDeclared},
                   {"lds01_ros2", BeamTimingDriver::kLds01Ros2},
                   {"auto", BeamTimingDriver::kAuto}},
                  "declared: the keys below; lds01_ros2: the LDS-01's ROS 2 driver; auto: that driver when a scan "
                  "is declared as it declares them.")
          .Number("sweep_s", &B::sweep_s, Range::Closed(0.0, 1.0), "s",
                  "> 0: the first beam to the last takes this long, whatever time_increment says.")
          .Flag("reverse_chronological", &B::reverse_chronological,
                "The array runs backwards in time (its last beam was measured first).")
          .Flag("stamped_at_last_beam", &B::stamped_at_last_beam, "The stamp is the last beam's time, not the first's.")
          .Require(
              "driver",
              "names a driver's timing: sweep_s, reverse_chronological and stamped_at_last_beam must be left unset",
              [](const B& b) { return b.driver == BeamTimingDriver::kDeclared || !b.Rewrites(); });
  return keys;
}

const keys::KeySet<ScanFilterConfig>& FilterKeys() {
  using F = ScanFilterConfig;
  static const auto keys =
      keys::KeySet<F>()
          .Number("crop_angle_min_rad", &F::crop_angle_min_rad, Range::Closed(-10.0, 10.0), "rad",
                  "Beams pointing between this and crop_angle_max_rad (wrapped to -pi..pi) are kept.")
          .Number("crop_angle_max_rad", &F::crop_angle_max_rad, Range::Closed(-10.0, 10.0), "rad",
                  "... (the defaults keep every beam of any layout).")
          .Number("downsample", &F::downsample, Range::Closed(1, 1000), "", "Keep every n-th beam.")
          .Number("clip_max_range_m", &F::clip_max_range_m, Range::Closed(0.0, 10000.0), "m",
                  "> 0: returns beyond this become +Inf.")
          .Require("crop_angle_max_rad", "must be greater than crop_angle_min_rad",
                   [](const F& f) { return f.crop_angle_max_rad > f.crop_angle_min_rad; });
  return keys;
}

const keys::KeySet<CloudSliceConfig>& SliceKeys() {
  using C = CloudSliceConfig;
  static const auto keys =
      keys::KeySet<C>()
          .Number("min_height_m", &C::min_height_m, Range::Closed(-100.0, 100.0), "m",
                  "The band of the cloud kept: heights above base_frame from this ...")
          .Number("max_height_m", &C::max_height_m, Range::Closed(-100.0, 100.0), "m", "... to this.")
          .Number("angle_min_rad", &C::angle_min_rad, Range::Closed(-3.2, 3.2), "rad",
                  "The scan's first beam, seen from the sensor.")
          .Number("angle_max_rad", &C::angle_max_rad, Range::Closed(-3.2, 3.2), "rad", "Its last beam at most.")
          .Number("angle_increment_rad", &C::angle_increment_rad, Range::Closed(1e-4, 1.0), "rad",
                  "Between beams: the scan's angular resolution.")
          .Number("range_min_m", &C::range_min_m, Range::Closed(0.0, 1000.0), "m",
                  "Points nearer than this (horizontally) are left out ...")
          .Number("range_max_m", &C::range_max_m, Range::Closed(0.01, 10000.0), "m", "... and farther than this.")
          .Require("max_height_m", "must be greater than min_height_m",
                   [](const C& c) { return c.max_height_m > c.min_height_m; })
          .Require("angle_max_rad", "must be greater than angle_min_rad",
                   [](const C& c) { return c.angle_max_rad > c.angle_min_rad; })
          .Require("range_max_m", "must be greater than range_min_m",
                   [](const C& c) { return c.range_max_m > c.range_min_m; });
  return keys;
}

const keys::KeySet<CloudSourceConfig>& CloudKeys() {
  using C = CloudSourceConfig;
  static const auto keys =
      keys::KeySet<C>()
          .Text("topic", &C::topic, "A cloud source's sensor_msgs/PointCloud2.", TopicKind())
          .Include(&C::slice, SliceKeys())
          .Number("height_m", &C::height_m, Range::Closed(-100.0, 100.0), "m",
                  "The sensor's height on base_frame (its x, y, yaw: mount).")
          .Number("roll_rad", &C::roll_rad, Range::Closed(-3.2, 3.2), "rad", "The sensor's roll.")
          .Number("pitch_rad", &C::pitch_rad, Range::Closed(-3.2, 3.2), "rad", "The sensor's pitch.")
          .Flag("use_tf_static_mount", &C::use_tf_static_mount,
                "The sensor's mount from /tf_static (base_frame -> the cloud's frame, composed in 3D) when there; "
                "else mount, height_m, roll_rad, pitch_rad.")
          .Number("mount_wait_s", &C::mount_wait_s, Range::Closed(0.0, 60.0), "s",
                  "The first clouds wait at most this long (wall clock) for their mount on /tf_static.");
  return keys;
}

// `source`: topic | cloud | lds01:DEVICE | scip2:DEVICE.
void ReadSource(NodeConfig& c, const keys::Reader& reader, const std::string& key) {
  if (!reader.Has(key)) return;
  std::string source;
  reader.Read(key, source);
  c.serial_device.clear();
  if (source.rfind("lds01:", 0) == 0 && source.size() > 6) {
    c.source = NodeConfig::Source::kLds01;
    c.serial_device = source.substr(6);
  } else if (source.rfind("scip2:", 0) == 0 && source.size() > 6) {
    c.source = NodeConfig::Source::kScip2;
    c.serial_device = source.substr(6);
  } else if (source == "topic") {
    c.source = NodeConfig::Source::kTopic;
  } else if (source == "cloud") {
    c.source = NodeConfig::Source::kCloud;
  } else {
    reader.Fail(key, "expected 'topic', 'cloud', 'lds01:DEVICE' or 'scip2:DEVICE' (e.g. lds01:/dev/ttyUSB0), got '" +
                         source + "'");
  }
}

std::string ShowSource(const NodeConfig& c) {
  switch (c.source) {
    case NodeConfig::Source::kLds01: return "\"lds01:" + c.serial_device + "\"";
    case NodeConfig::Source::kScip2: return "\"scip2:" + c.serial_device + "\"";
    case NodeConfig::Source::kCloud: return "\"cloud\"";
    case NodeConfig::Source::kTopic: break;
  }
  return "\"topic\"";
}

}  // namespace

const keys::KeySet<NodeConfig>& NodeKeys() {
  using N = NodeConfig;
  static const auto keys =
      keys::KeySet<N>()
          .Custom({"source", "text", "", "", "topic | cloud | lds01:DEVICE | scip2:DEVICE",
                   "topic: input_topic; cloud: a 3D lidar's cloud.topic, sliced; lds01:DEVICE: a TurtleBot3 LDS-01; "
                   "scip2:DEVICE: a Hokuyo URG."},
                  ReadSource, ShowSource)
          .Number("serial_baud", &N::serial_baud, Range::Closed(1, 4000000), "",
                  "A serial source's baud rate (a URG on USB ignores it; on RS-232 it is 19200..115200).")
          .Section("scip2", &N::scip2, Scip2Keys())
          .Number("reconnect_period_s", &N::reconnect_period_s, Range::Closed(0.01, 3600.0), "s",
                  "An absent or unplugged serial device is retried this often.")
          .Text("input_topic", &N::input_topic, "A topic source's sensor_msgs/LaserScan.", TopicKind())
          .Text("output_topic", &N::output_topic, "The filtered scans.", TopicKind())
          .Text("frame_id", &N::frame_id, "The scans' frame (\"\": keep the driver's; a serial source: laser).",
                OptionalFrameKind())
          .Text("base_frame", &N::base_frame, "The robot's frame.", FrameKind())
          .Flag("publish_mount", &N::publish_mount,
                "Publish base_frame -> the scan's frame on /tf_static (false: another node does).")
          .Pose("mount", &N::mount, "The laser on base_frame.")
          .Include(&N::filter, FilterKeys())
          .Section("cloud", &N::cloud, CloudKeys())
          .Section("beam_timing", &N::beam_timing, BeamTimingKeys())
          .Require("serial_baud", "not a termios baud rate (9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600)",
                   [](const N& c) { return IsSupportedBaud(c.serial_baud); });
  return keys;
}

NodeConfig LoadNodeConfig(const ConfigTree& tree) { return LoadKeys(NodeKeys(), tree, "lidar_ingest"); }

}  // namespace ddslam::lidar_ingest
