// Fuzz target: a 3D lidar's point cloud as lidar_ingest receives it (sensor_msgs/PointCloud2's
// declaration and bytes, any values a peer can send) through CheckCloud and, when it passes,
// SliceCloud. The input: height, width, point_step, row_step (u32 each), is_bigendian, the field
// count, then each field (a name length, the name, offset u32, datatype, count u32), then a selector
// of the sensor's tilt, then the data. A slice must have the configured beam count and hold only
// ranges within its limits or +Inf; nothing may read outside the data.
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "fuzz_support.hpp"
#include "lidar_ingest/cloud_slice.hpp"

namespace {

// Reads a little-endian value of type T from the front; false when the input ran out.
template <typename T>
bool Take(const uint8_t*& data, size_t& size, T& value) {
  if (size < sizeof(T)) return false;
  std::memcpy(&value, data, sizeof(T));
  data += sizeof(T);
  size -= sizeof(T);
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace ddslam::lidar_ingest;
  CloudView cloud;
  uint8_t bigendian = 0, fields = 0, tilt = 0;
  if (!Take(data, size, cloud.height) || !Take(data, size, cloud.width) || !Take(data, size, cloud.point_step) ||
      !Take(data, size, cloud.row_step) || !Take(data, size, bigendian) || !Take(data, size, fields)) {
    return 0;
  }
  cloud.is_bigendian = bigendian != 0;
  for (uint8_t f = 0; f < fields; ++f) {
    CloudField field;
    uint8_t name_size = 0;
    if (!Take(data, size, name_size) || size < name_size) return 0;
    field.name.assign(reinterpret_cast<const char*>(data), name_size);
    data += name_size;
    size -= name_size;
    if (!Take(data, size, field.offset) || !Take(data, size, field.datatype) || !Take(data, size, field.count))
      return 0;
    cloud.fields.push_back(field);
  }
  if (!Take(data, size, tilt)) return 0;
  cloud.data = data;
  cloud.size = size;
  const CheckedCloud checked = CheckCloud(cloud);
  if (!checked.layout) {
    if (checked.problem.empty()) std::abort();  // a refusal says why
    return 0;
  }
  Mount3 mount;
  mount.z_m = 0.1 * (tilt % 5);
  mount.pitch_rad = 0.05 * ((tilt >> 3) % 5);
  mount.roll_rad = 0.05 * ((tilt >> 5) % 3);
  CloudSliceConfig config;
  config.angle_increment_rad = (tilt & 4) != 0 ? 0.0174532925 : 0.00872664626;
  const ddslam::grid::LaserScan scan = SliceCloud(cloud, *checked.layout, mount, config);
  if (scan.ranges_m.size() != SliceBeams(config)) std::abort();
  for (float r : scan.ranges_m) {
    if (!(std::isinf(r) && r > 0) && !(r >= config.range_min_m && r <= config.range_max_m)) std::abort();
  }
  return 0;
}
