// A point cloud's height band binned into a planar scan (see cloud_slice.hpp).
#include "lidar_ingest/cloud_slice.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <limits>

namespace ddslam::lidar_ingest {
namespace {

size_t TypeBytes(uint8_t datatype) {
  switch (static_cast<PointType>(datatype)) {
    case PointType::kInt8:
    case PointType::kUint8: return 1;
    case PointType::kInt16:
    case PointType::kUint16: return 2;
    case PointType::kInt32:
    case PointType::kUint32:
    case PointType::kFloat32: return 4;
    case PointType::kFloat64: return 8;
  }
  return 0;
}

const char* TypeName(uint8_t datatype) {
  static const char* const kNames[] = {"?",     "INT8",   "UINT8",   "INT16",  "UINT16",
                                       "INT32", "UINT32", "FLOAT32", "FLOAT64"};
  return datatype <= 8 ? kNames[datatype] : "?";
}

template <typename T>
T Load(const uint8_t* at) {
  T value;
  std::memcpy(&value, at, sizeof value);
  return value;
}

// A field's first value at `point` as a double (little-endian, the only layout accepted).
double Read(const uint8_t* point, const CloudField& field) {
  const uint8_t* at = point + field.offset;
  switch (static_cast<PointType>(field.datatype)) {
    case PointType::kInt8: return Load<int8_t>(at);
    case PointType::kUint8: return Load<uint8_t>(at);
    case PointType::kInt16: return Load<int16_t>(at);
    case PointType::kUint16: return Load<uint16_t>(at);
    case PointType::kInt32: return Load<int32_t>(at);
    case PointType::kUint32: return Load<uint32_t>(at);
    case PointType::kFloat32: return Load<float>(at);
    case PointType::kFloat64: return Load<double>(at);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

// The problem with one declared field ("" if none): a known type, inside the point.
std::string CheckField(const CloudField& field, uint32_t point_step) {
  const size_t bytes = TypeBytes(field.datatype);
  if (bytes == 0) return "field '" + field.name + "' has datatype " + std::to_string(field.datatype) + " (1..8)";
  if (field.count == 0) return "field '" + field.name + "' has count 0";
  if (static_cast<uint64_t>(field.offset) + bytes * field.count > point_step) {
    return "field '" + field.name + "' (offset " + std::to_string(field.offset) + ", " + TypeName(field.datatype) +
           " x " + std::to_string(field.count) + ") ends past point_step " + std::to_string(point_step);
  }
  return "";
}

}  // namespace

CheckedCloud CheckCloud(const CloudView& cloud) {
  CheckedCloud checked;
  if (cloud.is_bigendian) {
    checked.problem = "is_bigendian: big-endian clouds are not supported";
    return checked;
  }
  CloudLayout layout;
  bool found[3] = {false, false, false};
  for (const CloudField& field : cloud.fields) {
    if (std::string problem = CheckField(field, cloud.point_step); !problem.empty()) {
      checked.problem = problem;
      return checked;
    }
    const int axis = field.name == "x" ? 0 : field.name == "y" ? 1 : field.name == "z" ? 2 : -1;
    if (axis >= 0) {
      if (field.datatype != static_cast<uint8_t>(PointType::kFloat32) &&
          field.datatype != static_cast<uint8_t>(PointType::kFloat64)) {
        checked.problem =
            "field '" + field.name + "' is " + TypeName(field.datatype) + ": x, y and z must be FLOAT32 or FLOAT64";
        return checked;
      }
      (axis == 0 ? layout.x : axis == 1 ? layout.y : layout.z) = field;
      found[axis] = true;
    } else if (field.name == "intensity") {
      layout.intensity = field;
    }
  }
  for (int axis = 0; axis < 3; ++axis) {
    if (!found[axis]) {
      checked.problem = std::string("no field '") + "xyz"[axis] + "'";
      return checked;
    }
  }
  const uint64_t row_bytes = static_cast<uint64_t>(cloud.width) * cloud.point_step;
  if (cloud.row_step < row_bytes) {
    checked.problem = "row_step " + std::to_string(cloud.row_step) +
                      " is less than width x point_step = " + std::to_string(row_bytes);
    return checked;
  }
  const uint64_t needed = static_cast<uint64_t>(cloud.height) * cloud.row_step;
  if (cloud.size < needed) {
    checked.problem =
        "data holds " + std::to_string(cloud.size) + " bytes, height x row_step needs " + std::to_string(needed);
    return checked;
  }
  checked.layout = layout;
  return checked;
}

namespace {

// Whether `beams` beams go past a full turn (the last would point where the first does).
bool FullTurn(const CloudSliceConfig& config, size_t beams) {
  return static_cast<double>(beams) * config.angle_increment_rad > 2 * M_PI + 1e-9;
}

size_t SpanBeams(const CloudSliceConfig& config) {
  return static_cast<size_t>(
             std::floor((config.angle_max_rad - config.angle_min_rad) / config.angle_increment_rad + 1e-9)) +
         1;
}

}  // namespace

size_t SliceBeams(const CloudSliceConfig& config) {
  const size_t beams = SpanBeams(config);
  // A full turn from -pi to pi: the beam at pi is the one at -pi.
  return FullTurn(config, beams) ? static_cast<size_t>(std::round(2 * M_PI / config.angle_increment_rad)) : beams;
}

grid::LaserScan SliceCloud(const CloudView& cloud, const CloudLayout& layout, const Mount3& mount,
                           const CloudSliceConfig& config) {
  grid::LaserScan scan;
  scan.angle_min_rad = config.angle_min_rad;
  scan.angle_increment_rad = config.angle_increment_rad;
  scan.range_min_m = config.range_min_m;
  scan.range_max_m = config.range_max_m;
  const size_t beams = SliceBeams(config);
  const bool full_turn = FullTurn(config, SpanBeams(config));
  scan.ranges_m.assign(beams, std::numeric_limits<float>::infinity());
  if (layout.intensity) scan.intensities.assign(beams, 0.0f);
  // The mount is base <- Rz(yaw) Ry(pitch) Rx(roll) + (x, y, z), and the scan's plane sits at the
  // sensor's x, y, yaw: levelling by pitch and roll alone gives the point in that plane, and its
  // height in base_frame is the levelled z plus the sensor's.
  const Eigen::Matrix3d levelling = (Eigen::AngleAxisd(mount.pitch_rad, Eigen::Vector3d::UnitY()) *
                                     Eigen::AngleAxisd(mount.roll_rad, Eigen::Vector3d::UnitX()))
                                        .toRotationMatrix();
  if (cloud.width == 0) return scan;  // no points, however many rows
  for (uint32_t row = 0; row < cloud.height; ++row) {
    const uint8_t* row_start = cloud.data + static_cast<size_t>(row) * cloud.row_step;
    for (uint32_t column = 0; column < cloud.width; ++column) {
      const uint8_t* point = row_start + static_cast<size_t>(column) * cloud.point_step;
      const Eigen::Vector3d p(Read(point, layout.x), Read(point, layout.y), Read(point, layout.z));
      if (!p.allFinite()) continue;
      const Eigen::Vector3d level = levelling * p;  // may overflow to Inf: the tests below fail then
      const double height_m = level.z() + mount.z_m;
      if (!(height_m >= config.min_height_m && height_m <= config.max_height_m)) continue;
      const double x = level.x(), y = level.y();
      const double range = std::hypot(x, y);
      if (!(range >= config.range_min_m && range <= config.range_max_m)) continue;
      double index = std::round((std::atan2(y, x) - config.angle_min_rad) / config.angle_increment_rad);
      if (full_turn)
        index = std::fmod(std::fmod(index, static_cast<double>(beams)) + beams, static_cast<double>(beams));
      if (index < 0 || index >= static_cast<double>(beams)) continue;
      const size_t beam = static_cast<size_t>(index);
      if (range < scan.ranges_m[beam]) {
        scan.ranges_m[beam] = static_cast<float>(range);
        if (layout.intensity) scan.intensities[beam] = static_cast<float>(Read(point, *layout.intensity));
      }
    }
  }
  return scan;
}

}  // namespace ddslam::lidar_ingest
