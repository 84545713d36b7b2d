// fastslam checkpoint encoding (see checkpoint.hpp).
#include "checkpoint.hpp"

#include <cmath>
#include <stdexcept>

namespace ddslam::fastslam {
namespace {

void PutOptional(ByteWriter& w, const std::optional<double>& v) {
  w.Put<uint8_t>(v ? 1 : 0);
  if (v) w.Put(*v);
}

std::optional<double> GetOptional(ByteReader& r, const char* what) {
  if (r.Get<uint8_t>(what) == 0) return std::nullopt;
  return r.Get<double>(what);
}

}  // namespace

void CaptureFilter(const FastSlam& slam, FastSlamCheckpoint& state) {
  state.progress = slam.progress();
  state.particles.clear();
  for (const Particle& p : slam.particles()) {
    Particle copy;
    copy.pose = p.pose;
    copy.log_weight = p.log_weight;
    copy.landmarks = p.landmarks;  // O(1): shared
    copy.motion_covariance = p.motion_covariance;
    state.particles.push_back(std::move(copy));
  }
  const ParticleGrid& grid = slam.best().grid;
  state.grid_tiles_per_side = grid.tiles_per_side();
  state.grid_tiles = grid.StoredTiles();
}

void RestoreFilter(FastSlamCheckpoint& state, const FastSlamConfig& config, bool keep_odometry, FastSlam& slam) {
  if (config.grid.enabled) {
    ParticleGrid grid(config.grid);
    if (state.grid_tiles_per_side != 0 && state.grid_tiles_per_side != grid.tiles_per_side()) {
      throw std::invalid_argument("the session's grid has " + std::to_string(state.grid_tiles_per_side) +
                                  " tiles a side, fastslam.grid (size_m, resolution_m) gives " +
                                  std::to_string(grid.tiles_per_side()));
    }
    grid.RestoreTiles(state.grid_tiles);
    for (Particle& p : state.particles) p.grid = grid;  // one grid, shared copy-on-write
  }
  FastSlam::Progress progress = state.progress;
  if (!keep_odometry) progress.last_odom.reset();
  slam.Restore(std::move(state.particles), progress);
}

std::vector<uint8_t> EncodeCheckpoint(const FastSlamCheckpoint& s, std::vector<uint8_t> buffer) {
  ByteWriter w(std::move(buffer));
  w.Put(s.session_start_s);
  w.PutString(s.map_frame);
  w.Put(s.stamp_s);
  PutPose(w, s.last_odom);
  w.Put(s.odometry_steps);
  w.Put(s.observation_steps);
  w.Put(s.scan_steps);
  w.Put(s.rejected);
  PutTrajectory(w, s.trajectory);
  w.Put<uint8_t>(s.progress.last_odom ? 1 : 0);
  if (s.progress.last_odom) PutPose(w, *s.progress.last_odom);
  PutOptional(w, s.progress.first_scan_s);
  w.Put(s.progress.scans_seen);
  w.Put(s.progress.resamples);
  w.Put(s.progress.neff);
  w.PutString(s.progress.rng_state);
  const SensorReach::Measured& reach = s.progress.reach;
  for (const double v : {reach.max_range_m, reach.min_bearing_rad, reach.max_bearing_rad}) w.Put(v);
  w.Put(reach.expected_in_view);
  w.Put(reach.seen_in_view);
  const AssociationStats& a = s.progress.association;
  for (const uint64_t v : {a.associated, a.label_mismatches, a.new_landmarks, a.removed_landmarks, a.full_cells})
    w.Put(v);
  w.Put(s.progress.largest_landmark_variance_m2);
  w.Put<uint64_t>(s.particles.size());
  for (const Particle& p : s.particles) {
    PutPose(w, p.pose);
    w.Put(p.log_weight);
    for (int i = 0; i < 9; ++i) w.Put(p.motion_covariance(i / 3, i % 3));
    w.Put<uint64_t>(p.landmarks.size());
    p.landmarks.ForEach([&](uint32_t id, const LandmarkEstimate& e) {
      w.Put(id);
      w.Put(e.mean.x());
      w.Put(e.mean.y());
      for (int i = 0; i < 4; ++i) w.Put(e.covariance(i / 2, i % 2));
      w.Put(e.observations);
      w.Put(e.label);
      w.Put(e.label_votes);
      w.Put(e.existence);
    });
  }
  w.Put<int32_t>(s.grid_tiles_per_side);
  w.Put<uint64_t>(s.grid_tiles.size());
  for (const auto& [index, tile] : s.grid_tiles) {
    w.Put(index);
    w.Put(tile);
  }
  return std::move(w.bytes());
}

FastSlamCheckpoint DecodeCheckpoint(const std::vector<uint8_t>& payload, const std::string& source) {
  ByteReader r(payload, source);
  FastSlamCheckpoint s;
  s.session_start_s = r.Get<double>("session start");
  s.map_frame = r.GetString("map frame");
  s.stamp_s = r.Get<double>("stamp");
  s.last_odom = GetPose(r, "odometry pose");
  s.odometry_steps = r.Get<uint64_t>("odometry count");
  s.observation_steps = r.Get<uint64_t>("observation count");
  s.scan_steps = r.Get<uint64_t>("scan count");
  s.rejected = r.Get<uint64_t>("rejected count");
  s.trajectory = GetTrajectory(r);
  if (r.Get<uint8_t>("filter odometry flag") != 0) s.progress.last_odom = GetPose(r, "filter odometry pose");
  s.progress.first_scan_s = GetOptional(r, "first scan stamp");
  s.progress.scans_seen = r.Get<uint64_t>("scans seen");
  s.progress.resamples = r.Get<uint64_t>("resamplings");
  s.progress.neff = r.Get<double>("effective sample size");
  s.progress.rng_state = r.GetString("random generator");
  SensorReach::Measured& reach = s.progress.reach;
  for (double* v : {&reach.max_range_m, &reach.min_bearing_rad, &reach.max_bearing_rad}) {
    *v = r.Get<double>("sensor reach");
    if (!std::isfinite(*v)) r.Fail("sensor reach", "not finite");
  }
  reach.expected_in_view = r.Get<uint64_t>("landmarks expected in view");
  reach.seen_in_view = r.Get<uint64_t>("landmarks seen in view");
  if (reach.seen_in_view > reach.expected_in_view) r.Fail("landmarks seen in view", "more than were expected");
  AssociationStats& a = s.progress.association;
  for (uint64_t* v : {&a.associated, &a.label_mismatches, &a.new_landmarks, &a.removed_landmarks, &a.full_cells})
    *v = r.Get<uint64_t>("association counts");
  s.progress.largest_landmark_variance_m2 = r.Get<double>("largest landmark variance");
  if (!(s.progress.largest_landmark_variance_m2 >= 0) || !std::isfinite(s.progress.largest_landmark_variance_m2))
    r.Fail("largest landmark variance", "not finite and >= 0");
  const uint64_t particles = r.Get<uint64_t>("particle count");
  if (particles > r.remaining() / 112) r.Fail("particles", "claims " + std::to_string(particles));
  s.particles.resize(particles);
  for (Particle& p : s.particles) {
    p.pose = GetPose(r, "particle pose");
    p.log_weight = r.Get<double>("particle weight");
    if (std::isnan(p.log_weight)) r.Fail("particle weight", "NaN");
    for (int k = 0; k < 9; ++k) p.motion_covariance(k / 3, k % 3) = r.Get<double>("particle motion covariance");
    if (!p.motion_covariance.allFinite()) r.Fail("particle motion covariance", "not finite");
    const uint64_t landmarks = r.Get<uint64_t>("landmark count");
    if (landmarks > r.remaining() / 68) r.Fail("landmarks", "claims " + std::to_string(landmarks));
    for (uint64_t i = 0; i < landmarks; ++i) {
      const uint32_t id = r.Get<uint32_t>("landmark id");
      LandmarkEstimate e;
      e.mean.x() = r.Get<double>("landmark mean");
      e.mean.y() = r.Get<double>("landmark mean");
      for (int k = 0; k < 4; ++k) e.covariance(k / 2, k % 2) = r.Get<double>("landmark covariance");
      e.observations = r.Get<uint32_t>("landmark observations");
      e.label = r.Get<int32_t>("landmark label");
      e.label_votes = r.Get<uint32_t>("landmark label votes");
      e.existence = r.Get<float>("landmark existence");
      if (!e.mean.allFinite() || !e.covariance.allFinite() || !std::isfinite(e.existence))
        r.Fail("landmark", "not finite");
      p.landmarks.Set(id, e);
    }
  }
  s.grid_tiles_per_side = r.Get<int32_t>("grid tiles per side");
  const uint64_t tiles = r.Get<uint64_t>("grid tile count");
  if (tiles > r.remaining() / sizeof(ParticleGrid::Tile)) r.Fail("grid tiles", "claims " + std::to_string(tiles));
  s.grid_tiles.resize(tiles);
  for (auto& [index, tile] : s.grid_tiles) {
    index = r.Get<uint32_t>("grid tile index");
    tile = r.Get<ParticleGrid::Tile>("grid tile");
  }
  if (!r.AtEnd()) r.Fail("end", "bytes after the grid");
  return s;
}

}  // namespace ddslam::fastslam
