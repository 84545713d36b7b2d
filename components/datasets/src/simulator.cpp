// The micro-simulator (see simulator.hpp).
#include "datasets/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <random>

#include "common/config.hpp"
#include "odometry/kinematics.hpp"

namespace ddslam::datasets {
namespace {

std::vector<grid::Point2> Points(const ConfigSection& s, const std::string& key, const std::vector<double>& flat) {
  if (flat.size() % 2 != 0) s.Fail(key, "expected x, y pairs (an even count of numbers)");
  std::vector<grid::Point2> out;
  for (size_t i = 0; i + 1 < flat.size(); i += 2) out.push_back({flat[i], flat[i + 1]});
  return out;
}

grid::Pose2 GetPose(const ConfigSection& s, const std::string& key, const grid::Pose2& fallback) {
  std::vector<double> v = {fallback.x_m, fallback.y_m, fallback.yaw_rad};
  s.Get(key, v, 3);
  return {v[0], v[1], v[2]};
}

// Distance along the ray from `origin` in direction (dx, dy) (unit) to the segment, if it hits it:
// origin + t d = a + u (b - a), t >= 0, u in [0, 1] (Cramer's rule on the 2x2 system).
std::optional<double> RayHitsSegment(const grid::Point2& origin, double dx, double dy, const grid::Point2& a,
                                     const grid::Point2& b) {
  const double ex = b.x_m - a.x_m, ey = b.y_m - a.y_m;
  const double det = dx * (-ey) - dy * (-ex);
  if (std::abs(det) < 1e-12) return std::nullopt;  // parallel
  const double rx = a.x_m - origin.x_m, ry = a.y_m - origin.y_m;
  const double t = (rx * (-ey) - ry * (-ex)) / det;
  const double u = (dx * ry - dy * rx) / det;
  if (t < 0 || u < 0 || u > 1) return std::nullopt;
  return t;
}

// The velocity command that drives toward `target`: turn on the spot when facing away, else drive
// while steering (omega proportional to the heading error, limited to the turn rate).
std::pair<double, double> Steer(const SimulationConfig& c, const grid::Pose2& pose, const grid::Point2& target) {
  const double error = grid::WrapAngle(std::atan2(target.y_m - pose.y_m, target.x_m - pose.x_m) - pose.yaw_rad);
  const double w = std::clamp(2.0 * error, -c.turn_rate_radps, c.turn_rate_radps);
  const double v = std::abs(error) > 0.6 ? 0.0 : c.speed_mps * std::cos(error);
  return {v, w};
}

void LoadCamera(const ConfigSection& s, SimulationConfig& c) {
  const ConfigSection cam = s.Sub("camera");
  SimulatedCamera& k = c.camera;
  cam.Get("enabled", k.enabled);
  cam.Get("rate_hz", k.rate_hz, 0.1, 200.0);
  cam.GetInt("width_px", k.width_px, 16, 8192);
  cam.GetInt("height_px", k.height_px, 16, 8192);
  k.cx_px = (k.width_px - 1) / 2.0;
  k.cy_px = (k.height_px - 1) / 2.0;
  cam.Get("fx_px", k.fx_px, 1.0, 1e5);
  cam.Get("fy_px", k.fy_px, 1.0, 1e5);
  cam.Get("cx_px", k.cx_px, 0.0, k.width_px);
  cam.Get("cy_px", k.cy_px, 0.0, k.height_px);
  k.mount = GetPose(cam, "mount", k.mount);
  cam.Get("height_m", k.height_m, 0.0, 10.0);
  cam.Get("exposure_s", k.exposure_s, 0.0, 1.0);
  cam.Get("brightness", k.brightness, 0.0, 10.0);
  cam.Get("noise_sigma", k.noise_sigma, 0.0, 100.0);
  cam.Get("motion_blur", k.motion_blur);
  cam.Get("colour", k.colour);
  const ConfigSection m = s.Sub("markers");
  m.Get("size_m", c.markers.size_m, 0.01, 10.0);
  m.Get("dictionary", c.markers.dictionary);
  m.Get("height_m", c.markers.height_m, 0.0, 10.0);
  m.Get("max_view_angle_rad", c.markers.max_view_angle_rad, 0.0, M_PI / 2);
  m.Get("wall_height_m", c.markers.wall_height_m, 0.01, 100.0);
}

}  // namespace

namespace {

// The nearest wall segment along a ray: its distance (+Inf for none) and index (-1 for none).
struct RayHit {
  double range_m = std::numeric_limits<double>::infinity();
  int wall = -1;
};

RayHit CastRayToWall(const SimulationConfig& c, const grid::Point2& origin, double yaw_rad) {
  const double dx = std::cos(yaw_rad), dy = std::sin(yaw_rad);
  RayHit hit;
  for (size_t i = 0; i < c.walls.size(); ++i) {
    const auto t = RayHitsSegment(origin, dx, dy, c.walls[i].first, c.walls[i].second);
    if (t && *t < hit.range_m) hit = {*t, static_cast<int>(i)};
  }
  return hit;
}

}  // namespace

double CastRay(const SimulationConfig& c, const grid::Point2& origin, double yaw_rad) {
  return CastRayToWall(c, origin, yaw_rad).range_m;
}

grid::Pose2 CameraPose(const SimulationConfig& c, const grid::Pose2& robot) {
  return grid::Compose(robot, c.camera.mount);
}

std::vector<MarkerView> VisibleMarkers(const SimulationConfig& c, const grid::Pose2& robot) {
  const SimulatedCamera& k = c.camera;
  const grid::Pose2 cam = CameraPose(c, robot);
  const double cos_yaw = std::cos(cam.yaw_rad), sin_yaw = std::sin(cam.yaw_rad);
  const double half = c.markers.size_m / 2;
  std::vector<MarkerView> views;
  for (const auto& [id, p] : c.landmarks) {
    const double to_cam_x = cam.x_m - p.x_m, to_cam_y = cam.y_m - p.y_m;
    const double horizontal_m = std::hypot(to_cam_x, to_cam_y);
    if (horizontal_m < 0.05) continue;
    // The face's normal: a wall marker's own; a post's turns to the camera.
    const auto facing = c.markers.facing_rad.find(id);
    const double nx = facing != c.markers.facing_rad.end() ? std::cos(facing->second) : to_cam_x / horizontal_m;
    const double ny = facing != c.markers.facing_rad.end() ? std::sin(facing->second) : to_cam_y / horizontal_m;
    if ((nx * to_cam_x + ny * to_cam_y) / horizontal_m < std::cos(c.markers.max_view_angle_rad)) continue;
    // Behind a wall: a wall crosses the line of sight before the marker (which sits 1 cm off its wall).
    if (CastRay(c, {cam.x_m, cam.y_m}, std::atan2(-to_cam_y, -to_cam_x)) < horizontal_m - 0.02) continue;
    // The black square's corners as seen: right along (-ny, nx), up along z.
    const double tx = -ny, ty = nx;
    const double signs[4][2] = {{-1, 1}, {1, 1}, {1, -1}, {-1, -1}};  // (right, up): TL, TR, BR, BL
    MarkerView v;
    v.id = id;
    bool in_front = true;
    for (int i = 0; i < 4; ++i) {
      const double wx = p.x_m + signs[i][0] * half * tx, wy = p.y_m + signs[i][0] * half * ty;
      const double wz = c.markers.height_m + signs[i][1] * half;
      const double dx = wx - cam.x_m, dy = wy - cam.y_m;
      const double forward = cos_yaw * dx + sin_yaw * dy, left = -sin_yaw * dx + cos_yaw * dy, up = wz - k.height_m;
      if (forward < 0.05) in_front = false;
      // Optical frame (REP 103 camera: x right, y down, z forward), pinhole projection.
      v.corners_px[i][0] = k.fx_px * (-left / std::max(forward, 0.05)) + k.cx_px;
      v.corners_px[i][1] = k.fy_px * (-up / std::max(forward, 0.05)) + k.cy_px;
    }
    if (!in_front) continue;
    bool inside = true, touches = false;
    for (const auto& corner : v.corners_px) {
      const bool in = corner[0] >= 2 && corner[0] <= k.width_px - 3 && corner[1] >= 2 && corner[1] <= k.height_px - 3;
      inside = inside && in;
      touches = touches || (corner[0] > -k.width_px && corner[0] < 2 * k.width_px);
    }
    if (!touches) continue;
    v.distance_m = std::hypot(horizontal_m, c.markers.height_m - k.height_m);
    const double rx = p.x_m - robot.x_m, ry = p.y_m - robot.y_m;
    v.truth = {id, std::hypot(rx, ry), grid::WrapAngle(std::atan2(ry, rx) - robot.yaw_rad)};
    v.whole_in_frame = inside;
    views.push_back(v);
  }
  std::sort(views.begin(), views.end(),
            [](const MarkerView& a, const MarkerView& b) { return a.distance_m > b.distance_m; });
  return views;
}

namespace {

// The `laser:` keys of a real lidar's imperfections (LaserImperfections).
void LoadLaserImperfections(const ConfigSection& laser, SimulationConfig& c) {
  LaserImperfections& m = c.laser_imperfections;
  laser.Get("angle_min_rad", m.angle_min_rad, -2 * M_PI, 2 * M_PI);  // absent: stays NaN (centred)
  laser.Get("range_min_m", m.range_min_m, 0.0, 10.0);
  if (!(m.range_min_m < c.laser_range_max_m)) laser.Fail("range_min_m", "must be below range_max_m");
  laser.Get("range_sigma_per_m", m.range_sigma_per_m, 0.0, 1.0);
  laser.Get("no_return_is_zero", m.no_return_is_zero);
  laser.Get("dropout_at_range_max", m.dropout_at_range_max, 0.0, 1.0);
  laser.Get("dark_surface_dropout_max", m.dark_surface_dropout_max, 0.0, 1.0);
  laser.Get("spike_probability", m.spike_probability, 0.0, 1.0);
  laser.Get("declared_time_increment_s", m.declared_time_increment_s, -1.0, 1.0);
  laser.Get("stamped_at_last_beam", m.stamped_at_last_beam);
  laser.Get("reverse_chronological", m.reverse_chronological);
}

// The robot's stops and slipping wheels (`robot:`), and the IMU (`imu:`).
void LoadRobotImperfections(const ConfigSection& robot, const ConfigSection& imu, SimulationConfig& c) {
  robot.Get("still_at_start_s", c.still_at_start_s, 0.0, 1e6);
  robot.Get("pause_at_waypoint_s", c.pause_at_waypoint_s, 0.0, 1e6);
  robot.Get("turn_slip_relative", c.slip.turn_slip_relative, -0.9, 10.0);
  robot.Get("slip_events_per_min", c.slip.events_per_min, 0.0, 600.0);
  robot.Get("slip_event_s", c.slip.event_s, 1e-3, 60.0);
  robot.Get("slip_event_rate_radps", c.slip.event_rate_radps, 0.0, 10.0);
  SimulatedImu& u = c.imu;
  imu.Get("rate_hz", u.rate_hz, 0.0, 2000.0);
  imu.Get("gyro_sigma_radps", u.gyro_sigma_radps, 0.0, 10.0);
  imu.Get("gyro_bias_radps", u.gyro_bias_radps, -10.0, 10.0);
  imu.Get("gyro_bias_walk_radps_per_sqrt_s", u.gyro_bias_walk_radps_per_sqrt_s, 0.0, 10.0);
  imu.Get("accel_sigma_mps2", u.accel_sigma_mps2, 0.0, 100.0);
  imu.Get("orientation", u.orientation);
}

// A landmark id named as a key under `section` (`name`), which the world must hold.
int WorldLandmark(const ConfigSection& section, const std::string& name, const SimulationConfig& c) {
  char* end = nullptr;
  const long id = std::strtol(name.c_str(), &end, 10);
  if (end == name.c_str() || *end != '\0' || id < 0 || c.landmarks.count(static_cast<int>(id)) == 0)
    section.Fail(name, "not a landmark of the world");
  return static_cast<int>(id);
}

// `landmark_sensor:`'s ids as read (SightingIds): reported_id, misread_probability, id_aliases.
void LoadSightingIds(const ConfigTree& tree, const ConfigSection& sightings, SimulationConfig& c) {
  SightingIds& ids = c.sighting_ids;
  sightings.GetInt("reported_id", ids.reported_id, -1, 1000000);
  sightings.Get("misread_probability", ids.misread_probability, 0.0, 1.0);
  const ConfigSection aliases = sightings.Sub("id_aliases");
  for (const std::string& key : tree.KeysUnder("simulation.landmark_sensor.id_aliases")) {
    const std::string name = key.substr(std::string("simulation.landmark_sensor.id_aliases.").size());
    int carried = 0;
    aliases.GetInt(name, carried, 0, 1000000);
    ids.aliases[WorldLandmark(aliases, name, c)] = carried;
  }
}

// `landmark_moves:` (id: [at_s, x_m, y_m]).
void LoadLandmarkMoves(const ConfigTree& tree, const ConfigSection& s, SimulationConfig& c) {
  const ConfigSection moves = s.Sub("landmark_moves");
  for (const std::string& key : tree.KeysUnder("simulation.landmark_moves")) {
    const std::string name = key.substr(std::string("simulation.landmark_moves.").size());
    std::vector<double> move;
    moves.Get(name, move);
    if (move.size() != 3 || !(move[0] >= 0)) moves.Fail(name, "expected [at_s >= 0, x_m, y_m]");
    c.landmark_moves[WorldLandmark(moves, name, c)] = {move[0], {move[1], move[2]}};
  }
}

}  // namespace

SimulationConfig LoadSimulationConfig(const ConfigTree& tree) {
  SimulationConfig c;
  const ConfigSection s(tree, "simulation");
  s.GetInt<uint64_t>("seed", c.seed, 0, std::numeric_limits<int64_t>::max());
  s.Get("duration_s", c.duration_s, 1e-3, 1e6);
  s.Get("odometry_rate_hz", c.odometry_rate_hz, 0.1, 1000.0);
  s.Get("scan_rate_hz", c.scan_rate_hz, 0.0, 100.0);
  s.Get("landmark_rate_hz", c.landmark_rate_hz, 0.0, 100.0);
  const ConfigSection robot = s.Sub("robot");
  c.start = GetPose(robot, "start", c.start);
  std::vector<double> waypoints;
  robot.Get("waypoints", waypoints);
  c.waypoints = Points(robot, "waypoints", waypoints);
  if (c.waypoints.empty()) robot.Fail("waypoints", "the robot needs at least one waypoint");
  robot.Get("speed_mps", c.speed_mps, 0.0, 10.0);
  robot.Get("turn_rate_radps", c.turn_rate_radps, 1e-3, 10.0);
  robot.Get("waypoint_tolerance_m", c.waypoint_tolerance_m, 1e-3, 10.0);
  robot.Get("linear_noise_relative", c.linear_noise_relative, 0.0, 1.0);
  robot.Get("angular_noise_relative", c.angular_noise_relative, 0.0, 1.0);
  robot.Get("angular_bias_rad_per_m", c.angular_bias_rad_per_m, -1.0, 1.0);
  LoadRobotImperfections(robot, s.Sub("imu"), c);
  const ConfigSection laser = s.Sub("laser");
  c.laser_mount = GetPose(laser, "mount", c.laser_mount);
  laser.GetInt("beams", c.laser_beams, 2, 100000);
  laser.Get("fov_rad", c.laser_fov_rad, 1e-3, 2 * M_PI);
  laser.Get("range_max_m", c.laser_range_max_m, 0.1, 1000.0);
  laser.Get("range_sigma_m", c.laser_range_sigma_m, 0.0, 10.0);
  laser.Get("sweep_s", c.laser_sweep_s, 0.0, 1.0);
  LoadLaserImperfections(laser, c);
  laser.GetInt("cloud_rings", c.cloud_rings, 0, 1024);
  laser.Get("cloud_lowest_deg", c.cloud_lowest_deg, -90.0, 90.0);
  laser.Get("cloud_ring_step_deg", c.cloud_ring_step_deg, 0.01, 90.0);
  laser.Get("cloud_height_m", c.cloud_height_m, 0.0, 100.0);
  laser.Get("wall_height_m", c.wall_height_m, 0.0, 1000.0);
  if (c.cloud_rings > 0 && c.cloud_lowest_deg + c.cloud_ring_step_deg * (c.cloud_rings - 1) > 90.0)
    laser.Fail("cloud_ring_step_deg", "the top ring would point past the vertical");
  const ConfigSection sightings = s.Sub("landmark_sensor");
  sightings.Get("range_max_m", c.sighting_range_max_m, 0.1, 1000.0);
  sightings.Get("fov_rad", c.sighting_fov_rad, 1e-3, 2 * M_PI);
  sightings.Get("range_sigma_m", c.sighting_range_sigma_m, 0.0, 10.0);
  sightings.Get("bearing_sigma_rad", c.sighting_bearing_sigma_rad, 0.0, 10.0);
  for (const std::string& key : tree.KeysUnder("simulation.walls")) {
    const std::string name = key.substr(std::string("simulation.walls.").size());
    std::vector<double> flat;
    s.Sub("walls").Get(name, flat);
    const std::vector<grid::Point2> line = Points(s.Sub("walls"), name, flat);
    if (line.size() < 2) s.Sub("walls").Fail(name, "a wall needs at least two points");
    for (size_t i = 0; i + 1 < line.size(); ++i) c.walls.emplace_back(line[i], line[i + 1]);
  }
  for (const std::string& key : tree.KeysUnder("simulation.landmarks")) {
    const std::string name = key.substr(std::string("simulation.landmarks.").size());
    const ConfigSection landmarks = s.Sub("landmarks");
    char* end = nullptr;
    const long id = std::strtol(name.c_str(), &end, 10);
    if (end == name.c_str() || *end != '\0' || id < 0 || id > 1000000) landmarks.Fail(name, "ids are integers >= 0");
    std::vector<double> xy;
    landmarks.Get(name, xy);
    if (xy.size() != 2 && xy.size() != 3) landmarks.Fail(name, "expected [x_m, y_m] or [x_m, y_m, facing_rad]");
    c.landmarks[static_cast<int>(id)] = {xy[0], xy[1]};
    if (xy.size() == 3) c.markers.facing_rad[static_cast<int>(id)] = xy[2];
  }
  LoadSightingIds(tree, sightings, c);
  LoadLandmarkMoves(tree, s, c);
  LoadCamera(s, c);
  return c;
}

namespace {

// Each wall segment's chance of returning nothing (a dark surface), drawn once per world.
std::vector<double> SurfaceDropouts(const SimulationConfig& c, std::mt19937_64& rng) {
  std::vector<double> chance(c.walls.size(), 0.0);
  if (c.laser_imperfections.dark_surface_dropout_max <= 0) return chance;
  std::uniform_real_distribution<double> up_to(0.0, c.laser_imperfections.dark_surface_dropout_max);
  for (double& p : chance) p = up_to(rng);
  return chance;
}

// One beam's reading of the true hit, as the laser reports it: Gaussian noise drawn from the
// world's generator for every beam (as an ideal laser's always was), the imperfections from the
// laser's own.
float SimulateBeam(const SimulationConfig& c, const RayHit& hit, const std::vector<double>& surfaces,
                   std::mt19937_64& rng, std::normal_distribution<double>& unit, std::mt19937_64& laser_rng) {
  const LaserImperfections& m = c.laser_imperfections;
  const double measured_m = hit.range_m + (c.laser_range_sigma_m + m.range_sigma_per_m * hit.range_m) * unit(rng);
  const float none = m.no_return_is_zero ? 0.0f : std::numeric_limits<float>::infinity();
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  if (m.spike_probability > 0 && uniform(laser_rng) < m.spike_probability) {
    return static_cast<float>(m.range_min_m + uniform(laser_rng) * (c.laser_range_max_m - m.range_min_m));
  }
  if (!(measured_m <= c.laser_range_max_m)) return none;
  if (m.dropout_at_range_max > 0 && uniform(laser_rng) < m.dropout_at_range_max * hit.range_m / c.laser_range_max_m) {
    return none;
  }
  const double dark = hit.wall >= 0 ? surfaces[static_cast<size_t>(hit.wall)] : 0.0;
  if (dark > 0 && uniform(laser_rng) < dark) return none;
  return static_cast<float>(std::max(measured_m, m.range_min_m));
}

// One scan stamped `stamp_s` (its first beam's time): each beam cast from where the laser is when
// it leaves (`truth_at(dt)`, the true pose dt after the stamp, over sweep_s).
template <typename TruthAt>
LaserRecord SimulateScan(const SimulationConfig& c, double stamp_s, const grid::Pose2& truth, const TruthAt& truth_at,
                         const std::vector<double>& surfaces, std::mt19937_64& rng,
                         std::normal_distribution<double>& unit, std::mt19937_64& laser_rng) {
  const LaserImperfections& m = c.laser_imperfections;
  LaserRecord scan;
  scan.stamp_s = stamp_s;  // the first beam's time (ROS LaserScan convention)
  scan.angle_min_rad = std::isnan(m.angle_min_rad) ? -c.laser_fov_rad / 2 : m.angle_min_rad;
  scan.angle_increment_rad = c.laser_fov_rad / (c.laser_beams - 1);
  scan.range_min_m = m.range_min_m;
  scan.range_max_m = c.laser_range_max_m;
  const double true_increment_s = c.laser_sweep_s / (c.laser_beams - 1);
  scan.time_increment_s = m.declared_time_increment_s >= 0 ? m.declared_time_increment_s : true_increment_s;
  if (m.stamped_at_last_beam) scan.stamp_s = stamp_s + c.laser_sweep_s;
  scan.ranges_m.assign(static_cast<size_t>(c.laser_beams), 0.0f);
  for (int k = 0; k < c.laser_beams; ++k) {
    // The k-th beam measured leaves the laser k * time_increment after the first, from where the
    // robot is then, in the direction of the array entry it is written to.
    const int i = m.reverse_chronological ? c.laser_beams - 1 - k : k;
    const grid::Pose2 laser =
        grid::Compose(c.laser_sweep_s > 0 ? truth_at(k * true_increment_s) : truth, c.laser_mount);
    const double a = scan.angle_min_rad + i * scan.angle_increment_rad;
    scan.ranges_m[static_cast<size_t>(i)] =
        SimulateBeam(c, CastRayToWall(c, {laser.x_m, laser.y_m}, laser.yaw_rad + a), surfaces, rng, unit, laser_rng);
  }
  return scan;
}

// The scan as a multi-ring laser sees it (SimulationConfig::cloud_rings): each ring cuts the wall
// at the scan's horizontal range, unless it meets the floor first or passes over the wall.
CloudRecord CloudOf(const SimulationConfig& c, const LaserRecord& scan) {
  CloudRecord cloud;
  cloud.stamp_s = scan.stamp_s;
  cloud.rings = static_cast<uint32_t>(c.cloud_rings);
  cloud.columns = static_cast<uint32_t>(scan.ranges_m.size());
  cloud.xyz.reserve(static_cast<size_t>(cloud.rings) * cloud.columns * 3);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int ring = 0; ring < c.cloud_rings; ++ring) {
    const double elevation = (c.cloud_lowest_deg + c.cloud_ring_step_deg * ring) * M_PI / 180;
    for (size_t i = 0; i < scan.ranges_m.size(); ++i) {
      const double a = scan.angle_min_rad + static_cast<double>(i) * scan.angle_increment_rad;
      double horizontal = scan.ranges_m[i];
      double z = horizontal * std::tan(elevation);
      if (elevation < 0 && c.cloud_height_m / std::tan(-elevation) < horizontal) {  // the floor first
        horizontal = c.cloud_height_m / std::tan(-elevation);
        z = -c.cloud_height_m;
      }
      const bool hit = std::isfinite(horizontal) && horizontal > 0 && c.cloud_height_m + z <= c.wall_height_m &&
                       std::hypot(horizontal, z) <= c.laser_range_max_m;
      cloud.xyz.push_back(hit ? static_cast<float>(horizontal * std::cos(a)) : nan);
      cloud.xyz.push_back(hit ? static_cast<float>(horizontal * std::sin(a)) : nan);
      cloud.xyz.push_back(hit ? static_cast<float>(z) : nan);
    }
  }
  return cloud;
}

// Where the robot is on its route: the waypoint it drives to, and how long it still stands.
struct RouteState {
  size_t goal = 0;
  double pause_left_s = 0;
};

// The wheels' slip events (WheelSlip), drawn from a generator of their own so a world without them
// keeps every number it had.
class SlipEvents {
 public:
  SlipEvents(const WheelSlip& slip, uint64_t seed) : slip_(slip), rng_(seed) {}

  // The turn rate the wheels add over the next dt_s while driving at v_mps.
  double ExtraRate(double v_mps, double dt_s) {
    if (slip_.events_per_min <= 0) return 0.0;
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    if (left_s_ <= 0 && v_mps > 0 && uniform(rng_) < slip_.events_per_min / 60.0 * dt_s) {
      left_s_ = slip_.event_s;
      sign_ = uniform(rng_) < 0.5 ? -1.0 : 1.0;
    }
    if (left_s_ <= 0) return 0.0;
    left_s_ -= dt_s;
    return sign_ * slip_.event_rate_radps;
  }

 private:
  WheelSlip slip_;
  std::mt19937_64 rng_;
  double left_s_ = 0, sign_ = 1;
};

// The IMU (SimulatedImu): its samples while the robot moves at a constant true (v, w), from a
// generator of its own.
class ImuModel {
 public:
  ImuModel(const SimulatedImu& imu, uint64_t seed, double first_s)
      : imu_(imu), rng_(seed), bias_radps_(imu.gyro_bias_radps), first_s_(first_s) {}

  // The samples stamped in [from_s, from_s + dt_s), accelerating at accel_mps2 along the heading.
  void Step(double from_s, double dt_s, double v_mps, double w_radps, double accel_mps2, std::vector<Record>& out) {
    if (imu_.rate_hz <= 0) return;
    std::normal_distribution<double> unit(0.0, 1.0);
    for (double t = Next(); t < from_s + dt_s - 1e-9; t = Next()) {
      ImuRecord r;
      r.stamp_s = t;
      r.angular_velocity_z_radps = w_radps + bias_radps_ + imu_.gyro_sigma_radps * unit(rng_);
      r.accel_x_mps2 = accel_mps2 + imu_.accel_sigma_mps2 * unit(rng_);
      r.accel_y_mps2 = v_mps * w_radps + imu_.accel_sigma_mps2 * unit(rng_);
      r.accel_z_mps2 = 9.80665 + imu_.accel_sigma_mps2 * unit(rng_);
      if (imu_.orientation) {  // its filter's yaw: the rates it measured, integrated
        if (samples_ > 0) yaw_rad_ += 0.5 * (previous_rate_radps_ + r.angular_velocity_z_radps) / imu_.rate_hz;
        previous_rate_radps_ = r.angular_velocity_z_radps;
        r.yaw_rad = grid::WrapAngle(yaw_rad_);
      }
      out.push_back(r);
      bias_radps_ += imu_.gyro_bias_walk_radps_per_sqrt_s * std::sqrt(1.0 / imu_.rate_hz) * unit(rng_);
      ++samples_;
    }
  }

 private:
  double Next() const { return first_s_ + static_cast<double>(samples_) / imu_.rate_hz; }

  SimulatedImu imu_;
  std::mt19937_64 rng_;
  double bias_radps_;
  double first_s_;
  uint64_t samples_ = 0;
  double yaw_rad_ = 0, previous_rate_radps_ = 0;
};

}  // namespace

// The landmarks where they stand at a time (landmark_moves), and the ids the detector reads
// (SightingIds), with a generator of their own.
class MovingLandmarks {
 public:
  MovingLandmarks(const SimulationConfig& c, uint64_t seed) : c_(c), now_(c.landmarks), rng_(seed) {
    for (const auto& [id, p] : c.landmarks) ids_.push_back(id);
  }
  const std::map<int, grid::Point2>& At(double t_s) {
    for (const auto& [id, move] : c_.landmark_moves) {
      if (t_s >= move.at_s) now_[id] = move.to;
    }
    return now_;
  }
  int IdRead(int id) {
    const SightingIds& ids = c_.sighting_ids;
    if (ids.reported_id >= 0) return ids.reported_id;
    if (ids.misread_probability > 0 && ids_.size() > 1 &&
        std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < ids.misread_probability) {
      // Another landmark's id, uniformly.
      const size_t pick = std::uniform_int_distribution<size_t>(0, ids_.size() - 2)(rng_);
      const int other = ids_[pick] >= id ? ids_[pick + 1] : ids_[pick];
      return Carried(other);
    }
    return Carried(id);
  }

 private:
  int Carried(int id) const {
    const auto alias = c_.sighting_ids.aliases.find(id);
    return alias == c_.sighting_ids.aliases.end() ? id : alias->second;
  }
  const SimulationConfig& c_;
  std::map<int, grid::Point2> now_;
  std::vector<int> ids_;
  std::mt19937_64 rng_;
};

SimulationOutput Simulate(const SimulationConfig& c) {
  SimulationOutput out;
  out.landmarks = c.landmarks;
  for (const auto& [id, move] : c.landmark_moves) out.landmarks[id] = move.to;  // the truth: where they end
  std::mt19937_64 rng(c.seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  const double dt_s = 1.0 / c.odometry_rate_hz;
  const auto steps = static_cast<long>(std::floor(c.duration_s * c.odometry_rate_hz));
  const double t0_s = 1000.0;  // stamps start here: "data time", not zero
  grid::Pose2 truth = c.start, odom;
  RouteState route;
  route.pause_left_s = c.still_at_start_s;
  // The true motion of one step (deterministic: the noise is in the odometry's measurement of it).
  const auto drive = [&c, dt_s](grid::Pose2& pose, RouteState& state) {
    const auto standing = [&state, dt_s] {
      if (state.pause_left_s <= 1e-9) return false;
      state.pause_left_s -= dt_s;
      return true;
    };
    if (standing()) return std::pair<double, double>{0.0, 0.0};
    const grid::Point2& goal = c.waypoints[state.goal];
    if (std::hypot(goal.x_m - pose.x_m, goal.y_m - pose.y_m) < c.waypoint_tolerance_m) {
      state.goal = (state.goal + 1) % c.waypoints.size();
      state.pause_left_s = c.pause_at_waypoint_s;
      if (standing()) return std::pair<double, double>{0.0, 0.0};
    }
    const auto [v, w] = Steer(c, pose, c.waypoints[state.goal]);
    pose = odometry::IntegrateVelocity(pose, v, w, dt_s);
    return std::pair<double, double>{v, w};
  };
  // The true pose `ahead_s` after the current step (a spinning laser's later beams).
  const auto truth_ahead = [&](double ahead_s) {
    grid::Pose2 pose = truth;
    RouteState state = route;
    const double ahead_steps = ahead_s / dt_s;
    for (long k = 0; k < static_cast<long>(std::floor(ahead_steps)); ++k) drive(pose, state);
    const double fraction = ahead_steps - std::floor(ahead_steps);
    if (fraction <= 0) return pose;
    grid::Pose2 next = pose;
    drive(next, state);
    return grid::Interpolate(pose, next, fraction);
  };
  SlipEvents slip(c.slip, c.seed ^ 0x736c69702121ull);
  MovingLandmarks landmarks(c, c.seed ^ 0x69647321ull);
  ImuModel imu(c.imu, c.seed ^ 0x696d75212121ull, t0_s);
  double previous_v_mps = 0;
  // The laser's imperfections draw from a generator of their own, so a world without them keeps
  // every number it had.
  std::mt19937_64 laser_rng(c.seed ^ 0x6c6473303121ull);
  const std::vector<double> surfaces = SurfaceDropouts(c, laser_rng);
  double next_scan_s = 0, next_sighting_s = 0, next_frame_s = 0;
  double turn_radps = 0;  // the true turn rate of the last step
  uint64_t frames = 0;
  for (long k = 0; k <= steps; ++k) {
    const double t_s = static_cast<double>(k) * dt_s;
    const double stamp_s = t0_s + t_s;
    out.ground_truth.push_back({stamp_s, truth});
    OdometryRecord o;
    o.stamp_s = stamp_s;
    o.pose = odom;
    out.records.push_back(o);
    // A driver that stamps a turn once it has been read has sent nothing for a turn the recording cut.
    const bool turn_cut =
        c.laser_imperfections.stamped_at_last_beam && t_s + c.laser_sweep_s > static_cast<double>(steps) * dt_s + 1e-9;
    if (c.scan_rate_hz > 0 && t_s + 1e-9 >= next_scan_s && !turn_cut) {
      next_scan_s += 1.0 / c.scan_rate_hz;
      LaserRecord scan = SimulateScan(c, stamp_s, truth, truth_ahead, surfaces, rng, unit, laser_rng);
      if (c.cloud_rings > 0) out.records.push_back(CloudOf(c, scan));
      out.records.push_back(std::move(scan));
    }
    if (c.camera.enabled && t_s + 1e-9 >= next_frame_s) {
      next_frame_s += 1.0 / c.camera.rate_hz;
      CameraFrameRecord frame;
      frame.stamp_s = stamp_s;
      frame.index = frames++;
      frame.true_pose = truth;
      frame.true_angular_radps = turn_radps;
      for (const MarkerView& v : VisibleMarkers(c, truth)) {
        if (v.whole_in_frame) frame.visible.push_back(v.truth);
      }
      out.records.push_back(std::move(frame));
    }
    if (!c.camera.enabled && c.landmark_rate_hz > 0 && t_s + 1e-9 >= next_sighting_s) {
      next_sighting_s += 1.0 / c.landmark_rate_hz;
      LandmarkRecord seen;
      seen.stamp_s = stamp_s;
      for (const auto& [id, p] : landmarks.At(t_s)) {
        const double dx = p.x_m - truth.x_m, dy = p.y_m - truth.y_m, range = std::hypot(dx, dy);
        const double bearing = grid::WrapAngle(std::atan2(dy, dx) - truth.yaw_rad);
        if (range > c.sighting_range_max_m || std::abs(bearing) > c.sighting_fov_rad / 2 || range < 1e-6) continue;
        if (CastRay(c, {truth.x_m, truth.y_m}, std::atan2(dy, dx)) < range) continue;  // behind a wall
        seen.sightings.push_back({id, std::max(0.01, range + c.sighting_range_sigma_m * unit(rng)),
                                  grid::WrapAngle(bearing + c.sighting_bearing_sigma_rad * unit(rng))});
        seen.sightings.back().id = landmarks.IdRead(id);
      }
      if (!seen.sightings.empty()) out.records.push_back(std::move(seen));
    }
    // Drive for one step: the true motion, and the robot's noisy measurement of it.
    const auto [v, w] = drive(truth, route);
    turn_radps = w;
    imu.Step(stamp_s, dt_s, v, w, (v - previous_v_mps) / dt_s, out.records);
    previous_v_mps = v;
    const double v_measured = v * (1 + c.linear_noise_relative * unit(rng));
    const double w_measured = w * (1 + c.slip.turn_slip_relative) * (1 + c.angular_noise_relative * unit(rng)) +
                              c.angular_bias_rad_per_m * v + slip.ExtraRate(v, dt_s);
    odom = odometry::IntegrateVelocity(odom, v_measured, w_measured, dt_s);
  }
  // Scans stamped at their last beam come after the odometry of their sweep, as a driver sends them.
  if (c.laser_imperfections.stamped_at_last_beam) {
    std::stable_sort(out.records.begin(), out.records.end(),
                     [](const Record& a, const Record& b) { return StampOf(a) < StampOf(b); });
  }
  return out;
}

namespace {

void LoadWorldLayers(ConfigTree& tree, const std::string& path, int depth) {
  ConfigTree file;
  file.LoadFile(path);
  if (file.Has("extends")) {
    std::string where;
    const YAML::Node* base = file.Find("extends", &where);
    if (!base->IsScalar()) throw ConfigError(where + ": extends: expected the file name of the world it extends");
    if (depth >= 8) throw ConfigError(where + ": extends: more than 8 worlds deep (a cycle?)");
    const auto slash = path.rfind('/');
    const std::string dir = slash == std::string::npos ? "." : path.substr(0, slash);
    const std::string name = base->as<std::string>();
    const std::string base_path = !name.empty() && name[0] == '/' ? name : dir + "/" + name;
    try {
      LoadWorldLayers(tree, base_path, depth + 1);
    } catch (const ConfigError& e) {
      throw ConfigError(where + ": extends " + name + ": " + e.what());
    }
  }
  tree.LoadFile(path);
}

}  // namespace

void LoadWorldFile(ConfigTree& tree, const std::string& path) {
  LoadWorldLayers(tree, path, 0);
  tree.Find("extends");
}

int SimulatedRobotCount(const ConfigTree& tree) {
  std::string where;
  const YAML::Node* robots = tree.Find("simulation.robots", &where);
  if (robots == nullptr) return 1;
  if (!robots->IsSequence() || robots->size() == 0) {
    throw ConfigError(where + ": expected a list of robots, each a map of robot keys (start, waypoints, seed, ...)");
  }
  return static_cast<int>(robots->size());
}

void SelectSimulatedRobot(ConfigTree& tree, int robot) {
  const int count = SimulatedRobotCount(tree);
  std::string where;
  const YAML::Node* robots = tree.Find("simulation.robots", &where);
  if (robot < 1 || robot > count) {
    throw ConfigError((robots ? where : std::string("the world")) + ": robot " + std::to_string(robot) +
                      " asked, the world has " + std::to_string(count) + (count == 1 ? " robot" : " robots"));
  }
  if (robots == nullptr) return;
  const YAML::Node entry = (*robots)[static_cast<size_t>(robot - 1)];
  const std::string source = where + " robots[" + std::to_string(robot) + "]";
  if (!entry.IsMap()) throw ConfigError(source + ": expected a map of robot keys (start, waypoints, seed, ...)");
  for (const auto& item : entry) {
    const std::string key = item.first.as<std::string>();
    YAML::Emitter value;
    value << YAML::Flow << item.second;
    tree.Set((key == "seed" ? "simulation.seed" : "simulation.robot." + key) + "=" + value.c_str(), source);
  }
}

bool IsSimulationWorld(const std::string& path) {
  const auto dot = path.rfind('.');
  if (dot == std::string::npos) return false;
  const std::string ext = path.substr(dot);
  if (ext != ".yaml" && ext != ".yml") return false;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("simulation:", 0) == 0 || line.rfind("extends:", 0) == 0) return true;
  }
  return false;
}

}  // namespace ddslam::datasets
