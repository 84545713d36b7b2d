// The ROS 1 definitions of the messages ddslam writes to ROS 1 bags (see ros1_bag_writer.hpp): the
// fields of ROS 1's sensor_msgs, nav_msgs, geometry_msgs, std_msgs and tf2_msgs, with each type a
// definition uses after a separator and "MSG: pkg/Type", as a recorder writes message_definition.
#include <algorithm>
#include <map>

#include "rosbag/ros1_bag_writer.hpp"

namespace ddslam::rosbag {
namespace {

const std::map<std::string, std::string>& Fields() {
  static const std::map<std::string, std::string> fields = {
      {"std_msgs/Header", "uint32 seq\ntime stamp\nstring frame_id\n"},
      {"geometry_msgs/Point", "float64 x\nfloat64 y\nfloat64 z\n"},
      {"geometry_msgs/Vector3", "float64 x\nfloat64 y\nfloat64 z\n"},
      {"geometry_msgs/Quaternion", "float64 x\nfloat64 y\nfloat64 z\nfloat64 w\n"},
      {"geometry_msgs/Pose", "Point position\nQuaternion orientation\n"},
      {"geometry_msgs/PoseWithCovariance", "Pose pose\nfloat64[36] covariance\n"},
      {"geometry_msgs/Twist", "Vector3 linear\nVector3 angular\n"},
      {"geometry_msgs/TwistWithCovariance", "Twist twist\nfloat64[36] covariance\n"},
      {"geometry_msgs/Transform", "Vector3 translation\nQuaternion rotation\n"},
      {"geometry_msgs/TransformStamped", "Header header\nstring child_frame_id\nTransform transform\n"},
      {"sensor_msgs/LaserScan",
       "Header header\nfloat32 angle_min\nfloat32 angle_max\nfloat32 angle_increment\nfloat32 time_increment\n"
       "float32 scan_time\nfloat32 range_min\nfloat32 range_max\nfloat32[] ranges\nfloat32[] intensities\n"},
      {"nav_msgs/Odometry",
       "Header header\nstring child_frame_id\ngeometry_msgs/PoseWithCovariance pose\n"
       "geometry_msgs/TwistWithCovariance twist\n"},
      {"tf2_msgs/TFMessage", "geometry_msgs/TransformStamped[] transforms\n"},
      {"sensor_msgs/Imu",
       "Header header\ngeometry_msgs/Quaternion orientation\nfloat64[9] orientation_covariance\n"
       "geometry_msgs/Vector3 angular_velocity\nfloat64[9] angular_velocity_covariance\n"
       "geometry_msgs/Vector3 linear_acceleration\nfloat64[9] linear_acceleration_covariance\n"},
      {"sensor_msgs/PointField",
       "uint8 INT8    = 1\nuint8 UINT8   = 2\nuint8 INT16   = 3\nuint8 UINT16  = 4\nuint8 INT32   = 5\n"
       "uint8 UINT32  = 6\nuint8 FLOAT32 = 7\nuint8 FLOAT64 = 8\nstring name\nuint32 offset\nuint8 datatype\n"
       "uint32 count\n"},
      {"sensor_msgs/PointCloud2",
       "Header header\nuint32 height\nuint32 width\nPointField[] fields\nbool is_bigendian\nuint32 point_step\n"
       "uint32 row_step\nuint8[] data\nbool is_dense\n"},
  };
  return fields;
}

// The types each type uses, in the order a recorder lists them (depth first, each once).
const std::map<std::string, std::vector<std::string>>& Uses() {
  static const std::map<std::string, std::vector<std::string>> uses = {
      {"geometry_msgs/Pose", {"geometry_msgs/Point", "geometry_msgs/Quaternion"}},
      {"geometry_msgs/PoseWithCovariance", {"geometry_msgs/Pose"}},
      {"geometry_msgs/Twist", {"geometry_msgs/Vector3"}},
      {"geometry_msgs/TwistWithCovariance", {"geometry_msgs/Twist"}},
      {"geometry_msgs/Transform", {"geometry_msgs/Vector3", "geometry_msgs/Quaternion"}},
      {"geometry_msgs/TransformStamped", {"std_msgs/Header", "geometry_msgs/Transform"}},
      {"sensor_msgs/LaserScan", {"std_msgs/Header"}},
      {"nav_msgs/Odometry",
       {"std_msgs/Header", "geometry_msgs/PoseWithCovariance", "geometry_msgs/TwistWithCovariance"}},
      {"tf2_msgs/TFMessage", {"geometry_msgs/TransformStamped"}},
      {"sensor_msgs/Imu", {"std_msgs/Header", "geometry_msgs/Quaternion", "geometry_msgs/Vector3"}},
      {"sensor_msgs/PointCloud2", {"std_msgs/Header", "sensor_msgs/PointField"}},
  };
  return uses;
}

void ListUsed(const std::string& type, std::vector<std::string>& order) {
  const auto it = Uses().find(type);
  if (it == Uses().end()) return;
  for (const std::string& used : it->second) {
    if (std::find(order.begin(), order.end(), used) != order.end()) continue;
    order.push_back(used);
    ListUsed(used, order);
  }
}

}  // namespace

std::string Ros1DefinitionText(const std::string& ros1_type) {
  const std::string type = ros1_type == "tf/tfMessage" ? "tf2_msgs/TFMessage" : ros1_type;
  const auto main = Fields().find(type);
  if (main == Fields().end()) return "";
  std::string text = main->second;
  std::vector<std::string> used;
  ListUsed(type, used);
  for (const std::string& u : used) text += std::string(80, '=') + "\nMSG: " + u + "\n" + Fields().at(u);
  return text;
}

}  // namespace ddslam::rosbag
