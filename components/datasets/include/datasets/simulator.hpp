#pragma once
// The micro-simulator (the FastSLAM / TurtleBot3 paper evaluates on one too): a world of wall
// polylines and point landmarks in a YAML file, a differential-drive robot driving its waypoints,
// and what its drivers would report: odometry integrated from noisy wheel velocities, laser scans
// cast against the walls, range/bearing sightings of the landmarks in view, and the ground truth.
// Deterministic for a given seed. The result is a dataset like any other (datasets/dataset.hpp):
// `ddslam run config/sim/room.yaml --backend fastslam` runs it through the real processes.
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "datasets/records.hpp"

namespace ddslam {
class ConfigTree;
}

namespace ddslam::datasets {

// A pinhole camera on the robot (the `camera:` section): what the simulator renders in place of
// the direct landmark sensor when enabled.
struct SimulatedCamera {
  bool enabled = false;
  double rate_hz = 5;
  int width_px = 640;
  int height_px = 480;
  double fx_px = 500, fy_px = 500, cx_px = 319.5, cy_px = 239.5;
  grid::Pose2 mount;       // on the robot (x forward, y left, yaw), optical axis level with the floor
  double height_m = 0.25;  // optical centre above the floor
  double exposure_s = 0.01;
  double brightness = 1.0;   // gain on every pixel (0.3: a dim room)
  double noise_sigma = 2.0;  // Gaussian pixel noise, grey levels
  bool motion_blur = true;   // horizontal blur of |turn rate| * exposure * fx pixels
  bool colour = false;       // bgr8 frames, else mono8
};

// The ArUco markers at the landmarks (the `markers:` section).
struct SimulatedMarkers {
  double size_m = 0.25;  // side of the black square
  std::string dictionary = "DICT_6X6_250";
  double height_m = 0.25;           // centre above the floor
  double max_view_angle_rad = 1.3;  // seen only this far off its face's normal
  double wall_height_m = 1.0;       // how tall the rendered walls are
  // id -> the direction the marker faces (a marker on a wall); a landmark not listed is a post
  // whose marker faces the camera from every side.
  std::map<int, double> facing_rad;
};

// What a real low-cost lidar does that an ideal one does not (the `laser:` keys below `sweep_s`),
// measured on a TurtleBot3's LDS-01: range noise that grows with range, beams with no return (by
// range, and on dark surfaces), isolated spikes, and a message that does not declare the sweep.
// The defaults are the ideal laser, so a world that sets none of them is unchanged.
struct LaserImperfections {
  double angle_min_rad = std::numeric_limits<double>::quiet_NaN();  // NaN: the fov centred ahead
  double range_min_m = 0.05;
  double range_sigma_per_m = 0.0;         // sigma = range_sigma_m + this * range
  bool no_return_is_zero = false;         // a beam with no return reads 0 (the LDS-01), else +Inf (REP 117)
  double dropout_at_range_max = 0.0;      // chance of no return, growing linearly with range to this
  double dark_surface_dropout_max = 0.0;  // each wall segment loses its returns with a chance drawn in [0, this]
  double spike_probability = 0.0;         // a return replaced by a uniform range in [range_min, range_max]
  // The time_increment the message declares (the LDS-01 driver: 2.99e-5 s for a 0.2 s sweep); < 0:
  // the true one, sweep_s / (beams - 1).
  double declared_time_increment_s = -1.0;
  // How the LDS-01's ROS 2 driver publishes a turn: stamped when the turn has been read (the last
  // beam's time, not the first's) and its array filled backwards (ranges[n - 1 - k] is the k-th beam
  // measured; the directions stay those of the array).
  bool stamped_at_last_beam = false;
  bool reverse_chronological = false;
};

// An IMU on the robot's base (the `imu:` section; off while rate_hz is 0): a MEMS gyro's yaw rate
// reads the true rate + bias + N(0, gyro_sigma), the bias starting at gyro_bias_radps and walking by
// N(0, gyro_bias_walk * sqrt(dt)) per sample; the accelerometer the true dv/dt and v * w, and g, each
// + N(0, accel_sigma). With `orientation` it also reports a yaw, as an IMU with its own filter and no
// magnetometer does: its measured rates integrated from 0 at the start (so it drifts with the bias).
struct SimulatedImu {
  double rate_hz = 0;
  bool orientation = false;
  double gyro_sigma_radps = 0.003;
  double gyro_bias_radps = 0.01;
  double gyro_bias_walk_radps_per_sqrt_s = 1e-4;
  double accel_sigma_mps2 = 0.05;
};

// Wheels that slip (the `robot.` keys below): they report every turn turn_slip_relative larger than
// the robot makes (a skidding base), and slip events (a wheel spinning on a wet patch) start at a
// mean of events_per_min while driving, each adding +-event_rate_radps to the wheels' turn rate for
// event_s. The gyro sees none of it.
struct WheelSlip {
  double turn_slip_relative = 0.0;
  double events_per_min = 0.0;
  double event_s = 0.5;
  double event_rate_radps = 0.5;
};

// What the landmark detector reads as a sighting's id: the worlds that break known association
// (config/sim/association_*.yaml). Drawn from a generator of their own: worlds without them are unchanged.
struct SightingIds {
  int reported_id = -1;            // >= 0: every sighting carries this id (posts that all look alike)
  std::map<int, int> aliases;      // landmark -> the id its marker carries (two markers printed with one id)
  double misread_probability = 0;  // a sighting's id replaced by another landmark's, uniformly (blur)
};

// A landmark carried elsewhere during the run (a marker moved).
struct LandmarkMove {
  double at_s = 0;  // from the start of the run
  grid::Point2 to;
};

// Everything a world file holds (the `simulation` section; config/sim/room.yaml lists every key).
struct SimulationConfig {
  uint64_t seed = 1;
  double duration_s = 120;
  double odometry_rate_hz = 20;
  double scan_rate_hz = 5;
  double landmark_rate_hz = 5;
  // The robot: starts at `start`, drives to each waypoint in turn (then from the first again).
  grid::Pose2 start;
  std::vector<grid::Point2> waypoints;
  double speed_mps = 0.3;
  double turn_rate_radps = 0.8;
  double waypoint_tolerance_m = 0.15;
  // The robot stands still this long before it drives, and this long at each waypoint reached (a real
  // robot's start and stops: where a gyro's bias is learned).
  double still_at_start_s = 0.0;
  double pause_at_waypoint_s = 0.0;
  // Odometry noise: each step's v and omega are scaled by (1 + N(0, relative)), and omega is off by
  // a bias per metre driven (wheels of slightly different radii), so dead reckoning drifts as a
  // real robot's does.
  double linear_noise_relative = 0.05;
  double angular_noise_relative = 0.05;
  double angular_bias_rad_per_m = 0.02;
  WheelSlip slip;
  SimulatedImu imu;
  // The laser (on the robot at `laser_mount`): `laser_beams` over `laser_fov_rad` centred ahead.
  grid::Pose2 laser_mount;
  int laser_beams = 360;
  double laser_fov_rad = 6.2657;  // 359 degrees
  double laser_range_max_m = 8.0;
  double laser_range_sigma_m = 0.01;
  // Time from the first beam to the last (a spinning lidar: 1 / scan rate); 0: every beam at the stamp.
  double laser_sweep_s = 0.0;
  LaserImperfections laser_imperfections;
  // A multi-ring laser (a 3D lidar such as a 16-ring VLP-16): with cloud_rings > 0 each scan also
  // comes as an organised cloud (CloudRecord) of that many rings, from cloud_lowest_deg up,
  // cloud_ring_step_deg apart, at the planar scan's azimuths and ranges: a ring cuts a wall at the
  // scan's range (walls wall_height_m tall), or the floor cloud_height_m below the laser first.
  int cloud_rings = 0;
  double cloud_lowest_deg = -15.0;
  double cloud_ring_step_deg = 2.0;
  double cloud_height_m = 0.4;
  double wall_height_m = 2.5;
  // The landmark detector: landmarks in range, inside the field of view and not behind a wall.
  double sighting_range_max_m = 4.0;
  double sighting_fov_rad = 2.0;
  double sighting_range_sigma_m = 0.05;
  double sighting_bearing_sigma_rad = 0.02;
  SightingIds sighting_ids;
  std::map<int, LandmarkMove> landmark_moves;  // the landmarks' truth is where they end
  SimulatedCamera camera;
  SimulatedMarkers markers;
  // The world: wall segments (from polylines) and landmark id -> position.
  std::vector<std::pair<grid::Point2, grid::Point2>> walls;
  std::map<int, grid::Point2> landmarks;
};

// Reads the `simulation` section; throws ConfigError naming the file, line and key.
SimulationConfig LoadSimulationConfig(const ConfigTree& tree);

// A world file's layers: a top-level `extends: OTHER.yaml` (beside it) loads that world first, this
// file's keys then replacing its (config/sim/room_imu.yaml is the room with an IMU). Throws ConfigError
// naming the file for a missing base or a chain deeper than 8 (a cycle).
void LoadWorldFile(ConfigTree& tree, const std::string& path);

// Several robots in one world (the `simulation.robots` list, config/sim/two_rooms_team.yaml): each
// entry holds robot N's own keys (`seed`, and any key of the `robot` section: start, waypoints,
// speed_mps, ...), over the world's. The robots drive the same walls and landmarks and do not see
// each other. The number of robots (1 without a list); throws ConfigError naming the file and line
// for a list that is empty or not a list.
int SimulatedRobotCount(const ConfigTree& tree);
// Applies robot `robot`'s (1-based) entry over the world's keys, each naming its file, line and
// entry in errors (an unknown key is refused by ConfigTree::RejectUnknown). Throws ConfigError for
// a robot the world does not have.
void SelectSimulatedRobot(ConfigTree& tree, int robot);

// What the simulation produced: records in stamp order (OdometryRecord: the noisy dead reckoning;
// LaserRecord; LandmarkRecord, or CameraFrameRecord with the camera enabled; ImuRecord with the IMU
// on), the robot's true poses at the odometry rate, the landmarks.
struct SimulationOutput {
  std::vector<Record> records;
  std::vector<GroundTruthRecord> ground_truth;
  std::map<int, grid::Point2> landmarks;
};
SimulationOutput Simulate(const SimulationConfig& config);

// The simulated camera's view of one marker: its black square's corners in pixels (top-left,
// top-right, bottom-right, bottom-left as seen, OpenCV's order) and its true range and bearing from
// the robot's base.
struct MarkerView {
  int id = 0;
  double corners_px[4][2] = {};
  double distance_m = 0;        // from the camera
  bool whole_in_frame = false;  // else partly outside the image: drawn, not in the ground truth
  LandmarkSighting truth;
};
// The markers the camera sees from `robot` (true pose): in front, inside the image, facing the
// camera within max_view_angle_rad, their centre not behind a wall; farthest first.
std::vector<MarkerView> VisibleMarkers(const SimulationConfig& config, const grid::Pose2& robot);

// Where the camera's optical centre is in the world (x, y, yaw) for a robot pose.
grid::Pose2 CameraPose(const SimulationConfig& config, const grid::Pose2& robot);

// The nearest wall along a ray from `origin`, or +Inf.
double CastRay(const SimulationConfig& config, const grid::Point2& origin, double yaw_rad);

// True if `path` is a YAML file with a top-level `simulation:` section (or `extends:`, a world built on another).
bool IsSimulationWorld(const std::string& path);

}  // namespace ddslam::datasets
