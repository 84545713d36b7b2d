#pragma once
// A 3D lidar's point cloud for the cloud tests, laid out as a Velodyne driver lays its points out (x, y,
// z, intensity FLOAT32, ring UINT16: 18 bytes a point), and an organised cloud of a square room with
// vertical walls around the sensor: its rings cut the walls at the room's horizontal range.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace ddslam::testing {

// A cloud's points and declaration (sensor_msgs/PointCloud2's fields, datatype 7 FLOAT32, 4 UINT16).
struct SyntheticCloud {
  struct Field {
    std::string name;
    uint32_t offset;
    uint8_t datatype;
  };
  static constexpr uint32_t kPointStep = 18;
  uint32_t height = 1;
  std::vector<uint8_t> data;
  std::vector<Field> fields{{"x", 0, 7}, {"y", 4, 7}, {"z", 8, 7}, {"intensity", 12, 7}, {"ring", 16, 4}};

  void Add(float x, float y, float z, float intensity = 1.0f, uint16_t ring = 0) {
    const size_t at = data.size();
    data.resize(at + kPointStep);
    std::memcpy(&data[at], &x, 4);
    std::memcpy(&data[at + 4], &y, 4);
    std::memcpy(&data[at + 8], &z, 4);
    std::memcpy(&data[at + 12], &intensity, 4);
    std::memcpy(&data[at + 16], &ring, 2);
  }
  uint32_t width() const { return static_cast<uint32_t>(data.size() / kPointStep / height); }
};

// The horizontal distance from the centre of a square room of side 2 * half_side_m to its wall.
inline double SquareRoomRange(double half_side_m, double azimuth_rad) {
  return half_side_m / std::max(std::abs(std::cos(azimuth_rad)), std::abs(std::sin(azimuth_rad)));
}

// `rings` rings from lowest_deg up, step_deg apart, `columns` azimuths from -pi: one row per ring.
// A sensor pitched by `pitch_rad` (its mount Ry(pitch)) sees the level points turned by Ry(-pitch).
inline SyntheticCloud SquareRoomCloud(double half_side_m, int rings, double lowest_deg, double step_deg, int columns,
                                      double pitch_rad = 0.0) {
  const double c = std::cos(pitch_rad), s = std::sin(pitch_rad);
  SyntheticCloud cloud;
  cloud.height = static_cast<uint32_t>(rings);
  for (int ring = 0; ring < rings; ++ring) {
    const double elevation = (lowest_deg + step_deg * ring) * M_PI / 180;
    for (int column = 0; column < columns; ++column) {
      const double azimuth = -M_PI + 2 * M_PI * column / columns;
      const double range = SquareRoomRange(half_side_m, azimuth);
      const double x = range * std::cos(azimuth), y = range * std::sin(azimuth), z = range * std::tan(elevation);
      cloud.Add(static_cast<float>(c * x - s * z), static_cast<float>(y), static_cast<float>(s * x + c * z), 1.0f,
                static_cast<uint16_t>(ring));
    }
  }
  return cloud;
}

}  // namespace ddslam::testing
