#pragma once
// A 3D lidar's point cloud to a planar scan, as pointcloud_to_laserscan does it: every point is taken
// into the base frame by the sensor's mount (x, y, z, roll, pitch, yaw), kept when its height lies in
// the band [min_height_m, max_height_m], and binned by its direction seen from the sensor's place on
// the base plane (the mount's x, y, yaw): beam i covers angle_min + i * increment +- increment / 2 and
// holds the nearest point's horizontal range within [range_min_m, range_max_m]; a beam no point fell in
// reads +Inf (REP 117: no return). The scan lies in that plane, in the cloud's frame, so the planar
// mount base -> cloud frame (x, y, yaw) places it. Organised (height > 1) and unorganised clouds alike;
// x, y, z must be FLOAT32 or FLOAT64, an intensity field (any numeric type) is carried over, ring and
// time are checked but not used. Plain types, no DDS.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "grid/laser_scan.hpp"

namespace ddslam::lidar_ingest {

// sensor_msgs/PointField's datatype constants.
enum class PointType : uint8_t { kInt8 = 1, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };

// One declared field of a point.
struct CloudField {
  std::string name;
  uint32_t offset = 0;
  uint8_t datatype = 0;
  uint32_t count = 1;
};

// A cloud as sensor_msgs/PointCloud2 declares it; `data` is not owned.
struct CloudView {
  uint32_t height = 0, width = 0;
  uint32_t point_step = 0, row_step = 0;
  bool is_bigendian = false;
  std::vector<CloudField> fields;
  const uint8_t* data = nullptr;
  size_t size = 0;
};

// The sensor on the base frame. The slice depends on its height, roll and pitch; its x, y and yaw
// place the scan (the planar mount base -> cloud frame) and leave the ranges as they are.
struct Mount3 {
  double x_m = 0, y_m = 0, z_m = 0;
  double roll_rad = 0, pitch_rad = 0, yaw_rad = 0;
};

// The slice's parameters (lidar_ingest.cloud.*).
struct CloudSliceConfig {
  double min_height_m = -0.1;  // the band, heights above the base frame's origin
  double max_height_m = 0.1;
  double angle_min_rad = -3.14159265358979;
  double angle_max_rad = 3.14159265358979;
  double angle_increment_rad = 0.00872664626;  // 0.5 degree
  double range_min_m = 0.1;
  double range_max_m = 30.0;
};

// Where a cloud's x, y, z and intensity are, once its declaration is checked.
struct CloudLayout {
  CloudField x, y, z;
  std::optional<CloudField> intensity;
};

// The layout, or an error naming the field or size that is wrong ("field 'z' is UINT8: x, y and z must
// be FLOAT32 or FLOAT64", "row_step 10 is less than width x point_step = 160", "data holds 100 bytes,
// height x row_step needs 160").
struct CheckedCloud {
  std::optional<CloudLayout> layout;
  std::string problem;
};
CheckedCloud CheckCloud(const CloudView& cloud);

// Points binned into beams (see above); `layout` from CheckCloud. Points that are not finite are skipped.
grid::LaserScan SliceCloud(const CloudView& cloud, const CloudLayout& layout, const Mount3& mount,
                           const CloudSliceConfig& config);

// How many beams the slice has: the angle span over the increment, plus one; a full turn (-pi to pi)
// has no beam at pi, which is the one at -pi.
size_t SliceBeams(const CloudSliceConfig& config);

}  // namespace ddslam::lidar_ingest
