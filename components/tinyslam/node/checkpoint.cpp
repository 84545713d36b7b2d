// tinyslam checkpoint encoding (see checkpoint.hpp).
#include "checkpoint.hpp"

#include <cmath>
#include <stdexcept>

#include "common/checkpoint_file.hpp"

namespace ddslam::tinyslam {
std::vector<uint8_t> EncodeCheckpoint(const TinySlamCheckpoint& s, const grid::OccupancyGrid* map,
                                      std::vector<uint8_t> buffer) {
  ByteWriter w(std::move(buffer));
  const size_t cells = map != nullptr ? map->probability_cells().size() : 0;
  w.Reserve(256 + s.map_frame.size() + 32 * s.trajectory.size() + cells * grid::OccupancyGrid::kBytesPerCell);
  w.Put(s.session_start_s);
  w.PutString(s.map_frame);
  w.Put(s.last_stamp_s);
  PutPose(w, s.pose);
  w.Put<uint8_t>(s.last_odom ? 1 : 0);
  if (s.last_odom) PutPose(w, *s.last_odom);
  w.Put(s.scans_inserted);
  w.Put(s.processed);
  w.Put(s.skipped);
  w.Put(s.rejected);
  PutTrajectory(w, s.trajectory);
  w.Put<uint8_t>(map != nullptr ? 1 : 0);
  if (map != nullptr) {
    w.Put(map->resolution_m());
    w.Put<int32_t>(map->width());
    w.Put<int32_t>(map->height());
    w.Put(map->origin().x_m);
    w.Put(map->origin().y_m);
    w.Put<uint8_t>(map->growable() ? 1 : 0);
    w.Put(map->unknown_match_value());
    w.PutVector(map->probability_cells());
    w.PutVector(map->count_cells());
  }
  w.Put(s.odometry_noise_scale);
  return std::move(w.bytes());
}

TinySlamCheckpoint DecodeCheckpoint(const std::vector<uint8_t>& payload, const std::string& source) {
  ByteReader r(payload, source);
  TinySlamCheckpoint s;
  s.session_start_s = r.Get<double>("session start");
  s.map_frame = r.GetString("map frame");
  s.last_stamp_s = r.Get<double>("last stamp");
  s.pose = GetPose(r, "pose");
  if (r.Get<uint8_t>("odometry flag") != 0) s.last_odom = GetPose(r, "odometry pose");
  s.scans_inserted = r.Get<uint64_t>("scan count");
  s.processed = r.Get<uint64_t>("processed count");
  s.skipped = r.Get<uint64_t>("skipped count");
  s.rejected = r.Get<uint64_t>("rejected count");
  s.trajectory = GetTrajectory(r);
  if (r.Get<uint8_t>("map flag") != 0) {
    const double resolution_m = r.Get<double>("map resolution");
    const int32_t width = r.Get<int32_t>("map width");
    const int32_t height = r.Get<int32_t>("map height");
    const grid::Point2 origin{r.Get<double>("map origin"), r.Get<double>("map origin")};
    const bool growable = r.Get<uint8_t>("map growable") != 0;
    const float unknown = r.Get<float>("map unknown value");
    std::vector<float> probabilities = r.GetVector<float>("map probabilities");
    std::vector<uint16_t> counts = r.GetVector<uint16_t>("map counts");
    try {
      s.map = grid::OccupancyGrid::FromCells(resolution_m, width, height, origin, growable, unknown,
                                             std::move(probabilities), std::move(counts));
    } catch (const std::invalid_argument& e) {
      r.Fail("map", e.what());
    }
  }
  if (!r.AtEnd()) {
    s.odometry_noise_scale = r.Get<double>("odometry noise scale");
    if (!(std::isfinite(s.odometry_noise_scale) && s.odometry_noise_scale > 0))
      r.Fail("odometry noise scale", "not a finite positive number");
  }
  if (!r.AtEnd()) r.Fail("end", "bytes after the odometry noise scale");
  return s;
}

}  // namespace ddslam::tinyslam
