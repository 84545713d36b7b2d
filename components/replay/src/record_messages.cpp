// Records to messages (see record_messages.hpp).
#include "replay/record_messages.hpp"

#include <cmath>
#include <cstring>

#include "runtime/msg_conversions.hpp"

namespace ddslam::replay {

nav_msgs::msg::dds_::Odometry_ ToMessage(const datasets::OdometryRecord& r, const datasets::Dataset& d) {
  const bool velocities_only = d.odometry == datasets::OdometryKind::kVelocity;
  nav_msgs::msg::dds_::Odometry_ m;
  m.header().stamp(msgs::ToTime(r.stamp_s));
  m.header().frame_id(d.frames.odom);
  m.child_frame_id(d.frames.base);
  m.pose().pose(msgs::ToPose(velocities_only ? grid::Pose2{} : r.pose));
  if (velocities_only) m.pose().covariance()[0] = -1.0;  // the pose is not provided
  m.twist().twist().linear().x(r.linear_mps);
  m.twist().twist().angular().z(r.angular_radps);
  return m;
}

ddslam_msgs::msg::dds_::LandmarkObservationArray_ ToMessage(const datasets::LandmarkRecord& r,
                                                            const datasets::Dataset& d) {
  ddslam_msgs::msg::dds_::LandmarkObservationArray_ m;
  m.header().stamp(msgs::ToTime(r.stamp_s));
  m.header().frame_id(d.frames.base);
  for (const auto& s : r.sightings) {
    ddslam_msgs::msg::dds_::LandmarkObservation_ o;
    o.marker_id(s.id);
    o.range_m(s.range_m);
    o.bearing_rad(s.bearing_rad);  // covariance left 0: unspecified, the backend's own applies
    m.observations().push_back(o);
  }
  return m;
}

geometry_msgs::msg::dds_::PoseStamped_ ToMessage(const datasets::GroundTruthRecord& r) {
  geometry_msgs::msg::dds_::PoseStamped_ m;
  m.header().stamp(msgs::ToTime(r.stamp_s));
  m.header().frame_id("world");
  m.pose(msgs::ToPose(r.pose));
  return m;
}

sensor_msgs::msg::dds_::JointState_ ToMessage(const datasets::WheelTicksRecord& r, const datasets::Dataset& d) {
  sensor_msgs::msg::dds_::JointState_ m;
  m.header().stamp(msgs::ToTime(r.stamp_s));
  m.header().frame_id(d.frames.base);
  m.name({"wheel_left_joint", "wheel_right_joint"});
  m.position({static_cast<double>(r.left_ticks), static_cast<double>(r.right_ticks)});  // raw counts
  return m;
}

sensor_msgs::msg::dds_::PointCloud2_ ToMessage(const datasets::CloudRecord& r, const datasets::Dataset& d) {
  sensor_msgs::msg::dds_::PointCloud2_ m;
  m.header().stamp(msgs::ToTime(r.stamp_s));
  m.header().frame_id(d.frames.laser);
  m.height(r.rings);
  m.width(r.columns);
  constexpr uint8_t kFloat32 = 7;
  for (const auto& [name, offset] : {std::pair{"x", 0u}, std::pair{"y", 4u}, std::pair{"z", 8u}}) {
    sensor_msgs::msg::dds_::PointField_ field;
    field.name(name);
    field.offset(offset);
    field.datatype(kFloat32);
    field.count(1);
    m.fields().push_back(field);
  }
  m.is_bigendian(false);
  m.point_step(12);
  m.row_step(12 * r.columns);
  m.data().resize(r.xyz.size() * sizeof(float));
  std::memcpy(m.data().data(), r.xyz.data(), m.data().size());
  m.is_dense(false);  // beams without a return are NaN
  return m;
}

sensor_msgs::msg::dds_::Imu_ ToMessage(const datasets::ImuRecord& r, const datasets::Dataset& d) {
  sensor_msgs::msg::dds_::Imu_ m;
  m.header().stamp(msgs::ToTime(r.stamp_s));
  m.header().frame_id(d.frames.base);
  if (r.yaw_rad) {
    m.orientation().z(std::sin(*r.yaw_rad / 2));
    m.orientation().w(std::cos(*r.yaw_rad / 2));
  } else {
    m.orientation().w(1.0);
    m.orientation_covariance()[0] = -1.0;  // not provided
  }
  m.angular_velocity().z(r.angular_velocity_z_radps);
  m.linear_acceleration().x(r.accel_x_mps2);
  m.linear_acceleration().y(r.accel_y_mps2);
  m.linear_acceleration().z(r.accel_z_mps2);
  return m;
}

}  // namespace ddslam::replay
