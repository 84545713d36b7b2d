// rosbag2 recording -> dataset records (see bag_dataset.hpp).
#include "bag_dataset.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <set>

#include "nav_msgs.h"
#include "rosbag/bag_reader.hpp"
#include "runtime/msg_conversions.hpp"
#include "sensor_msgs.h"
#include "tf2_msgs.h"
#include "transport/cdr.hpp"
#include "transport/cdr_walker.hpp"

namespace ddslam::rosbag {
namespace {

constexpr const char* kLaserScan = "sensor_msgs/msg/LaserScan";
constexpr const char* kOdometry = "nav_msgs/msg/Odometry";
constexpr const char* kTfMessage = "tf2_msgs/msg/TFMessage";
constexpr const char* kImage = "sensor_msgs/msg/Image";
constexpr const char* kCompressedImage = "sensor_msgs/msg/CompressedImage";
constexpr const char* kCameraInfo = "sensor_msgs/msg/CameraInfo";
constexpr const char* kImu = "sensor_msgs/msg/Imu";
constexpr const char* kPointCloud2 = "sensor_msgs/msg/PointCloud2";

// A recorded message kept for the second pass (after the topics are chosen).
struct Kept {
  std::string topic;
  std::string type;
  std::shared_ptr<const std::vector<uint8_t>> cdr;
  size_t index = 0;  // in the bag, for errors
};

// The topic of `type` to use: the named one, else the first preferred name present, else the only one.
std::string ChooseTopic(const std::map<std::string, std::string>& types, const std::string& type,
                        const std::string& named, std::initializer_list<const char*> preferred,
                        const std::string& path) {
  std::vector<std::string> candidates;
  for (const auto& [topic, t] : types)
    if (t == type) candidates.push_back(topic);
  if (!named.empty()) {
    const auto it = types.find(named);
    if (it == types.end()) throw datasets::DatasetError(path + ": no topic " + named + " in the bag");
    if (it->second != type)
      throw datasets::DatasetError(path + ": " + named + " has type " + it->second + ", expected " + type);
    return named;
  }
  for (const char* p : preferred)
    if (std::find(candidates.begin(), candidates.end(), p) != candidates.end()) return p;
  return candidates.empty() ? "" : candidates.front();
}

template <typename Message>
bool Decode(const Kept& m, Message& out, const std::string& path, datasets::Dataset& d, bool skip) {
  const idl::StructDef* schema = idl::Schema::Builtin().Find(idl::DdsTypeNameOf(m.type));
  const idl::WalkResult check = idl::ValidateCdr(*schema, m.cdr->data(), m.cdr->size());
  std::string why = check.ok ? "" : check.Describe();
  if (check.ok && !transport::DeserializeCdr(m.cdr->data(), m.cdr->size(), out, &why) && why.empty())
    why = "cannot decode";
  if (why.empty()) return true;
  const std::string error =
      path + ": message " + std::to_string(m.index) + " on " + m.topic + ": malformed " + m.type + ": " + why;
  if (!skip) throw datasets::DatasetError(error);
  ++d.skipped_lines;
  if (d.skipped_reasons.size() < 10) d.skipped_reasons.push_back(error);
  return false;
}

// "a x3, b x1".
std::string CountedList(const std::map<std::string, size_t>& counts) {
  std::string list;
  for (const auto& [name, count] : counts) list += (list.empty() ? "" : ", ") + name + " x" + std::to_string(count);
  return list;
}

void AddNote(datasets::Dataset& d, const std::string& note) { d.notes += (d.notes.empty() ? "" : "; ") + note; }

}  // namespace

datasets::Dataset ReadBagDataset(const std::string& path, const BagDatasetOptions& options) {
  datasets::Dataset d;
  std::vector<Kept> kept;
  std::map<std::string, std::string> types;  // topic -> ROS type
  std::map<std::string, size_t> unknown;     // "topic (type)" -> messages skipped
  std::map<std::string, size_t> unused;      // the same for types with an IDL the replay does not send
  try {
    BagOptions bag_options;
    bag_options.allow_truncated = options.skip_bad_messages;
    auto bag = OpenBag(path, bag_options);
    size_t index = 0;
    while (auto m = bag->Next()) {
      ++index;
      const BagTopic& t = *m->topic;
      if (t.serialization_format != "cdr" || idl::Schema::Builtin().Find(idl::DdsTypeNameOf(t.type)) == nullptr) {
        ++unknown[t.name + " (" + t.type + (t.serialization_format != "cdr" ? ", " + t.serialization_format : "") +
                  ")"];
        continue;
      }
      types[t.name] = t.type;
      if (t.type == kLaserScan || t.type == kOdometry || t.type == kTfMessage || t.type == kImage ||
          t.type == kCompressedImage || t.type == kCameraInfo || t.type == kImu || t.type == kPointCloud2) {
        kept.push_back({t.name, t.type, std::make_shared<const std::vector<uint8_t>>(std::move(m->cdr)), index});
      } else {
        ++unused[t.name + " (" + t.type + ")"];
      }
    }
    if (!bag->Notes().empty()) AddNote(d, bag->Notes());
  } catch (const BagError& e) {
    throw datasets::DatasetError(e.what());
  }
  if (!unknown.empty()) AddNote(d, "skipped topics of types ddslam has no IDL for: " + CountedList(unknown));
  if (!unused.empty()) AddNote(d, "not replayed: " + CountedList(unused));
  const std::string scan_topic = ChooseTopic(types, kLaserScan, options.scan_topic, {"/scan_raw", "/scan"}, path);
  if (scan_topic.empty()) {
    std::string list;
    for (const auto& [name, type] : types) list += (list.empty() ? "" : ", ") + name + " [" + type + "]";
    throw datasets::DatasetError(path + ": no " + std::string(kLaserScan) + " topic (the bag has " +
                                 (list.empty() ? "no topics ddslam knows" : list) + ")");
  }
  const std::string odom_topic = ChooseTopic(types, kOdometry, options.odom_topic, {"/odom_raw", "/odom"}, path);
  const bool odometry_from_tf = odom_topic.empty();
  // Camera topics: the named one (of either image type), else raw images, else compressed ones.
  std::string image_topic, image_type;
  if (!options.image_topic.empty()) {
    const auto it = types.find(options.image_topic);
    if (it == types.end()) throw datasets::DatasetError(path + ": no topic " + options.image_topic + " in the bag");
    if (it->second != kImage && it->second != kCompressedImage)
      throw datasets::DatasetError(path + ": " + options.image_topic + " has type " + it->second + ", expected " +
                                   kImage + " or " + kCompressedImage);
    image_topic = options.image_topic;
    image_type = it->second;
  } else {
    image_topic = ChooseTopic(types, kImage, "", {"/camera/image_raw"}, path);
    image_type = kImage;
    if (image_topic.empty()) {
      image_topic = ChooseTopic(types, kCompressedImage, "", {"/camera/image_raw/compressed"}, path);
      image_type = kCompressedImage;
    }
  }
  const std::string info_topic =
      image_topic.empty() ? "" : ChooseTopic(types, kCameraInfo, "", {"/camera/camera_info"}, path);
  const std::string imu_topic = ChooseTopic(types, kImu, "", {"/imu", "/imu/data", "/imu_data"}, path);
  const std::string cloud_topic =
      ChooseTopic(types, kPointCloud2, "", {"/points", "/velodyne_points", "/points_raw"}, path);

  // Static transforms first (the mount), then the stream.
  std::map<std::string, std::pair<std::string, grid::Pose2>> parent_of;  // child -> (parent, pose)
  for (const Kept& m : kept) {
    if (m.topic != "/tf_static" || m.type != kTfMessage) continue;
    tf2_msgs::msg::dds_::TFMessage_ msg;
    if (!Decode(m, msg, path, d, options.skip_bad_messages)) continue;
    for (const auto& t : msg.transforms()) {
      const auto& r = t.transform().rotation();
      const auto& v = t.transform().translation();
      parent_of[t.child_frame_id()] = {t.header().frame_id(), grid::Pose2{v.x(), v.y(), msgs::YawOf(r)}};
    }
    d.static_transforms_cdr.push_back(m.cdr);
  }
  using Kind = datasets::ForwardedRecord::Kind;
  const auto forward = [](double stamp_s, Kind kind, const Kept& m) {
    return datasets::ForwardedRecord{stamp_s, kind, m.cdr};
  };
  std::vector<std::pair<int, datasets::Record>> stream;  // (rank at equal stamps, record)
  std::string laser_frame, odom_frame, base_frame;
  size_t scans = 0, odometry = 0, images = 0, imu = 0, clouds = 0;
  for (const Kept& m : kept) {
    if (m.topic == scan_topic) {
      sensor_msgs::msg::dds_::LaserScan_ msg;
      if (!Decode(m, msg, path, d, options.skip_bad_messages)) continue;
      if (laser_frame.empty()) laser_frame = msg.header().frame_id();
      stream.emplace_back(1, forward(msgs::ToSeconds(msg.header().stamp()), Kind::kScan, m));
      ++scans;
    } else if (!odometry_from_tf && m.topic == odom_topic) {
      nav_msgs::msg::dds_::Odometry_ msg;
      if (!Decode(m, msg, path, d, options.skip_bad_messages)) continue;
      if (odom_frame.empty()) {
        odom_frame = msg.header().frame_id();
        base_frame = msg.child_frame_id();
      }
      stream.emplace_back(0, forward(msgs::ToSeconds(msg.header().stamp()), Kind::kOdometry, m));
      ++odometry;
    } else if (!cloud_topic.empty() && m.topic == cloud_topic) {
      sensor_msgs::msg::dds_::PointCloud2_ msg;
      if (!Decode(m, msg, path, d, options.skip_bad_messages)) continue;
      stream.emplace_back(1, forward(msgs::ToSeconds(msg.header().stamp()), Kind::kCloud, m));
      ++clouds;
    } else if (!imu_topic.empty() && m.topic == imu_topic) {
      sensor_msgs::msg::dds_::Imu_ msg;
      if (!Decode(m, msg, path, d, options.skip_bad_messages)) continue;
      stream.emplace_back(0, forward(msgs::ToSeconds(msg.header().stamp()), Kind::kImu, m));
      ++imu;
    } else if (!info_topic.empty() && m.topic == info_topic) {
      sensor_msgs::msg::dds_::CameraInfo_ msg;
      if (!Decode(m, msg, path, d, options.skip_bad_messages)) continue;
      stream.emplace_back(0, forward(msgs::ToSeconds(msg.header().stamp()), Kind::kCameraInfo, m));
    } else if (!image_topic.empty() && m.topic == image_topic) {
      double stamp_s = 0;
      if (image_type == kImage) {
        sensor_msgs::msg::dds_::Image_ msg;
        if (!Decode(m, msg, path, d, options.skip_bad_messages)) continue;
        stamp_s = msgs::ToSeconds(msg.header().stamp());
      } else {
        sensor_msgs::msg::dds_::CompressedImage_ msg;
        if (!Decode(m, msg, path, d, options.skip_bad_messages)) continue;
        stamp_s = msgs::ToSeconds(msg.header().stamp());
      }
      // After its camera_info at the same stamp (aruco holds frames until it has a calibration).
      stream.emplace_back(1, forward(stamp_s, image_type == kImage ? Kind::kImage : Kind::kCompressedImage, m));
      ++images;
    } else if (odometry_from_tf && m.topic == "/tf") {
      tf2_msgs::msg::dds_::TFMessage_ msg;
      if (!Decode(m, msg, path, d, options.skip_bad_messages)) continue;
      for (const auto& t : msg.transforms()) {
        // odom -> base: the parent is the first odom-like frame seen (odom), the child the base.
        if (odom_frame.empty() && t.header().frame_id() == "odom") {
          odom_frame = t.header().frame_id();
          base_frame = t.child_frame_id();
        }
        if (t.header().frame_id() != odom_frame || t.child_frame_id() != base_frame || odom_frame.empty()) continue;
        datasets::OdometryRecord r;
        r.stamp_s = msgs::ToSeconds(t.header().stamp());
        const auto& v = t.transform().translation();
        r.pose = {v.x(), v.y(), msgs::YawOf(t.transform().rotation())};
        stream.emplace_back(0, r);
        ++odometry;
      }
    }
  }
  // Stamp order; at equal stamps odometry before the scan, as a driver publishes them.
  std::stable_sort(stream.begin(), stream.end(), [](const auto& a, const auto& b) {
    const double sa = datasets::StampOf(a.second), sb = datasets::StampOf(b.second);
    return sa != sb ? sa < sb : a.first < b.first;
  });
  for (auto& [rank, record] : stream) d.records.push_back(std::move(record));
  d.frames.laser = laser_frame.empty() ? d.frames.laser : laser_frame;
  if (!odom_frame.empty()) d.frames.odom = odom_frame;
  if (!base_frame.empty()) d.frames.base = base_frame;
  // The laser on the base through the static chain (base_footprint -> base_link -> base_scan).
  grid::Pose2 mount;
  std::string frame = d.frames.laser;
  bool connected = frame == d.frames.base;
  for (int depth = 0; depth < 32 && !connected; ++depth) {
    const auto it = parent_of.find(frame);
    if (it == parent_of.end()) break;
    mount = grid::Compose(it->second.second, mount);
    frame = it->second.first;
    connected = frame == d.frames.base;
  }
  if (connected && options.laser_mount)
    throw datasets::DatasetError(path + ": the recording's /tf_static gives " + d.frames.base + " -> " +
                                 d.frames.laser + "; a laser mount is for recordings without one");
  d.laser_mount = connected ? mount : options.laser_mount.value_or(grid::Pose2{});
  AddNote(
      d, "rosbag2: scans from " + scan_topic + " (" + std::to_string(scans) + "), odometry from " +
             (odometry_from_tf ? "/tf " + d.frames.odom + " -> " + d.frames.base : odom_topic) + " (" +
             std::to_string(odometry) + ")" +
             (imu > 0 ? ", IMU from " + imu_topic + " (" + std::to_string(imu) + ")" : std::string()) +
             (clouds > 0 ? ", point clouds from " + cloud_topic + " (" + std::to_string(clouds) + ")" : std::string()) +
             (images > 0 ? ", camera frames from " + image_topic + " (" + std::to_string(images) + ")" +
                               (info_topic.empty() ? ", no camera_info topic" : " with " + info_topic)
                         : std::string()) +
             (connected ? ""
              : options.laser_mount
                  ? "; the laser mount as given (no /tf_static chain " + d.frames.base + " -> " + d.frames.laser + ")"
                  : "; no /tf_static chain " + d.frames.base + " -> " + d.frames.laser +
                        ": the laser is taken to sit on the base"));
  if (odometry == 0)
    AddNote(d, "no odometry (no nav_msgs/msg/Odometry topic, no " + d.frames.odom + " -> " + d.frames.base +
                   " on /tf): scans alone");
  return d;
}

}  // namespace ddslam::rosbag
