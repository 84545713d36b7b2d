// The camera's mount on /tf_static (see camera_mounts.hpp).
#include "camera_mounts.hpp"

#include "runtime/msg_conversions.hpp"

namespace ddslam::camera {

tf2_msgs::msg::dds_::TFMessage_ CameraMountTransforms(double stamp_s, const std::string& base_frame,
                                                      const std::string& camera_frame, const std::string& optical_frame,
                                                      double x_m, double y_m, double z_m, double yaw_rad) {
  const auto stamp = msgs::ToTime(stamp_s);
  tf2_msgs::msg::dds_::TFMessage_ mounts =
      msgs::ToTfMessage(msgs::ToTransform(stamp, base_frame, camera_frame, {x_m, y_m, yaw_rad}));
  mounts.transforms()[0].transform().translation().z(z_m);
  geometry_msgs::msg::dds_::TransformStamped_ optical;
  optical.header().stamp(stamp);
  optical.header().frame_id(camera_frame);
  optical.child_frame_id(optical_frame);
  optical.transform().rotation().x(-0.5);
  optical.transform().rotation().y(0.5);
  optical.transform().rotation().z(-0.5);
  optical.transform().rotation().w(0.5);
  mounts.transforms().push_back(optical);
  return mounts;
}

}  // namespace ddslam::camera
