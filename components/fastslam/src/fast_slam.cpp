// The FastSLAM filter (see fast_slam.hpp).
#include "fastslam/fast_slam.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "fastslam/resampling.hpp"

namespace ddslam::fastslam {

FastSlam::FastSlam(const FastSlamConfig& config)
    : config_(config),
      keys_(config.association_cell_m),
      reach_(config.existence),
      rng_(config.seed),
      particles_(static_cast<size_t>(config.particles)) {
  config_.Validate();
  Q_ << config.range_variance_m2, 0, 0, config.bearing_variance_rad2;
  neff_ = static_cast<double>(particles_.size());
  if (config_.grid.enabled) {
    const ParticleGrid empty(config_.grid);
    for (auto& p : particles_) p.grid = empty;  // one shared table of empty tiles
  }
}

bool FastSlam::AddScan(const LaserRays& rays, double stamp_s) {
  if (!config_.grid.enabled || localizing_) return false;  // localization maps nothing
  if (!first_scan_s_) first_scan_s_ = stamp_s;
  if (scans_seen_++ % static_cast<size_t>(config_.grid.update_every_n_scans) != 0) return false;
  const double now_s = GridTime(stamp_s);
  for (auto& p : particles_) p.grid.Integrate(p.pose, rays, now_s);
  return true;
}

FastSlam::Progress FastSlam::progress() const {
  Progress p;
  p.last_odom = last_odom_;
  p.first_scan_s = first_scan_s_;
  p.scans_seen = scans_seen_;
  p.resamples = resamples_;
  p.neff = neff_;
  std::ostringstream rng;
  rng << rng_;
  p.rng_state = rng.str();
  p.reach = reach_.measured();
  p.association = association_stats_;
  p.largest_landmark_variance_m2 = largest_landmark_variance_m2_;
  return p;
}

void FastSlam::Restore(std::vector<Particle> particles, const Progress& progress) {
  if (particles.size() != particles_.size()) {
    throw std::invalid_argument(std::to_string(particles.size()) + " particles, the filter is configured for " +
                                std::to_string(particles_.size()) + " (particles)");
  }
  std::istringstream rng(progress.rng_state);
  std::mt19937_64 restored;
  if (!(rng >> restored)) throw std::invalid_argument("the random generator state does not parse");
  rng_ = restored;
  particles_ = std::move(particles);
  last_odom_ = progress.last_odom;
  first_scan_s_ = progress.first_scan_s;
  scans_seen_ = progress.scans_seen;
  resamples_ = progress.resamples;
  neff_ = progress.neff;
  reach_.Restore(progress.reach);
  association_stats_ = progress.association;
  largest_landmark_variance_m2_ = progress.largest_landmark_variance_m2;
}

void FastSlam::set_initial_pose(const grid::Pose2& pose) {
  for (auto& p : particles_) p.pose = pose;
}

void FastSlam::set_initial_landmarks(const LandmarkMap& landmarks) {
  for (auto& p : particles_) p.landmarks = landmarks;
  landmarks.ForEach([&](uint32_t, const LandmarkEstimate& e) {
    largest_landmark_variance_m2_ = std::max(largest_landmark_variance_m2_, e.covariance.trace());
  });
}

void FastSlam::StartLocalization(const LandmarkMap& map, const std::optional<grid::Pose2>& initial, double sigma_xy_m,
                                 double sigma_yaw_rad, double margin_m) {
  if (map.size() == 0) throw std::invalid_argument("the landmark map to localize on holds no landmark");
  for (const double v : {sigma_xy_m, sigma_yaw_rad, margin_m}) {
    if (!(std::isfinite(v) && v >= 0))
      throw std::invalid_argument("localization sigmas and margin must be finite and >= 0");
  }
  if (initial && !(std::isfinite(initial->x_m) && std::isfinite(initial->y_m) && std::isfinite(initial->yaw_rad)))
    throw std::invalid_argument("the initial pose must be finite");
  double min_x = INFINITY, min_y = INFINITY, max_x = -INFINITY, max_y = -INFINITY;
  map.ForEach([&](uint32_t, const LandmarkEstimate& e) {
    min_x = std::min(min_x, e.mean.x());
    max_x = std::max(max_x, e.mean.x());
    min_y = std::min(min_y, e.mean.y());
    max_y = std::max(max_y, e.mean.y());
  });
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> x_range(min_x - margin_m, max_x + margin_m);
  std::uniform_real_distribution<double> y_range(min_y - margin_m, max_y + margin_m);
  std::uniform_real_distribution<double> heading(-M_PI, M_PI);
  for (auto& p : particles_) {
    p.landmarks = map;
    p.log_weight = 0;
    if (initial) {
      p.pose = {initial->x_m + sigma_xy_m * normal(rng_), initial->y_m + sigma_xy_m * normal(rng_),
                grid::WrapAngle(initial->yaw_rad + sigma_yaw_rad * normal(rng_))};
    } else {
      p.pose = {x_range(rng_), y_range(rng_), heading(rng_)};
    }
  }
  neff_ = static_cast<double>(particles_.size());
  localizing_ = true;
  awaiting_first_sighting_ = !initial;
}

void FastSlam::set_relocalisation(double mahalanobis2, int after_sets) {
  if (!(std::isfinite(mahalanobis2) && mahalanobis2 >= 0) || after_sets < 1)
    throw std::invalid_argument("relocalisation: the Mahalanobis bound must be finite and >= 0, the set count >= 1");
  relocalise_mahalanobis2_ = mahalanobis2;
  relocalise_after_sets_ = after_sets;
}

void FastSlam::DrawOnSighting(const Observation& z, const LandmarkEstimate& landmark, const Eigen::Matrix2d& Q) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> around(-M_PI, M_PI);
  const double range_sigma_m = std::sqrt(Q(0, 0)), bearing_sigma_rad = std::sqrt(Q(1, 1));
  for (auto& p : particles_) {
    const double phi = around(rng_);
    const double range_m = std::max(0.0, z.range_m + range_sigma_m * normal(rng_));
    p.pose = {landmark.mean.x() + range_m * std::cos(phi), landmark.mean.y() + range_m * std::sin(phi),
              grid::WrapAngle(phi + M_PI - (z.bearing_rad + bearing_sigma_rad * normal(rng_)))};
    p.log_weight = 0;
  }
}

void FastSlam::Predict(const grid::Pose2& odom_pose) {
  if (last_odom_ && config_.proposal == Proposal::kFastSlam2 && !localizing_) {
    for (auto& p : particles_) {
      PoseGaussian g{p.pose, p.motion_covariance};  // drawn at the next observations (FastSLAM 2.0)
      PropagateMotion(g, *last_odom_, odom_pose, config_.alphas);
      p.pose = g.mean;
      p.motion_covariance = g.covariance;
    }
  } else if (last_odom_) {
    for (auto& p : particles_) p.pose = SampleMotionOdometry(p.pose, *last_odom_, odom_pose, config_.alphas, rng_);
  }
  last_odom_ = odom_pose;
}

double FastSlam::Update(const std::vector<Observation>& observations) {
  for (const auto& z : observations) {
    if (!std::isfinite(z.range_m) || !std::isfinite(z.bearing_rad) || !(z.range_m > 0)) {
      throw std::invalid_argument("observation of landmark " + std::to_string(z.id) +
                                  ": range must be finite and > 0, bearing finite");
    }
  }
  // An empty frame tells the existence counters what was not seen; otherwise it changes nothing.
  if (observations.empty() && !(UsesGeneralUpdate() && config_.existence_enabled())) return neff_;
  // Q per observation: the sighting's own covariance where it has one (and it is wanted).
  std::vector<Eigen::Matrix2d> noise(observations.size(), Q_);
  for (size_t k = 0; k < observations.size(); ++k) {
    const auto& c = observations[k].covariance;
    const bool given = c[0] > 0 && c[3] > 0 && std::isfinite(c[0] + c[1] + c[2] + c[3]);
    if (!config_.use_observation_covariance || !given) continue;
    noise[k] << std::max(c[0], config_.observation_variance_floor * Q_(0, 0)), c[1], c[2],
        std::max(c[3], config_.observation_variance_floor * Q_(1, 1));
  }
  if (localizing_) {
    // The map is every particle's (shared): an id it lacks, no particle has.
    for (size_t k = 0; k < observations.size(); ++k) {
      const LandmarkEstimate* known = particles_.front().landmarks.Find(observations[k].id);
      if (known == nullptr) {
        ++unknown_sightings_;
      } else if (awaiting_first_sighting_) {
        DrawOnSighting(observations[k], *known, noise[k]);
        awaiting_first_sighting_ = false;
      }
    }
  }
  // Localization: each sighting's smallest Mahalanobis distance over the particles.
  std::vector<double> best_mahalanobis2(observations.size(), INFINITY);
  if (UsesGeneralUpdate()) {
    for (const auto& z : observations) reach_.Observe(z);
    frame_detections_ = {};
    for (auto& p : particles_) UpdateParticle(p, observations, noise);
    reach_.CountDetections(frame_detections_.expected, frame_detections_.seen);
  } else {
    // Known association with FastSLAM 1.0 (the paper's), and localization.
    for (auto& p : particles_) {
      for (size_t k = 0; k < observations.size(); ++k) {
        const Observation& z = observations[k];
        const Eigen::Matrix2d& Q = noise[k];
        if (const LandmarkEstimate* known = p.landmarks.Find(z.id)) {
          const EkfUpdate u = UpdateLandmark(p.pose, *known, z, Q);
          best_mahalanobis2[k] = std::min(best_mahalanobis2[k], u.mahalanobis2);
          const double gate = config_.outlier_gate_mahalanobis2;
          if (gate > 0 && u.mahalanobis2 > gate) {
            p.log_weight += -0.5 * gate + u.log_normaliser;  // an outlier: no update, bounded penalty
            continue;
          }
          if (!localizing_) p.landmarks.Set(z.id, u.estimate);  // localization: the map stays as loaded
          p.log_weight += u.log_likelihood;
        } else if (!localizing_) {
          // Known correspondences: every particle meets a new landmark at once, so its default
          // importance factor is the same for all and is left out.
          p.landmarks.Set(z.id, InitialiseLandmark(p.pose, z, Q, config_.initial_landmark_variance_m2));
        }
      }
    }
  }
  if (localizing_ && relocalise_mahalanobis2_ > 0) {
    // The sighting no particle explains (the worst), if any: where the robot is, none of them is.
    size_t worst = observations.size();
    for (size_t k = 0; k < observations.size(); ++k) {
      if (std::isfinite(best_mahalanobis2[k]) && best_mahalanobis2[k] > relocalise_mahalanobis2_ &&
          (worst == observations.size() || best_mahalanobis2[k] > best_mahalanobis2[worst]))
        worst = k;
    }
    surprising_sets_ = worst < observations.size() ? surprising_sets_ + 1 : 0;
    if (surprising_sets_ >= relocalise_after_sets_) {
      DrawOnSighting(observations[worst], *particles_.front().landmarks.Find(observations[worst].id), noise[worst]);
      surprising_sets_ = 0;
      ++relocalisations_;
      neff_ = static_cast<double>(particles_.size());
      return neff_;
    }
  }
  std::vector<double> log_weights(particles_.size());
  for (size_t i = 0; i < particles_.size(); ++i) log_weights[i] = particles_[i].log_weight;
  const std::vector<double> weights = NormalisedWeights(log_weights);
  neff_ = EffectiveSampleSize(weights);
  const double before = neff_;
  if (neff_ < config_.resample_threshold * static_cast<double>(particles_.size())) {
    Resample(weights);
  } else {
    // Keep the weights normalised in log space, so they never underflow.
    for (size_t i = 0; i < particles_.size(); ++i) particles_[i].log_weight = std::log(weights[i]);
  }
  return before;
}

void FastSlam::Resample(const std::vector<double>& weights) {
  const std::vector<size_t> parents = LowVarianceResample(weights, rng_);
  std::vector<Particle> next;
  next.reserve(parents.size());
  for (size_t parent : parents) {
    next.push_back(particles_[parent]);  // the landmark map is shared, not copied
    next.back().log_weight = 0;
  }
  particles_.swap(next);
  neff_ = static_cast<double>(particles_.size());
  ++resamples_;
}

const Particle& FastSlam::best() const {
  return *std::max_element(particles_.begin(), particles_.end(),
                           [](const Particle& a, const Particle& b) { return a.log_weight < b.log_weight; });
}

grid::Pose2 FastSlam::MeanPose(Eigen::Matrix3d* covariance) const {
  std::vector<double> log_weights;
  for (const auto& p : particles_) log_weights.push_back(p.log_weight);
  const std::vector<double> w = NormalisedWeights(log_weights);
  double x = 0, y = 0, c = 0, s = 0;
  for (size_t i = 0; i < w.size(); ++i) {
    x += w[i] * particles_[i].pose.x_m;
    y += w[i] * particles_[i].pose.y_m;
    c += w[i] * std::cos(particles_[i].pose.yaw_rad);
    s += w[i] * std::sin(particles_[i].pose.yaw_rad);
  }
  const grid::Pose2 mean{x, y, std::atan2(s, c)};
  if (covariance != nullptr) {
    covariance->setZero();
    for (size_t i = 0; i < w.size(); ++i) {
      const Eigen::Vector3d d(particles_[i].pose.x_m - mean.x_m, particles_[i].pose.y_m - mean.y_m,
                              grid::WrapAngle(particles_[i].pose.yaw_rad - mean.yaw_rad));
      *covariance += w[i] * d * d.transpose();
      // FastSLAM 2.0: each particle is a Gaussian until its next draw.
      if (config_.proposal == Proposal::kFastSlam2) *covariance += w[i] * particles_[i].motion_covariance;
    }
  }
  return mean;
}

}  // namespace ddslam::fastslam
