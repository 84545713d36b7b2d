#pragma once
// The front end's local maps with loop closure (Cartographer's local SLAM): instead of the one global
// grid, each scan is matched against a grid of the last scans only, so that when the robot returns
// to a place it does not snap to what it mapped there (the global grid, bent by the drift so far):
// the correction is left to loop closure, whose pose graph can straighten the loop. Two submaps
// overlap: every scan goes into both; the next one starts when the current one is half full, and
// when the current one is full the next takes its place. Scans are matched against the current
// (fuller) one. Each submap lives in its own frame: loop closure's rigid corrections move the
// frame (map <- submap), not the cells.
#include <memory>
#include <optional>
#include <vector>

#include "grid/occupancy_grid.hpp"
#include "tinyslam/config.hpp"
#include "tinyslam/scan.hpp"
#include "tinyslam/scan_inserter.hpp"

namespace ddslam::tinyslam {

// The pair of local submaps the front end matches against.
class LocalSubmaps {
 public:
  // A submap is full after `scans` scans or `travel_m` of travel.
  LocalSubmaps(const MapConfig& map, int scans, double travel_m);

  // The grid to match against and its frame (map <- submap), once the current submap holds at least
  // `min_scans` scans; nullptr before (the caller matches against the global grid).
  const grid::OccupancyGrid* MatchGrid(int min_scans) const;
  const grid::Pose2& MatchFrame() const { return current_->frame; }
  // Scans in the current and in the next submap (0 when there is none).
  int current_scans() const { return current_ ? current_->scans : 0; }
  int next_scans() const { return next_ ? next_->scans : 0; }

  // Inserts a scan taken at `robot_pose` (map frame) into both submaps.
  void Insert(const ScanInserter& inserter, const grid::Pose2& robot_pose, const grid::Pose2& mount,
              const std::vector<BeamEnd>& ends, const std::vector<float>& no_return_angles_rad, float quality);
  // Loop closure moved the map frame's poses by `transform` (new = transform * old).
  void ApplyCorrection(const grid::Pose2& transform);
  size_t MemoryBytes() const;

 private:
  // One local submap: its grid, frame, scan count and travel.
  struct Submap {
    grid::Pose2 frame;  // map <- submap: the pose of its first scan
    std::unique_ptr<grid::OccupancyGrid> grid;
    int scans = 0;
    double travel_m = 0;
  };
  std::unique_ptr<Submap> StartAt(const grid::Pose2& robot_pose) const;
  bool Full(const Submap& s) const { return s.scans >= scans_ || s.travel_m >= travel_m_; }
  bool HalfFull(const Submap& s) const { return 2 * s.scans >= scans_ || 2 * s.travel_m >= travel_m_; }

  MapConfig map_;
  int scans_;
  double travel_m_;
  std::unique_ptr<Submap> current_, next_;
  std::optional<grid::Pose2> last_pose_;
};

}  // namespace ddslam::tinyslam
