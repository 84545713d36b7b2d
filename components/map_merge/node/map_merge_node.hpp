#pragma once
// The map_merge process: every robot's latched landmark map and occupancy grid, its trajectory and
// its sightings of the other robots in (each robot in its namespace); out, latched: the merged
// landmark map, the merged grid, and map -> robotN/map on /tf for each robot placed in the merged
// frame, with every robot's alignment on the status topic. A robot is placed by the landmarks it
// shares when it can be (landmark_merge.hpp), else by its sightings of the placed robots and
// theirs of it (robot_sightings.hpp), else by matching its grid against the merged grid
// (grid_merge.hpp); sightings and grids are merged every update_period_s of wall time while they
// arrive (a whole-map search takes about a second). A robot that fits nowhere yet stays apart,
// logged and on the status topic. At exit the merged maps and the alignments go to save_dir.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/log.hpp"
#include "ddslam_msgs.h"
#include "map_merge/grid_merge.hpp"
#include "map_merge/landmark_merge.hpp"
#include "map_merge/robot_sightings.hpp"
#include "nav_msgs.h"
#include "node_config.hpp"
#include "tf2_msgs.h"
#include "transport/node.hpp"

namespace ddslam::map_merge {

// Where one robot's map frame is in the merged frame, from which evidence, or why it is apart.
struct Placement {
  bool placed = false;
  grid::Pose2 in_merged;
  std::string source;  // "landmarks", "grid", "frame" (the merged frame itself), "" (apart)
  double support = 0;  // landmarks: the inliers; grid: the match's support, m^2
  std::string why_apart;
};

class MapMergeNode {
 public:
  MapMergeNode(const NodeConfig& config, transport::Node& node);
  void Finish();

 private:
  void OnRobotMap(size_t robot, const ddslam_msgs::msg::dds_::LandmarkMap_& msg);
  void OnRobotGrid(size_t robot, const nav_msgs::msg::dds_::OccupancyGrid_& msg);
  void OnRobotTrajectory(size_t robot, const nav_msgs::msg::dds_::Path_& msg);
  void OnRobotSightings(size_t robot, const ddslam_msgs::msg::dds_::LandmarkObservationArray_& msg);
  // Every update_period_s while something new came: the sightings' and the grids' placements.
  void MergeNow();
  // Each robot's frame from the sightings alone, against the robots placed by landmarks (then by
  // sightings, for the robots the landmarks leave apart).
  void PlaceBySightings();
  // The grids placed (by landmarks, as the frame, or by matching) and merged; /map published.
  void MergeGridsNow();
  // Each robot's placement: its landmark alignment, else its sightings', else its grid's
  // (`with_grids` false: the first two only, what the grids are placed from).
  std::vector<Placement> Placements(bool with_grids = true) const;
  void PublishLandmarks();
  void PublishPlacements();
  void SayWhatChanged(const std::vector<Placement>& placements);
  void Save() const;

  const NodeConfig& config_;
  std::vector<std::string> robots_;  // namespaces without '/', config order
  std::vector<std::string> robot_frames_;
  // Landmarks.
  std::vector<RobotLandmarkMap> maps_;
  MergedLandmarkMap merged_;
  size_t maps_received_ = 0;
  // Grids.
  std::vector<std::optional<grid::OccupancyMap>> grids_;
  std::vector<Placement> grid_placements_;
  grid::OccupancyMap merged_grid_;
  bool grids_changed_ = false;
  size_t grids_received_ = 0, grid_searches_ = 0;

  // Sightings.
  std::vector<RobotTrajectory> trajectories_;
  std::vector<RobotSighting> sightings_;
  std::vector<RobotAlignment> sighting_alignments_;  // each robot's frame by sightings alone
  std::vector<bool> placed_by_sightings_;            // ... and used, no landmark placing it
  bool sightings_changed_ = false;
  size_t trajectories_received_ = 0, unknown_robot_sightings_ = 0;

  std::vector<std::string> said_;  // per robot: the source last logged ("" apart)
  double stamp_s_ = 0;
  RateLimitedLog bad_input_;  // landmarks
  RateLimitedLog bad_grid_;
  RateLimitedLog bad_sighting_;
  std::unique_ptr<transport::Publisher<ddslam_msgs::msg::dds_::LandmarkMap_>> map_pub_;
  std::unique_ptr<transport::Publisher<nav_msgs::msg::dds_::OccupancyGrid_>> grid_pub_;
  std::unique_ptr<transport::Publisher<ddslam_msgs::msg::dds_::MapMergeStatus_>> status_pub_;
  std::unique_ptr<transport::Publisher<tf2_msgs::msg::dds_::TFMessage_>> tf_pub_;
};

}  // namespace ddslam::map_merge
