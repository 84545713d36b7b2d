// The replay's keys, declared once (see replay_config.hpp).
#include "replay/replay_config.hpp"

#include <cmath>
#include <cstdlib>

#include "transport/topic_names.hpp"

namespace ddslam::replay {
namespace {

using keys::Range;

// "a,b,c" split at the commas (empty parts dropped).
std::vector<std::string> SplitCommas(const std::string& text) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = std::min(text.find(',', start), text.size());
    if (comma > start) parts.push_back(text.substr(start, comma - start));
    start = comma + 1;
  }
  return parts;
}

// `rate`: a number > 0 (1 = real time) or `lossless`.
void ReadRate(ReplayConfig& c, const keys::Reader& reader, const std::string& key) {
  if (!reader.Has(key)) return;
  std::string text;
  reader.Read(key, text);
  if (text == "lossless") {
    c.lossless = true;
    return;
  }
  char* end = nullptr;
  const double rate = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !(rate > 0) || !std::isfinite(rate)) {
    reader.Fail(key, "expected a number > 0 (1 = real time) or lossless, got '" + text + "'");
  }
  c.rate = rate;
}

// `laser_mount`: `dataset` (the format's own) or X,Y,YAW.
void ReadLaserMount(ReplayConfig& c, const keys::Reader& reader, const std::string& key) {
  if (!reader.Has(key)) return;
  std::string text;
  reader.Read(key, text);
  if (text == "dataset" || text.empty()) {
    c.laser_mount.reset();
    return;
  }
  const std::vector<std::string> parts = SplitCommas(text);
  std::vector<double> values;
  bool numbers = true;
  for (const std::string& part : parts) {
    char* end = nullptr;
    values.push_back(std::strtod(part.c_str(), &end));
    numbers = numbers && end != part.c_str() && *end == '\0' && std::isfinite(values.back());
  }
  if (!numbers || values.size() != 3)
    reader.Fail(key, "'" + text + "' is not X,Y,YAW (metres, metres, radians) or dataset");
  c.laser_mount = grid::Pose2{values[0], values[1], values[2]};
}

std::string ShowLaserMount(const ReplayConfig& c) {
  if (!c.laser_mount) return "\"dataset\"";
  return "\"" + keys::FormatNumber(c.laser_mount->x_m) + "," + keys::FormatNumber(c.laser_mount->y_m) + "," +
         keys::FormatNumber(c.laser_mount->yaw_rad) + "\"";
}

std::optional<std::string> NotAWaitList(const std::string& text) {
  if (text == "all") return std::nullopt;
  const std::vector<std::string> topics = SplitCommas(text);
  if (topics.empty()) return std::string("expected 'all' or topic names separated by commas");
  for (const std::string& topic : topics) {
    try {
      transport::ResolveTopicName("", topic);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
  }
  return std::nullopt;
}

// A bag's topic given as `auto` means: chosen by type.
void AutoIsByType(ReplayConfig& c) {
  for (std::string* topic : {&c.scan_topic, &c.odom_topic, &c.image_topic}) {
    if (*topic == "auto") topic->clear();
  }
}

}  // namespace

std::vector<std::string> ReplayConfig::WaitForTopics() const {
  return wait_for == "all" ? std::vector<std::string>{} : SplitCommas(wait_for);
}

const keys::KeySet<ReplayConfig>& ReplayKeys() {
  using R = ReplayConfig;
  static const auto keys =
      keys::KeySet<R>()
          .Text("dataset", &R::dataset,
                "A CARMEN or CoreSLAM log, an MRCLAM directory, a world, a rosbag2 bag, an image folder or a video.")
          .Custom({"rate", "number or lossless", "", "", "> 0 | lossless",
                   "1: real time, paced by the stamps; lossless: as fast as the slowest lossless subscriber takes."},
                  ReadRate,
                  [](const R& c) { return c.lossless ? std::string("lossless") : keys::FormatNumber(c.rate); })
          .Flag("lossless", &R::lossless, "The same as rate: lossless.")
          .Number("start_s", &R::start_s, Range::AtLeast(0.0), "s", "Skip this much of the data's time.")
          .Number("duration_s", &R::duration_s, Range::AtLeast(0.0), "s", "Then send this much (0: to the end).")
          .Number("clock_start_unix_s", &R::clock_start_unix_s, Range::AtLeast(0.0), "s",
                  "Paced: the wall-clock time (Unix seconds) the stamp clock_origin_s goes out at, so replays started "
                  "apart send in one stamp order (0: paced from the replay's own start).")
          .Number("clock_origin_s", &R::clock_origin_s, Range::AtLeast(0.0), "s",
                  "Paced on one clock: the data's stamp sent at clock_start_unix_s.")
          .Flag("quiet", &R::quiet, "No progress line.")
          .Choice("bad_lines", &R::skip_bad_lines, {{"stop", false}, {"skip", true}},
                  "A malformed dataset line: stop at it, or skip and count it.")
          .Number("wait_subscribers", &R::wait_subscribers, Range::Closed(-1, 1000), "",
                  "Subscribers each waited-for topic needs before the first sample (-1: 1 when lossless, else 0).")
          .Number("wait_s", &R::wait_s, Range::AtLeast(0.0), "s", "How long to wait for them.")
          .Text("format", &R::format, "auto (detected) | carmen | coreslam | mrclam | simulation | rosbag2.")
          .Number("robot", &R::robot, Range::Closed(1, 1000), "", "MRCLAM: which robot (single-robot formats: 1).")
          .Flag("file_order", &R::file_order,
                "CARMEN and CoreSLAM logs as logged, out-of-order stamps and all (else sorted when read).")
          .Text("wait_for", &R::wait_for,
                "Topics whose subscribers are waited for: all, or a,/b (relative names in the namespace).",
                {"topics", NotAWaitList})
          .Number("synthetic_scan_period_s", &R::synthetic_scan_period_s, Range::Above(0.0), "s",
                  "CARMEN logs whose stamps are degenerate replay on this clock.")
          .Custom(
              {"laser_mount", "pose text", "", "m, m, rad", "dataset | X,Y,YAW",
               "CARMEN and CoreSLAM logs: the laser on base_link, published on /tf_static in place of the format's."},
              ReadLaserMount, ShowLaserMount)
          .Text("calibration", &R::calibration, "Image folders and videos: a calibration file for their camera_info.")
          .Flag("compressed", &R::compressed, "Image folders and videos: jpeg on /camera/image_raw/compressed.")
          .Number("image_rate_hz", &R::image_rate_hz, Range::Above(0.0), "Hz", "Image folders without a stamps file.")
          .Text("stamps_file", &R::stamps_file, "Image folders: one stamp (s) per image, or NAME STAMP lines.")
          .Text("scan_topic", &R::scan_topic, "rosbag2: the LaserScan topic (\"\" or auto: by type).")
          .Text("odom_topic", &R::odom_topic, "rosbag2: the Odometry topic (\"\" or auto: by type, else /tf).")
          .Text("image_topic", &R::image_topic,
                "rosbag2: the camera topic (\"\" or auto: Image, else CompressedImage).")
          .Flag("withhold_odometry", &R::withhold_odometry,
                "The dataset's odometry (poses, velocities, wheel ticks, a bag's Odometry) is not sent.")
          .Flag("withhold_imu", &R::withhold_imu,
                "The dataset's IMU samples (a world's imu, a bag's Imu) are not sent.")
          .Require("dataset", "required: the dataset to replay", [](const R& c) { return !c.dataset.empty(); })
          .Then(AutoIsByType);
  return keys;
}

keys::ComponentKeys DeclaredKeys() {
  return keys::Declare("replay", "Replay: a dataset or bag to topics, as a robot's drivers would publish it",
                       ReplayKeys());
}

}  // namespace ddslam::replay
