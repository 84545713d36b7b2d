#pragma once
// Loop closure for tinySLAM (an addition to the paper, the way Cartographer and slam_toolbox close
// loops): the front end's scans become the nodes of a sparse pose graph (posegraph/pose_graph.hpp)
// and are grouped into submaps of a bounded size. A background thread
//   - freezes each finished submap (its scans inserted in its first node's frame, stored as one byte
//     per cell),
//   - searches the frozen submaps near every few new nodes with the branch-and-bound correlative
//     matcher (tinyslam/correlative_matcher.hpp), in a window that grows with the distance driven
//     since the last closure,
//   - verifies each closure found: the pose it implies agrees with the graph's estimate, or with the
//     relative pose another recent closure implies,
//   - optimises the graph with a robust loss on the closures and rebuilds the map: the frozen
//     submaps' cells merged at their optimised poses, then the scans of the nodes not yet in a frozen
//     submap (or, with map_rebuild: nodes, every node's scan at its own optimised pose); at the
//     end of the data (Finish) always every node's scan: the map that is saved is exact.
// The front end hands over one node per keyframe and takes back corrections (a rigid transform for
// the poses after the optimised ones, and the rebuilt map); it never waits for the back end, except in
// deterministic mode (lossless replay), where a correction found at node n is applied at node
// n + apply_lag_nodes exactly, so every run gives the same trajectory.
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "grid/occupancy_grid.hpp"
#include "tinyslam/config.hpp"
#include "tinyslam/scan.hpp"

namespace ddslam::tinyslam {

// A node's scan as the back end keeps it: the returns within loop_closure.max_range_m as float end
// points in the laser frame (8 bytes a return), the no-return beams' angles, the mount, the quality.
struct KeptScan {
  std::vector<std::array<float, 2>> ends_xy_m;
  std::vector<float> no_return_angles_rad;
  grid::Pose2 mount;
  float quality = 1.0f;

  // The returns as beam ends, evenly thinned to about `max_count` (0: all).
  std::vector<BeamEnd> Ends(size_t max_count = 0) const;
  size_t MemoryBytes() const;
};

// Whether the back end optimises after node `node`, with closures waiting (see LoopClosureConfig:
// optimize_every_nodes, optimize_every_fraction in deterministic mode, live_optimisation_duty live).
// `since_last_s`: wall time since the last optimisation ended; `last_took_s`: what it took.
bool OptimisationDue(const LoopClosureConfig& config, size_t node, size_t last_optimised_node, size_t optimisations,
                     double since_last_s, double last_took_s);

// What the loop closure has done so far.
struct LoopClosureStats {
  size_t nodes = 0;
  size_t submaps = 0;                 // frozen
  size_t searches = 0;                // correlative searches run (one per candidate submap)
  size_t candidates = 0;              // matches above min_score
  size_t degenerate_candidates = 0;   // ... of them refused as unconstrained in some direction
  size_t implausible_candidates = 0;  // ... of them outside the drift gate, left to be confirmed by a second
  size_t closures = 0;                // verified and added to the graph
  size_t optimisations = 0;
  size_t corrections = 0;          // applied by the front end
  size_t skipped_searches = 0;     // live: nodes not searched because the back end was behind
  double last_optimisation_s = 0;  // solve + map rebuild, wall clock
  double max_optimisation_s = 0;
  double total_optimisation_s = 0;
  double max_solve_s = 0;    // ... of it the pose graph's solve
  double max_rebuild_s = 0;  // ... of it the map rebuild
  double total_rebuild_s = 0;
  int max_solver_iterations = 0;  // Levenberg-Marquardt iterations of one solve, every stage
  size_t memory_bytes = 0;        // kept scans + frozen submaps (match values, map cells) + cached pyramids
};

class LoopClosure {
 public:
  // `base_map`: what a rebuilt map starts from (a resumed session's map, whose scans are not in the
  // graph); none: an empty grid.
  LoopClosure(const LoopClosureConfig& config, const MapConfig& map_config,
              std::shared_ptr<const grid::OccupancyGrid> base_map = nullptr);
  ~LoopClosure();
  LoopClosure(const LoopClosure&) = delete;
  LoopClosure& operator=(const LoopClosure&) = delete;

  // A correction from the back end, for the front end to apply.
  struct Correction {
    grid::Pose2 transform;                     // the current pose becomes Compose(transform, pose)
    std::unique_ptr<grid::OccupancyGrid> map;  // rebuilt from the corrected submap and node poses
  };

  // After the front end put a scan into its map at `pose` (robot, map frame) from `ends` (deskewed
  // laser-frame returns) with `quality`: records the scan (a node when the robot moved or turned
  // enough since the last one) and returns the back end's newest correction, if one is due.
  // `step_covariance`: the odometry's covariance (x, y, yaw, robot frame) of the step from the last
  // scan, as the fusion weighed it; chained, it sizes the search window and the acceptance gate.
  std::optional<Correction> AddScan(const grid::Pose2& pose, const Eigen::Matrix3d& step_covariance, const Scan& scan,
                                    const std::vector<BeamEnd>& ends, float quality,
                                    const std::vector<float>& no_return_angles_rad);
  // The end of the data: waits for the back end, optimises what is left and returns the correction,
  // its map rebuilt from every node.
  std::optional<Correction> Finish();

  // Every scan's pose since construction, with the corrections applied (the trajectory).
  std::vector<grid::Pose2> ScanPoses() const;
  LoopClosureStats stats() const;

 private:
  class Backend;
  struct ScanRecord {
    size_t node;            // the node at or before the scan
    grid::Pose2 from_node;  // the scan's pose in that node's frame
  };
  struct RecentNode {
    size_t index;
    std::shared_ptr<const KeptScan> scan;
  };
  struct BackendResult;
  Correction Apply(BackendResult result);

  LoopClosureConfig config_;
  MapConfig map_config_;
  std::vector<grid::Pose2> node_poses_;  // front end's estimates, corrected
  std::vector<ScanRecord> scans_;
  Eigen::Matrix3d since_node_covariance_ = Eigen::Matrix3d::Zero();  // of the last scan's from_node
  std::deque<RecentNode> recent_;  // nodes after the last applied correction (re-inserted into its map)
  size_t corrections_ = 0;
  std::unique_ptr<Backend> backend_;
};

}  // namespace ddslam::tinyslam
