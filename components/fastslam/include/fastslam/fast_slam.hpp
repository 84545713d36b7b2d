#pragma once
// FastSLAM 1.0 with known correspondences (the FastSLAM / TurtleBot3 paper): M particles, each a
// robot pose and one EKF per landmark (a persistent LandmarkMap, shared between particles after
// resampling), weights in log space, low-variance resampling only when Neff < threshold * M.
#include <Eigen/Core>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "fastslam/association.hpp"
#include "fastslam/config.hpp"
#include "fastslam/landmark_keys.hpp"
#include "fastslam/landmark_map.hpp"
#include "fastslam/models.hpp"

namespace ddslam::fastslam {

// One hypothesis of the robot's path end and the map seen from it.
struct Particle {
  grid::Pose2 pose;
  double log_weight = 0;
  LandmarkMap landmarks;
  ParticleGrid grid;  // empty unless the grid is enabled
  // FastSLAM 2.0: the motion noise gathered since the pose was last drawn (`pose` is the noise-free
  // motion's end); zero with FastSLAM 1.0.
  Eigen::Matrix3d motion_covariance = Eigen::Matrix3d::Zero();
};

// How the associations of association ml went, over every particle since the start.
struct AssociationStats {
  uint64_t associated = 0;        // sightings of a landmark already mapped
  uint64_t label_mismatches = 0;  // ... whose id is not the landmark's label (a wrong association, where ids are true)
  uint64_t new_landmarks = 0;
  uint64_t removed_landmarks = 0;  // by the existence counters
  uint64_t full_cells = 0;         // new landmarks dropped: their key cell had no free slot
};

class FastSlam {
 public:
  explicit FastSlam(const FastSlamConfig& config);

  // Moves every particle by the motion between this odometry pose and the previous one (the first
  // call only records it; the particles start at `initial_pose`, the map frame's origin by default).
  void Predict(const grid::Pose2& odom_pose);
  // Weighs every particle by the observations (new landmarks initialised), then resamples if
  // Neff < resample_threshold * M. Returns Neff before resampling. Observations must be finite
  // with range > 0 (checked; a bad one throws std::invalid_argument before any particle changes).
  double Update(const std::vector<Observation>& observations);

  // Integrates a scan into every particle's grid from its own pose (a no-op when the grid is off);
  // only every grid.update_every_n_scans-th scan is used. Returns whether this one was.
  bool AddScan(const LaserRays& rays, double stamp_s);
  // The grid's data time of a stamp (seconds since the first scan), for reading decayed cells.
  double GridTime(double stamp_s) const { return first_scan_s_ ? stamp_s - *first_scan_s_ : 0.0; }

  // The odometry source restarted (its poses start over): the next Predict only records its pose,
  // and later motion is taken from the new poses.
  void ResetOdometry() { last_odom_.reset(); }
  void set_initial_pose(const grid::Pose2& pose);
  // Starts every particle from a known landmark map (shared, not copied), e.g. a saved one.
  void set_initial_landmarks(const LandmarkMap& landmarks);
  // Localization on a fixed landmark map (Monte Carlo localization with known correspondences,
  // Probabilistic Robotics Table 8.2 with the landmark model of Table 6.4): every particle holds
  // `map` (shared, never changed), and a sighting of a landmark it holds weighs the particle by
  // N(z; h(x, m), H Sigma_m H^T + Q), Eq. 21 with the map landmark's own covariance Sigma_m. A
  // sighting of an id the map does not hold is ignored (counted). The particles start Gaussian
  // around `initial` with these sigmas or, with none (global localization), uniform over the
  // landmarks' bounding box grown by margin_m, with a uniform heading, and at the first sighting of
  // a map landmark they are drawn anew on the poses that sighting allows (sensor resetting: with
  // range r and bearing b of landmark m, the robot stands at m + r (cos phi, sin phi) facing
  // phi + pi - b, phi uniform, r and b with their noise), so that no particle count has to cover
  // the whole map. Throws std::invalid_argument for an empty map or a sigma or margin that is not
  // finite and >= 0.
  void StartLocalization(const LandmarkMap& map, const std::optional<grid::Pose2>& initial, double sigma_xy_m,
                         double sigma_yaw_rad, double margin_m);
  bool localizing() const { return localizing_; }
  // Localization's recovery from a wrong pose (a stale initial pose, a carried robot; sensor
  // resetting): when, for `after_sets` observation sets in a row, some sighting of a map landmark
  // lies farther than `mahalanobis2` (nu^T S^-1 nu) from its prediction under every particle, the
  // particles are drawn anew on the poses that sighting allows, as at a global start. 0: off.
  void set_relocalisation(double mahalanobis2, int after_sets);
  size_t relocalisations() const { return relocalisations_; }
  // Localization: sightings of ids the map does not hold, since the start.
  size_t unknown_sightings() const { return unknown_sightings_; }
  const std::vector<Particle>& particles() const { return particles_; }
  const AssociationStats& association_stats() const { return association_stats_; }
  // association ml with existence: p_D as the counters use it (Eq. A5).
  double detection_probability() const { return reach_.detection_probability(); }
  // The landmark ids of the maps: marker ids (association known) or cell keys (ml, landmark_keys.hpp).
  const LandmarkKeys& landmark_keys() const { return keys_; }

  // What a checkpoint keeps of the filter beyond the particles.
  struct Progress {
    std::optional<grid::Pose2> last_odom;  // nullopt: the next Predict only records its pose
    std::optional<double> first_scan_s;
    uint64_t scans_seen = 0;
    uint64_t resamples = 0;
    double neff = 0;
    std::string rng_state;        // the generator's text form
    SensorReach::Measured reach;  // association ml: the sensor's reach and p_D as measured
    AssociationStats association;
    double largest_landmark_variance_m2 = 0;  // association ml's search bound (Eq. A6)
  };
  Progress progress() const;
  // Continues from a checkpoint: `particles` replace the filter's (their count must be the
  // configured one); throws std::invalid_argument when they or the generator state do not fit.
  void Restore(std::vector<Particle> particles, const Progress& progress);
  // The particle of highest weight, and the weighted mean pose with its 3x3 covariance (x, y, yaw;
  // yaw averaged on the circle).
  const Particle& best() const;
  grid::Pose2 MeanPose(Eigen::Matrix3d* covariance = nullptr) const;
  double effective_sample_size() const { return neff_; }
  size_t resample_count() const { return resamples_; }

 private:
  void Resample(const std::vector<double>& weights);
  // Association ml or FastSLAM 2.0 (particle_update.cpp): one particle's association, pose draw,
  // landmark updates and existence counts.
  void UpdateParticle(Particle& p, const std::vector<Observation>& observations,
                      const std::vector<Eigen::Matrix2d>& noise);
  // A new landmark in `p` from the sighting `z` from p's pose; returns its key (none: no free key).
  std::optional<uint32_t> AddLandmark(Particle& p, const Observation& z, const Eigen::Matrix2d& Q);
  bool UsesGeneralUpdate() const {
    return !localizing_ && (config_.association != Association::kKnown || config_.proposal != Proposal::kFastSlam1);
  }
  // Global localization's first sighting `z` of `landmark` (noise Q): every particle drawn on the
  // poses it allows (see StartLocalization).
  void DrawOnSighting(const Observation& z, const LandmarkEstimate& landmark, const Eigen::Matrix2d& Q);

  FastSlamConfig config_;
  LandmarkKeys keys_;
  SensorReach reach_;
  AssociationStats association_stats_;
  ExistenceCount frame_detections_;
  // The largest trace of a landmark covariance any map holds (EKF updates only shrink them): how far
  // the association's search must look (association.hpp, Eq. A6).
  double largest_landmark_variance_m2_ = 0;  // this frame's, over the particles; into reach_ after the frame
  Eigen::Matrix2d Q_;
  std::mt19937_64 rng_;
  std::vector<Particle> particles_;
  std::optional<grid::Pose2> last_odom_;
  std::optional<double> first_scan_s_;
  size_t scans_seen_ = 0;
  double neff_;
  size_t resamples_ = 0;
  bool localizing_ = false;
  bool awaiting_first_sighting_ = false;  // global localization before any map landmark was seen
  size_t unknown_sightings_ = 0;
  double relocalise_mahalanobis2_ = 0;
  int relocalise_after_sets_ = 1;
  int surprising_sets_ = 0;  // observation sets in a row that no particle explains
  size_t relocalisations_ = 0;
};

}  // namespace ddslam::fastslam
