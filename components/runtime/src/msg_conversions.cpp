// Message <-> core conversions and receive-side checks (see msg_conversions.hpp).
#include "runtime/msg_conversions.hpp"

#include <cmath>

#include "common/monotonic_clock.hpp"

namespace ddslam::msgs {

double ToSeconds(const builtin_interfaces::msg::dds_::Time_& t) { return t.sec() + t.nanosec() * 1e-9; }

builtin_interfaces::msg::dds_::Time_ ToTime(double seconds) {
  builtin_interfaces::msg::dds_::Time_ t;
  double whole = std::floor(seconds);
  auto nanos = static_cast<int64_t>(std::llround((seconds - whole) * 1e9));
  if (nanos >= 1000000000) {
    nanos -= 1000000000;
    whole += 1;
  }
  t.sec(static_cast<int32_t>(whole));
  t.nanosec(static_cast<uint32_t>(nanos));
  return t;
}

ddslam_msgs::msg::dds_::FrontEndStatus_ ToFrontEndStatus(const std::string& node_name, uint64_t forwarded,
                                                         uint64_t dropped) {
  ddslam_msgs::msg::dds_::FrontEndStatus_ s;
  s.header().stamp(ToTime(WallSeconds()));
  s.node_name(node_name);
  s.forwarded_count(static_cast<uint32_t>(forwarded));
  s.dropped_count(static_cast<uint32_t>(dropped));
  return s;
}

double YawOf(const geometry_msgs::msg::dds_::Quaternion_& q) {
  return std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()), 1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
}

geometry_msgs::msg::dds_::Quaternion_ QuaternionOfYaw(double yaw_rad) {
  geometry_msgs::msg::dds_::Quaternion_ q;
  q.z(std::sin(yaw_rad / 2));
  q.w(std::cos(yaw_rad / 2));
  return q;
}

grid::Pose2 ToPose2(const geometry_msgs::msg::dds_::Pose_& pose) {
  return {pose.position().x(), pose.position().y(), YawOf(pose.orientation())};
}

geometry_msgs::msg::dds_::Pose_ ToPose(const grid::Pose2& pose) {
  geometry_msgs::msg::dds_::Pose_ p;
  p.position().x(pose.x_m);
  p.position().y(pose.y_m);
  p.orientation(QuaternionOfYaw(pose.yaw_rad));
  return p;
}

namespace {

// Frame ids are names in a tf tree: never empty on sensor data, and short (256 characters is far above
// any real name; a 64 KB one is an attack or a bug).
constexpr size_t kMaxFrameIdLength = 256;

std::string CheckFrameId(const std::string& frame_id, const char* field, bool may_be_empty) {
  if (frame_id.empty() && !may_be_empty) return std::string(field) + " is empty";
  if (frame_id.size() > kMaxFrameIdLength) {
    return std::string(field) + " is " + std::to_string(frame_id.size()) + " characters (at most " +
           std::to_string(kMaxFrameIdLength) + ")";
  }
  return "";
}

}  // namespace

std::string CheckLaserScan(const sensor_msgs::msg::dds_::LaserScan_& scan) {
  if (auto problem = CheckFrameId(scan.header().frame_id(), "header.frame_id", false); !problem.empty()) {
    return problem;
  }
  const double a0 = scan.angle_min(), a1 = scan.angle_max(), inc = scan.angle_increment();
  if (!std::isfinite(a0) || !std::isfinite(a1) || !std::isfinite(inc) || inc == 0.0) {
    return "angle_min/angle_max/angle_increment must be finite with a non-zero increment";
  }
  if (scan.ranges().empty()) return "no ranges";
  if (scan.ranges().size() > 100000) return "more than 100000 ranges";
  const double expected = std::floor((a1 - a0) / inc + 0.5) + 1.0;
  if (std::abs(expected - static_cast<double>(scan.ranges().size())) > 1.0) {
    return std::to_string(scan.ranges().size()) + " ranges where the angles imply " +
           std::to_string(static_cast<long>(expected));
  }
  if (!scan.intensities().empty() && scan.intensities().size() != scan.ranges().size()) {
    return "intensities and ranges differ in length";
  }
  if (!std::isfinite(scan.range_min()) || !std::isfinite(scan.range_max()) || scan.range_min() < 0 ||
      scan.range_max() <= scan.range_min()) {
    return "range_min/range_max must be finite with 0 <= range_min < range_max";
  }
  if (!std::isfinite(scan.time_increment()) ||
      std::abs(static_cast<double>(scan.time_increment())) * static_cast<double>(scan.ranges().size()) > 1.0) {
    return "time_increment must be finite with a sweep (time_increment x beams) of at most 1 s";
  }
  return "";
}

std::string CheckInitialPose(const geometry_msgs::msg::dds_::PoseWithCovarianceStamped_& msg,
                             const std::string& map_frame, const std::string& map_frame_key) {
  const auto& p = msg.pose().pose();
  bool finite = std::isfinite(p.position().x()) && std::isfinite(p.position().y()) &&
                std::isfinite(p.orientation().z()) && std::isfinite(p.orientation().w());
  for (double v : msg.pose().covariance()) finite = finite && std::isfinite(v);
  if (!finite || std::hypot(p.orientation().z(), p.orientation().w()) < 1e-6) return "not finite or no orientation";
  if (msg.header().frame_id() != map_frame) {
    return "in frame '" + msg.header().frame_id() + "' (" + map_frame_key + " is '" + map_frame + "')";
  }
  return "";
}

std::array<double, 9> PlanarCovariance(const geometry_msgs::msg::dds_::PoseWithCovarianceStamped_& msg) {
  static constexpr size_t kRow[3] = {0, 1, 5};  // x, y, yaw of x y z roll pitch yaw
  std::array<double, 9> planar{};
  for (size_t i = 0; i < 3; ++i) {
    for (size_t j = 0; j < 3; ++j) planar[i * 3 + j] = msg.pose().covariance()[kRow[i] * 6 + kRow[j]];
  }
  return planar;
}

std::string CheckImu(const sensor_msgs::msg::dds_::Imu_& imu, bool orientation) {
  if (auto problem = CheckFrameId(imu.header().frame_id(), "header.frame_id", true); !problem.empty()) return problem;
  if (orientation) {
    if (imu.orientation_covariance()[0] == -1.0) return "no orientation (orientation_covariance[0] is -1)";
    const auto& q = imu.orientation();
    for (double v : {q.x(), q.y(), q.z(), q.w()}) {
      if (!std::isfinite(v)) return "orientation has a NaN or infinite component";
    }
    const double norm = std::sqrt(q.x() * q.x() + q.y() * q.y() + q.z() * q.z() + q.w() * q.w());
    if (std::abs(norm - 1.0) > 1e-3) return "orientation is not a unit quaternion (norm " + std::to_string(norm) + ")";
    return "";
  }
  if (imu.angular_velocity_covariance()[0] == -1.0) return "no angular velocity (angular_velocity_covariance[0] is -1)";
  const auto& w = imu.angular_velocity();
  for (double v : {w.x(), w.y(), w.z()}) {
    if (!std::isfinite(v)) return "angular velocity has a NaN or infinite component";
  }
  return "";
}

std::string CheckOdometry(const nav_msgs::msg::dds_::Odometry_& odom) {
  if (auto problem = CheckFrameId(odom.header().frame_id(), "header.frame_id", false); !problem.empty()) {
    return problem;
  }
  if (auto problem = CheckFrameId(odom.child_frame_id(), "child_frame_id", true); !problem.empty()) return problem;
  const auto& p = odom.pose().pose();
  const auto& q = p.orientation();
  for (double v : {p.position().x(), p.position().y(), p.position().z(), q.x(), q.y(), q.z(), q.w()}) {
    if (!std::isfinite(v)) return "pose has a NaN or infinite component";
  }
  const double norm = std::sqrt(q.x() * q.x() + q.y() * q.y() + q.z() * q.z() + q.w() * q.w());
  if (std::abs(norm - 1.0) > 1e-3) return "orientation is not a unit quaternion (norm " + std::to_string(norm) + ")";
  const auto& t = odom.twist().twist();
  for (double v : {t.linear().x(), t.linear().y(), t.linear().z(), t.angular().x(), t.angular().y(), t.angular().z()}) {
    if (!std::isfinite(v)) return "twist has a NaN or infinite component";
  }
  for (double v : odom.pose().covariance()) {
    if (!std::isfinite(v)) return "pose covariance has a NaN or infinite entry";
  }
  for (double v : odom.twist().covariance()) {
    if (!std::isfinite(v)) return "twist covariance has a NaN or infinite entry";
  }
  return "";
}

std::string CheckOccupancyGrid(const nav_msgs::msg::dds_::OccupancyGrid_& map) {
  if (auto problem = CheckFrameId(map.header().frame_id(), "header.frame_id", false); !problem.empty()) return problem;
  const auto& info = map.info();
  if (!std::isfinite(info.resolution()) || info.resolution() <= 0) return "resolution must be finite and > 0";
  const uint64_t cells = static_cast<uint64_t>(info.width()) * info.height();
  if (cells == 0) return "the map is empty (width or height 0)";
  if (cells != map.data().size()) {
    return std::to_string(map.data().size()) + " cells for " + std::to_string(info.width()) + " x " +
           std::to_string(info.height());
  }
  for (int8_t v : map.data()) {
    if (v < -1 || v > 100) return "a cell value " + std::to_string(v) + " outside -1..100";
  }
  const auto& p = info.origin();
  const auto& q = p.orientation();
  for (double v : {p.position().x(), p.position().y(), p.position().z(), q.x(), q.y(), q.z(), q.w()}) {
    if (!std::isfinite(v)) return "origin has a NaN or infinite component";
  }
  const double norm = std::sqrt(q.x() * q.x() + q.y() * q.y() + q.z() * q.z() + q.w() * q.w());
  if (std::abs(norm - 1.0) > 1e-3) return "origin orientation is not a unit quaternion";
  return "";
}

grid::OccupancyMap ToOccupancyMap(const nav_msgs::msg::dds_::OccupancyGrid_& msg) {
  grid::OccupancyMap map;
  map.resolution_m = msg.info().resolution();
  map.width = static_cast<int>(msg.info().width());
  map.height = static_cast<int>(msg.info().height());
  map.origin = ToPose2(msg.info().origin());
  map.data = msg.data();
  return map;
}

nav_msgs::msg::dds_::OccupancyGrid_ ToOccupancyGridMsg(const grid::OccupancyMap& map, const std::string& frame_id,
                                                       double stamp_s, double session_start_s) {
  nav_msgs::msg::dds_::OccupancyGrid_ msg;
  msg.header().stamp(ToTime(stamp_s));
  msg.header().frame_id(frame_id);
  msg.info().map_load_time(ToTime(session_start_s));
  msg.info().resolution(static_cast<float>(map.resolution_m));
  msg.info().width(static_cast<uint32_t>(map.width));
  msg.info().height(static_cast<uint32_t>(map.height));
  msg.info().origin(ToPose(map.origin));
  msg.data(map.data);
  return msg;
}

nav_msgs::msg::dds_::OccupancyGrid_ ToOccupancyGridMsg(const grid::OccupancyGrid& grid, const std::string& frame_id,
                                                       double stamp_s, double session_start_s) {
  grid::OccupancyMap map;
  map.resolution_m = grid.resolution_m();
  map.width = grid.width();
  map.height = grid.height();
  map.origin = {grid.origin().x_m, grid.origin().y_m, 0.0};
  map.data = grid.ToOccupancyData();
  return ToOccupancyGridMsg(map, frame_id, stamp_s, session_start_s);
}

grid::LaserScan ToLaserScan(const sensor_msgs::msg::dds_::LaserScan_& msg, const grid::Pose2& mount) {
  grid::LaserScan s;
  s.stamp_s = ToSeconds(msg.header().stamp());
  s.angle_min_rad = msg.angle_min();
  s.angle_increment_rad = msg.angle_increment();
  s.range_min_m = msg.range_min();
  s.range_max_m = msg.range_max();
  s.time_increment_s = msg.time_increment();
  s.ranges_m = msg.ranges();
  s.intensities = msg.intensities();
  s.mount = mount;
  return s;
}

sensor_msgs::msg::dds_::LaserScan_ ToLaserScanMsg(const grid::LaserScan& scan, const std::string& frame_id) {
  sensor_msgs::msg::dds_::LaserScan_ m;
  m.header().stamp(ToTime(scan.stamp_s));
  m.header().frame_id(frame_id);
  m.angle_min(static_cast<float>(scan.angle_min_rad));
  m.angle_max(static_cast<float>(scan.angle_max_rad()));
  m.angle_increment(static_cast<float>(scan.angle_increment_rad));
  m.range_min(static_cast<float>(scan.range_min_m));
  m.range_max(static_cast<float>(scan.range_max_m));
  m.time_increment(static_cast<float>(scan.time_increment_s));
  m.ranges(scan.ranges_m);
  m.intensities(scan.intensities);
  return m;
}

geometry_msgs::msg::dds_::TransformStamped_ ToTransform(const builtin_interfaces::msg::dds_::Time_& stamp,
                                                        const std::string& parent_frame, const std::string& child_frame,
                                                        const geometry_msgs::msg::dds_::Pose_& pose) {
  geometry_msgs::msg::dds_::TransformStamped_ t;
  t.header().stamp(stamp);
  t.header().frame_id(parent_frame);
  t.child_frame_id(child_frame);
  t.transform().translation().x(pose.position().x());
  t.transform().translation().y(pose.position().y());
  t.transform().translation().z(pose.position().z());
  t.transform().rotation(pose.orientation());
  return t;
}

geometry_msgs::msg::dds_::TransformStamped_ ToTransform(const builtin_interfaces::msg::dds_::Time_& stamp,
                                                        const std::string& parent_frame, const std::string& child_frame,
                                                        const grid::Pose2& pose) {
  return ToTransform(stamp, parent_frame, child_frame, ToPose(pose));
}

tf2_msgs::msg::dds_::TFMessage_ ToTfMessage(const geometry_msgs::msg::dds_::TransformStamped_& transform) {
  tf2_msgs::msg::dds_::TFMessage_ m;
  m.transforms().push_back(transform);
  return m;
}

}  // namespace ddslam::msgs
