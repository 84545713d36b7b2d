#pragma once
// Localization on a fixed map (tinyslam.mode: localization; slam_toolbox's and Cartographer's pure
// localization): each scan is tracked against the map with mapping's step (scan_tracking.hpp: the
// Monte-Carlo matcher weighed against the odometry), and nothing is inserted. The pose is found, and
// found again when tracking is lost, by the branch-and-bound correlative search
// (correlative_matcher.hpp) over a max-pooled pyramid of the whole map: within a window of an
// initial pose when one is given (configured or /initialpose), over the whole map otherwise. A scan
// can fit several places of a map (a corridor, twin rooms): a whole-map search keeps the score's
// peaks as hypotheses, tracks each through the following scans and gives a pose only once one is
// left (a multi-hypothesis start, as AMCL's particles spread over the map).
//   lost        -> relocalised  a search scored at least relocalise_min_score, and no other
//                               hypothesis is left
//   relocalised -> tracking     confirm_scans good matches in a row   (a poor one: lost)
//   tracking    -> lost         lost_after_scans poor matches in a row
// A poor match scores below lost_score or below lost_score_ratio of the running mean of the good
// matches' scores since the pose was found.
// No pose is given while lost.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "grid/map_io.hpp"
#include "grid/occupancy_grid.hpp"
#include "tinyslam/config.hpp"
#include "tinyslam/correlative_matcher.hpp"
#include "tinyslam/scan.hpp"
#include "tinyslam/scan_matcher.hpp"
#include "tinyslam/scan_tracking.hpp"

namespace ddslam::tinyslam {

// Whether the localizer knows where the robot is.
enum class LocalizationState { kLost, kRelocalised, kTracking };
// "lost", "relocalised", "tracking": SlamStatus.state.
const char* LocalizationStateName(LocalizationState state);

// The grid the localizer matches against, from a nav_msgs/OccupancyGrid-style map (map_server's
// /map or a nav2 map file): a cell of value v in 0..100 has probability v / 100; -1 is never observed
// (it scores unknown_match_value). A saved map's walls are one cell thin and sharp (trinary), so each
// occupied cell (p > 0.5) is spread over its neighbours as p exp(-d^2 / (2 blur_sigma_m^2)) (a
// likelihood field, as AMCL's): a scan a fraction of a cell off still scores, and the matcher's
// basin widens. Throws std::invalid_argument for a rotated origin, a data size that is not
// width x height or a value outside -1..100.
grid::OccupancyGrid MatchGridFromMap(const grid::OccupancyMap& map, float unknown_match_value,
                                     double blur_sigma_m = 0.0);

// Tracks the robot on a map it never changes.
class Localizer {
 public:
  Localizer(const TinySlamConfig& config, grid::OccupancyGrid map);

  // What one scan did.
  struct Update {
    bool accepted = false;
    std::string rejection;  // why the scan was not used
    LocalizationState state = LocalizationState::kLost;
    bool localized = false;  // state is not lost: `pose` is the robot's pose in the map frame
    grid::Pose2 pose;
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // x, y, yaw
    double match_score = 0;                                // the tracking match's, or the search's
    bool relocalised = false;                              // a search found the pose at this scan
    size_t hypotheses = 0;  // while lost: the poses still tracked since a whole-map search
  };

  // `odom_pose` is the robot's odometry pose at the scan's stamp; `sweep_motion` as in TinySlam::AddScan.
  Update AddScan(const Scan& scan, const grid::Pose2& odom_pose,
                 const std::optional<grid::Pose2>& sweep_motion = std::nullopt);
  // The robot is near `pose` (map frame) with `covariance` (x, y, yaw; zero: unknown spread): the
  // next scan searches around it, within the initial window or 3 sigma, whichever is larger.
  void SetInitialPose(const grid::Pose2& pose, const Eigen::Matrix3d& covariance);
  // The odometry source restarted: the next scan is predicted at the current pose.
  void ResetOdometry() { last_odom_.reset(); }

  LocalizationState state() const { return state_; }
  const grid::Pose2& pose() const { return pose_; }  // the last pose (meaningless while lost)
  const grid::OccupancyGrid& map() const { return map_; }
  size_t relocalisations() const { return relocalisations_; }
  size_t losses() const { return losses_; }
  size_t failed_searches() const { return failed_searches_; }
  size_t recovered_matches() const { return recovered_matches_; }  // poor matches a local search replaced
  size_t hypotheses() const { return hypotheses_.size(); }
  double odometry_noise_scale() const { return odometry_noise_scale_; }

 private:
  // The best `count` poses within `window` of `centre` scoring at least relocalise_min_score (no two
  // within `separation`), searched on search_beams returns and refined off the search grid on all.
  std::vector<CorrelativeMatch> SearchPeaks(const std::vector<BeamEnd>& ends, const grid::Pose2& mount,
                                            const grid::Pose2& centre, const CorrelativeWindow& window, size_t count,
                                            const CorrelativeWindow& separation);
  // The best of them.
  std::optional<CorrelativeMatch> Search(const std::vector<BeamEnd>& ends, const grid::Pose2& mount,
                                         const grid::Pose2& centre, const CorrelativeWindow& window);
  CorrelativeWindow WholeMap() const;
  // A searched pose's covariance: the search's resolution (a cell, one angular step).
  Eigen::Matrix3d SearchCovariance(const std::vector<BeamEnd>& ends, const grid::Pose2& mount) const;
  // A place the robot may be, after a whole-map search: tracked as the pose is, until told apart.
  struct Hypothesis {
    grid::Pose2 pose;
    double odometry_noise_scale = 1;
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    double search_score = 0;  // the branch-and-bound score that found it
    double last_score = 0;    // the last tracked match's
    double score_sum = 0;     // the match scores since the search (the search's pose scored as a match)
    int scans = 0;
    bool near_last_pose = false;  // found around the pose dead-reckoned since the tracking was lost
    double MeanScore() const { return score_sum / scans; }
  };
  // The whole map's peaks (localization.hypotheses), refined, as the hypotheses, best first; and,
  // when the tracking was lost, the best pose within the initial window of the pose dead-reckoned
  // since (a prior, as an initial pose is).
  void SearchHypotheses(const std::vector<BeamEnd>& ends, const grid::Pose2& mount);
  // Drops the hypotheses the scan tells apart (a poor match, a mean below the ratio of the best's, a
  // twin of a better one) and keeps the rest best first. The one near the dead-reckoned pose is the
  // only one kept while it fits (its last match not poor) within initial_pose_score_ratio of the best:
  // a map that holds a place twice, or corridors alike, fits elsewhere as well as where the robot is.
  void PruneHypotheses();
  // When poor_match_search is on: the window of initial_window_m / _rad around the prediction from
  // `previous` is searched, and when its pose fits better than the tracked match's, it is weighed
  // against the odometry as a match is (FuseMatch) and replaces `tracked`. The matcher's walk stays
  // in its basin; a step the odometry got badly wrong (a turn between scans seconds apart) lies
  // outside it. Along a corridor the search's best pose may lie anywhere on it: the fusion keeps
  // what the odometry says there. On a replacement `noise_scale` becomes what the fusion learns from
  // `scale_before`, the scale the tracking started from. Whether it replaced.
  bool SearchAroundPrediction(const std::vector<BeamEnd>& ends, const grid::Pose2& mount, const grid::Pose2& previous,
                              const std::optional<grid::Pose2>& odometry_step, double scale_before, double& noise_scale,
                              TrackedPose& tracked);
  // Tracks every hypothesis through a scan (a poor match searched around its prediction), then prunes.
  void TrackHypotheses(const std::vector<BeamEnd>& ends, const grid::Pose2& mount,
                       const std::optional<grid::Pose2>& odometry_step);
  grid::Pose2 MapCentre() const;

  TinySlamConfig config_;
  grid::OccupancyGrid map_;
  MaxPooledPyramid pyramid_;
  ScanMatcher matcher_;
  grid::Pose2 pose_;
  std::optional<grid::Pose2> last_odom_;
  double odometry_noise_scale_;
  LocalizationState state_ = LocalizationState::kLost;
  int poor_in_row_ = 0, good_in_row_ = 0;
  std::optional<double> good_score_mean_;  // running mean of the good matches' scores since the last search
  // An initial pose waiting for the next scan, and the window to search around it.
  std::optional<std::pair<grid::Pose2, CorrelativeWindow>> initial_;
  std::vector<Hypothesis> hypotheses_;  // while lost, since the last whole-map search
  // The last good match's pose while tracking, moved by the odometry since (through poor matches,
  // losses and relocalisations not yet confirmed); none before the first tracking or after an initial pose.
  std::optional<grid::Pose2> dead_reckoned_;
  size_t relocalisations_ = 0, losses_ = 0, failed_searches_ = 0, recovered_matches_ = 0;
};

}  // namespace ddslam::tinyslam
