// Localization on a fixed map (see localization.hpp).
#include "tinyslam/localization.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tinyslam/deskew.hpp"
#include "tinyslam/scan_tracking.hpp"

namespace ddslam::tinyslam {

const char* LocalizationStateName(LocalizationState state) {
  switch (state) {
    case LocalizationState::kLost: return "lost";
    case LocalizationState::kRelocalised: return "relocalised";
    case LocalizationState::kTracking: return "tracking";
  }
  return "lost";
}

grid::OccupancyGrid MatchGridFromMap(const grid::OccupancyMap& map, float unknown_match_value, double blur_sigma_m) {
  if (std::abs(map.origin.yaw_rad) > 1e-9) {
    throw std::invalid_argument("the map's origin is rotated (yaw " + std::to_string(map.origin.yaw_rad) +
                                " rad); only an unrotated origin is supported");
  }
  if (map.width <= 0 || map.height <= 0 ||
      map.data.size() != static_cast<size_t>(map.width) * static_cast<size_t>(map.height)) {
    throw std::invalid_argument("the map has " + std::to_string(map.data.size()) + " cells, not " +
                                std::to_string(map.width) + " x " + std::to_string(map.height));
  }
  std::vector<float> probabilities(map.data.size(), unknown_match_value);
  std::vector<uint16_t> counts(map.data.size(), 0);
  for (size_t i = 0; i < map.data.size(); ++i) {
    const int8_t v = map.data[i];
    if (v == -1) continue;
    if (v < 0 || v > 100) throw std::invalid_argument("the map has a cell of value " + std::to_string(v));
    probabilities[i] = static_cast<float>(v) / 100.0f;
    counts[i] = 1;
  }
  if (blur_sigma_m > 0) {
    // Each occupied cell spreads p exp(-d^2 / (2 sigma^2)) over the cells within 2 sigma; a cell keeps
    // the largest value reaching it.
    const std::vector<float> sharp = probabilities;
    const int reach = static_cast<int>(std::ceil(2 * blur_sigma_m / map.resolution_m));
    const double inverse_two_variance = 1.0 / (2 * blur_sigma_m * blur_sigma_m);
    const auto index = [&](int x, int y) { return static_cast<size_t>(y) * static_cast<size_t>(map.width) + x; };
    for (int y = 0; y < map.height; ++y) {
      for (int x = 0; x < map.width; ++x) {
        const float p = counts[index(x, y)] > 0 ? sharp[index(x, y)] : 0.0f;
        if (p <= 0.5f) continue;
        for (int ny = std::max(0, y - reach); ny <= std::min(map.height - 1, y + reach); ++ny) {
          for (int nx = std::max(0, x - reach); nx <= std::min(map.width - 1, x + reach); ++nx) {
            const double d = std::hypot(nx - x, ny - y) * map.resolution_m;
            const float spread = p * static_cast<float>(std::exp(-d * d * inverse_two_variance));
            const size_t n = index(nx, ny);
            if (counts[n] == 0 || spread > probabilities[n]) {
              probabilities[n] = counts[n] == 0 ? std::max(spread, unknown_match_value) : spread;
              counts[n] = 1;
            }
          }
        }
      }
    }
  }
  return grid::OccupancyGrid::FromCells(map.resolution_m, map.width, map.height, {map.origin.x_m, map.origin.y_m},
                                        false, unknown_match_value, std::move(probabilities), std::move(counts));
}

Localizer::Localizer(const TinySlamConfig& config, grid::OccupancyGrid map)
    : config_((config.Validate(), config)),
      map_(std::move(map)),
      pyramid_(map_, config.localization.pyramid_depth),
      matcher_(config.matcher),
      odometry_noise_scale_(config.odometry_fusion.noise_scale_initial) {}

void Localizer::SetInitialPose(const grid::Pose2& pose, const Eigen::Matrix3d& covariance) {
  const LocalizationConfig& c = config_.localization;
  // 3 sigma of the larger of the x and y spreads, and of the yaw spread.
  const double sigma_xy = std::sqrt(std::max({0.0, covariance(0, 0), covariance(1, 1)}));
  const double sigma_yaw = std::sqrt(std::max(0.0, covariance(2, 2)));
  CorrelativeWindow window;
  window.linear_m = std::clamp(3 * sigma_xy, c.initial_window_m, c.initial_window_max_m);
  window.angular_rad = std::clamp(3 * sigma_yaw, c.initial_window_rad, M_PI);
  initial_ = std::make_pair(pose, window);
  dead_reckoned_.reset();
}

grid::Pose2 Localizer::MapCentre() const {
  return {map_.origin().x_m + map_.width() * map_.resolution_m() / 2,
          map_.origin().y_m + map_.height() * map_.resolution_m() / 2, 0.0};
}

CorrelativeWindow Localizer::WholeMap() const {
  CorrelativeWindow window;
  window.linear_m = std::max(map_.width(), map_.height()) * map_.resolution_m() / 2;
  window.angular_rad = M_PI;
  return window;
}

std::vector<CorrelativeMatch> Localizer::SearchPeaks(const std::vector<BeamEnd>& ends, const grid::Pose2& mount,
                                                     const grid::Pose2& centre, const CorrelativeWindow& window,
                                                     size_t count, const CorrelativeWindow& separation) {
  std::vector<BeamEnd> thinned;
  const size_t stride = static_cast<size_t>(ScanMatcher::BeamStride(ends.size(), config_.localization.search_beams));
  for (size_t i = 0; i < ends.size(); i += stride) thinned.push_back(ends[i]);
  std::vector<CorrelativeMatch> peaks = BestMatchesInWindow(
      pyramid_, thinned, mount, centre, window, config_.localization.relocalise_min_score, count, separation);
  if (peaks.empty()) ++failed_searches_;
  const double step_rad = AngularStep(pyramid_, ends, mount);
  for (CorrelativeMatch& peak : peaks) peak.pose = RefineMatch(pyramid_, ends, mount, peak.pose, step_rad).pose;
  return peaks;
}

std::optional<CorrelativeMatch> Localizer::Search(const std::vector<BeamEnd>& ends, const grid::Pose2& mount,
                                                  const grid::Pose2& centre, const CorrelativeWindow& window) {
  std::vector<CorrelativeMatch> best = SearchPeaks(ends, mount, centre, window, 1, {0.0, 0.0});
  if (best.empty()) return std::nullopt;
  return best.front();
}

Eigen::Matrix3d Localizer::SearchCovariance(const std::vector<BeamEnd>& ends, const grid::Pose2& mount) const {
  // The search's resolution: a cell in x and y, one angular step in yaw.
  const double r = map_.resolution_m(), a = AngularStep(pyramid_, ends, mount);
  return Eigen::Vector3d(r * r, r * r, a * a).asDiagonal();
}

void Localizer::SearchHypotheses(const std::vector<BeamEnd>& ends, const grid::Pose2& mount) {
  const LocalizationConfig& c = config_.localization;
  const std::vector<CorrelativeMatch> peaks =
      SearchPeaks(ends, mount, MapCentre(), WholeMap(), static_cast<size_t>(c.hypotheses),
                  {c.hypothesis_separation_m, c.hypothesis_separation_rad});
  const Eigen::Matrix3d covariance = SearchCovariance(ends, mount);
  std::vector<Hypothesis> found;
  for (const CorrelativeMatch& peak : peaks) {
    Hypothesis h;
    h.pose = peak.pose;
    h.odometry_noise_scale = odometry_noise_scale_;
    h.search_score = peak.score;
    h.covariance = covariance;
    // Scored as a tracked match is, so that the means compare.
    h.score_sum = ScanMatcher::Score(map_, ends, mount, h.pose);
    h.scans = 1;
    found.push_back(h);
  }
  if (dead_reckoned_) {
    if (const std::optional<CorrelativeMatch> near =
            Search(ends, mount, *dead_reckoned_, {c.initial_window_m, c.initial_window_rad})) {
      Hypothesis h;
      h.pose = near->pose;
      h.odometry_noise_scale = odometry_noise_scale_;
      h.search_score = near->score;
      h.covariance = covariance;
      h.score_sum = h.last_score = ScanMatcher::Score(map_, ends, mount, h.pose);
      h.scans = 1;
      h.near_last_pose = true;
      found.push_back(h);
    }
  }
  hypotheses_ = std::move(found);
  PruneHypotheses();
}

void Localizer::PruneHypotheses() {
  const LocalizationConfig& c = config_.localization;
  std::sort(hypotheses_.begin(), hypotheses_.end(),
            [](const Hypothesis& a, const Hypothesis& b) { return a.MeanScore() > b.MeanScore(); });
  const auto near =
      std::find_if(hypotheses_.begin(), hypotheses_.end(), [](const Hypothesis& h) { return h.near_last_pose; });
  if (near != hypotheses_.end() && near->last_score >= c.lost_score &&
      near->MeanScore() >= c.initial_pose_score_ratio * hypotheses_.front().MeanScore()) {
    hypotheses_ = {*near};
    return;
  }
  std::vector<Hypothesis> kept;
  for (const Hypothesis& h : hypotheses_) {
    if (h.last_score < c.lost_score && h.scans > 1) continue;
    if (!kept.empty() && !h.near_last_pose && h.scans >= c.hypothesis_min_scans &&
        h.MeanScore() < c.hypothesis_score_ratio * kept.front().MeanScore()) {
      continue;
    }
    const bool twin = std::any_of(kept.begin(), kept.end(), [&](const Hypothesis& k) {
      return std::abs(k.pose.x_m - h.pose.x_m) <= c.hypothesis_separation_m &&
             std::abs(k.pose.y_m - h.pose.y_m) <= c.hypothesis_separation_m &&
             std::abs(grid::WrapAngle(k.pose.yaw_rad - h.pose.yaw_rad)) <= c.hypothesis_separation_rad;
    });
    if (!twin) kept.push_back(h);
  }
  hypotheses_ = std::move(kept);
}

bool Localizer::SearchAroundPrediction(const std::vector<BeamEnd>& ends, const grid::Pose2& mount,
                                       const grid::Pose2& previous, const std::optional<grid::Pose2>& odometry_step,
                                       double scale_before, double& noise_scale, TrackedPose& tracked) {
  const LocalizationConfig& c = config_.localization;
  if (!c.poor_match_search) return false;
  const grid::Pose2 predicted = odometry_step ? grid::Compose(previous, *odometry_step) : previous;
  const std::optional<CorrelativeMatch> near =
      Search(ends, mount, predicted, {c.initial_window_m, c.initial_window_rad});
  if (!near) return false;
  const double near_score = ScanMatcher::Score(map_, ends, mount, near->pose);
  if (near_score <= ScanMatcher::Score(map_, ends, mount, tracked.match.pose)) return false;
  ScanMatcher::Result match = tracked.match;
  match.pose = near->pose;
  match.score = near_score;
  noise_scale = scale_before;
  tracked = FuseMatch(map_, config_, ends, mount, match, previous, odometry_step, noise_scale);
  ++recovered_matches_;
  return true;
}

void Localizer::TrackHypotheses(const std::vector<BeamEnd>& ends, const grid::Pose2& mount,
                                const std::optional<grid::Pose2>& odometry_step) {
  for (Hypothesis& h : hypotheses_) {
    const double scale_before = h.odometry_noise_scale;
    TrackedPose tracked =
        TrackScan(map_, matcher_, config_, ends, mount, h.pose, odometry_step, h.odometry_noise_scale);
    if (tracked.match.score < config_.localization.lost_score) {
      SearchAroundPrediction(ends, mount, h.pose, odometry_step, scale_before, h.odometry_noise_scale, tracked);
    }
    h.pose = tracked.pose;
    h.covariance = tracked.covariance;
    h.last_score = tracked.match.score;
    h.score_sum += tracked.match.score;
    ++h.scans;
  }
  PruneHypotheses();
}

Localizer::Update Localizer::AddScan(const Scan& scan, const grid::Pose2& odom_pose,
                                     const std::optional<grid::Pose2>& sweep_motion) {
  Update update;
  update.rejection = CheckScan(scan);
  if (!update.rejection.empty()) return update;
  update.accepted = true;
  std::vector<BeamEnd> ends = UsableReturns(scan);
  if (sweep_motion) DeskewReturns(ends, scan, *sweep_motion);
  const std::optional<grid::Pose2> odometry_step =
      last_odom_ ? std::optional<grid::Pose2>(grid::Between(*last_odom_, odom_pose)) : std::nullopt;
  last_odom_ = odom_pose;
  if (dead_reckoned_ && odometry_step) dead_reckoned_ = grid::Compose(*dead_reckoned_, *odometry_step);

  // An initial pose, then (when it was not found there, or nothing is known) the whole map.
  std::optional<CorrelativeMatch> found;
  if (initial_) {
    hypotheses_.clear();
    found = Search(ends, scan.mount, initial_->first, initial_->second);
    // The initial pose is a prior: when the search finds the robot near it, the pose matched from the
    // initial pose (the matcher stays near it) is kept unless the search's fits clearly better (along
    // a corridor many poses fit).
    if (found) {
      double scale = odometry_noise_scale_;
      const TrackedPose near =
          TrackScan(map_, matcher_, config_, ends, scan.mount, initial_->first, std::nullopt, scale);
      const double near_score = ScanMatcher::Score(map_, ends, scan.mount, near.pose);
      const double found_score = ScanMatcher::Score(map_, ends, scan.mount, found->pose);
      const LocalizationConfig& c = config_.localization;
      if (near_score >= c.lost_score && near_score >= c.initial_pose_score_ratio * found_score) {
        found = CorrelativeMatch{near.pose, near_score, 0};
      }
    }
    initial_.reset();
    if (!found) state_ = LocalizationState::kLost;
  }
  std::optional<Eigen::Matrix3d> found_covariance;
  if (!found && state_ == LocalizationState::kLost) {
    // The whole map: a search, or the hypotheses of the last one tracked through this scan.
    if (hypotheses_.empty()) {
      SearchHypotheses(ends, scan.mount);
    } else {
      TrackHypotheses(ends, scan.mount, odometry_step);
    }
    if (hypotheses_.size() == 1) {
      const Hypothesis& h = hypotheses_.front();
      found = CorrelativeMatch{h.pose, h.scans == 1 ? h.search_score : h.last_score, 0};
      found_covariance = h.covariance;
      odometry_noise_scale_ = h.odometry_noise_scale;
    }
    update.hypotheses = hypotheses_.size();
  }
  if (found) {
    hypotheses_.clear();
    update.hypotheses = 0;
    pose_ = found->pose;
    state_ = LocalizationState::kRelocalised;
    poor_in_row_ = good_in_row_ = 0;
    good_score_mean_.reset();
    ++relocalisations_;
    update.relocalised = true;
    update.match_score = found->score;
    if (found_covariance) {
      update.covariance = *found_covariance;
    } else {
      update.covariance = SearchCovariance(ends, scan.mount);
    }
  } else if (state_ != LocalizationState::kLost) {
    const double scale_before = odometry_noise_scale_;
    TrackedPose tracked =
        TrackScan(map_, matcher_, config_, ends, scan.mount, pose_, odometry_step, odometry_noise_scale_);
    const LocalizationConfig& c = config_.localization;
    const auto is_good = [&](double score) {
      return score >= c.lost_score && (!good_score_mean_ || score >= c.lost_score_ratio * *good_score_mean_);
    };
    if (tracked.match.score < c.lost_score) {
      SearchAroundPrediction(ends, scan.mount, pose_, odometry_step, scale_before, odometry_noise_scale_, tracked);
    }
    pose_ = tracked.pose;
    update.covariance = tracked.covariance;
    update.match_score = tracked.match.score;
    const double score = tracked.match.score;
    const bool good = is_good(score);
    if (good && state_ == LocalizationState::kTracking) dead_reckoned_ = pose_;
    if (good) good_score_mean_ = good_score_mean_ ? 0.9 * *good_score_mean_ + 0.1 * score : score;
    poor_in_row_ = good ? 0 : poor_in_row_ + 1;
    good_in_row_ = good ? good_in_row_ + 1 : 0;
    // A relocalisation that the next scans do not confirm was wrong.
    const bool lost = state_ == LocalizationState::kRelocalised ? poor_in_row_ > 0 : poor_in_row_ >= c.lost_after_scans;
    if (lost) {
      state_ = LocalizationState::kLost;
      ++losses_;
    } else if (state_ == LocalizationState::kRelocalised && good_in_row_ >= c.confirm_scans) {
      state_ = LocalizationState::kTracking;
    }
  }
  update.state = state_;
  update.localized = state_ != LocalizationState::kLost;
  update.pose = pose_;
  return update;
}

}  // namespace ddslam::tinyslam
