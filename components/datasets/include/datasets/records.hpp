#pragma once
// What dataset readers produce: time-stamped records of the kinds a robot's drivers publish.
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "grid/geometry.hpp"
#include "grid/laser_scan.hpp"

namespace ddslam::datasets {

// A planar laser scan, ranges in metres (REP 117: +Inf for no return): the project's one scan type.
using LaserRecord = grid::LaserScan;

// A raw odometry pose (the robot's own dead reckoning) and, where known, its velocities.
struct OdometryRecord {
  double stamp_s = 0;
  grid::Pose2 pose;
  double linear_mps = 0;
  double angular_radps = 0;
};

// A reference pose (ground truth or a SLAM-corrected reference trajectory).
struct GroundTruthRecord {
  double stamp_s = 0;
  grid::Pose2 pose;
};

// Landmark sightings taken at one instant (a detector's output): id, range (m), bearing (rad).
struct LandmarkSighting {
  int id = 0;
  double range_m = 0;
  double bearing_rad = 0;
};
struct LandmarkRecord {
  double stamp_s = 0;
  std::vector<LandmarkSighting> sightings;
};

// Sightings of other robots taken at one instant (MRCLAM's barcodes of subjects 1-5): each
// sighting's id is the number of the robot seen (robot 2: its graph in namespace robot2), its range
// and bearing from this robot's base.
struct RobotSightingRecord {
  double stamp_s = 0;
  std::vector<LandmarkSighting> sightings;
};

// Differential-drive wheel encoder counters read at one instant (raw counts; they may wrap).
struct WheelTicksRecord {
  double stamp_s = 0;
  int64_t left_ticks = 0;
  int64_t right_ticks = 0;
};

// A simulated camera frame to render (camera/camera_renderer.hpp): where the robot truly was,
// how fast it turned (motion blur), and the ground truth of the frame — the markers in view and
// their true range and bearing from base_link.
struct CameraFrameRecord {
  double stamp_s = 0;
  uint64_t index = 0;  // frame number (seeds the frame's pixel noise)
  grid::Pose2 true_pose;
  double true_angular_radps = 0;
  std::vector<LandmarkSighting> visible;
};

// A 3D lidar's organised cloud (the simulator's multi-ring laser): `rings` rows of `columns` points,
// x, y, z in metres in the laser's frame, NaN where a beam had no return; row r is the r-th ring
// from the lowest.
struct CloudRecord {
  double stamp_s = 0;
  uint32_t rings = 0, columns = 0;
  std::vector<float> xyz;  // rings * columns * 3
};

// An IMU sample as sensor_msgs/Imu carries it, planar part: the body's yaw rate, its linear
// acceleration (gravity included: z reads +g at rest) and, from an IMU with its own filter, its yaw.
struct ImuRecord {
  double stamp_s = 0;
  double angular_velocity_z_radps = 0;
  double accel_x_mps2 = 0, accel_y_mps2 = 0, accel_z_mps2 = 9.80665;
  std::optional<double> yaw_rad;  // nullopt: no orientation
};

// A recorded message to publish as it was recorded (a rosbag2 recording's CDR bytes, already checked
// against the IDL): what it is, and its header stamp.
struct ForwardedRecord {
  enum class Kind { kScan, kOdometry, kImage, kCompressedImage, kCameraInfo, kImu, kCloud };
  double stamp_s = 0;
  Kind kind = Kind::kScan;
  std::shared_ptr<const std::vector<uint8_t>> cdr;
};

using Record = std::variant<LaserRecord, OdometryRecord, GroundTruthRecord, LandmarkRecord, WheelTicksRecord,
                            CameraFrameRecord, ForwardedRecord, CloudRecord, ImuRecord, RobotSightingRecord>;

double StampOf(const Record& record);

// A malformed or unreadable dataset: what() is "FILE:LINE: what was expected".
class DatasetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace ddslam::datasets
