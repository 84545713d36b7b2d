// Loop closure: the front end's half and the background back end (see loop_closure.hpp).
#include "tinyslam/loop_closure.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <limits>
#include <list>
#include <mutex>
#include <thread>
#include <utility>

#include "grid/cell_block.hpp"
#include "posegraph/pose_graph.hpp"
#include "tinyslam/correlative_matcher.hpp"
#include "tinyslam/drift_covariance.hpp"
#include "tinyslam/odometry_fusion.hpp"
#include "tinyslam/scan_inserter.hpp"

namespace ddslam::tinyslam {

namespace {

grid::Pose2 Inverse(const grid::Pose2& p) { return grid::Between(p, grid::Pose2{}); }

bool Within(const grid::Pose2& d, double linear_m, double angular_rad) {
  return std::hypot(d.x_m, d.y_m) <= linear_m && std::abs(grid::WrapAngle(d.yaw_rad)) <= angular_rad;
}

Eigen::Matrix3d Information(double sigma_xy_m, double sigma_yaw_rad) {
  return Eigen::Vector3d(1 / (sigma_xy_m * sigma_xy_m), 1 / (sigma_xy_m * sigma_xy_m),
                         1 / (sigma_yaw_rad * sigma_yaw_rad))
      .asDiagonal();
}

// A grid like the front end's first one: initial_size_m square around `centre`.
std::unique_ptr<grid::OccupancyGrid> EmptyGrid(const MapConfig& map, double size_m, const grid::Point2& centre) {
  const int cells = static_cast<int>(std::ceil(size_m / map.resolution_m));
  return std::make_unique<grid::OccupancyGrid>(map.resolution_m, cells, cells,
                                               grid::Point2{centre.x_m - size_m / 2, centre.y_m - size_m / 2}, true,
                                               map.unknown_match_value);
}

void InsertKept(const ScanInserter& inserter, grid::OccupancyGrid& grid, const grid::Pose2& robot_pose,
                const KeptScan& scan) {
  inserter.Insert(grid, grid::Compose(robot_pose, scan.mount), scan.Ends(), scan.no_return_angles_rad, scan.quality);
}

// map_rebuild resolved: auto rebuilds from submaps only when the front end matches its local submaps
// (a resumed session's matches the rebuilt map: TinySlam::Restore).
bool RebuildsFromSubmaps(const LoopClosureConfig& config, bool resumed) {
  if (config.map_rebuild != MapRebuild::kAuto) return config.map_rebuild == MapRebuild::kSubmaps;
  return config.local_front_end && !resumed;
}

}  // namespace

bool OptimisationDue(const LoopClosureConfig& config, size_t node, size_t last_optimised_node, size_t optimisations,
                     double since_last_s, double last_took_s) {
  if (optimisations == 0) return true;
  if (node < last_optimised_node + static_cast<size_t>(config.optimize_every_nodes)) return false;
  if (config.deterministic) {
    const auto fraction = static_cast<size_t>(config.optimize_every_fraction * static_cast<double>(node + 1));
    return node >= last_optimised_node + fraction;
  }
  // Optimising for last_took_s, then waiting since_last_s: a duty of last_took / (last_took + wait).
  return since_last_s >= last_took_s * (1 / config.live_optimisation_duty - 1);
}

std::vector<BeamEnd> KeptScan::Ends(size_t max_count) const {
  const size_t stride =
      max_count == 0 || ends_xy_m.size() <= max_count ? 1 : (ends_xy_m.size() + max_count - 1) / max_count;
  std::vector<BeamEnd> ends;
  ends.reserve(ends_xy_m.size() / stride + 1);
  for (size_t i = 0; i < ends_xy_m.size(); i += stride) {
    const double x = ends_xy_m[i][0], y = ends_xy_m[i][1];
    ends.push_back({{x, y}, std::hypot(x, y), std::atan2(y, x)});
  }
  return ends;
}

size_t KeptScan::MemoryBytes() const {
  return sizeof(KeptScan) + ends_xy_m.capacity() * sizeof(ends_xy_m[0]) +
         no_return_angles_rad.capacity() * sizeof(float);
}

// A correction the back end computed after node `last_node`: every node's optimised pose up to it,
// and the map rebuilt from them.
struct LoopClosure::BackendResult {
  size_t last_node = 0;
  std::vector<grid::Pose2> poses;
  std::unique_ptr<grid::OccupancyGrid> map;
};

// The background thread and the state only it touches (graph, kept scans, submaps, pyramids).
class LoopClosure::Backend {
 public:
  Backend(const LoopClosureConfig& config, const MapConfig& map_config,
          std::shared_ptr<const grid::OccupancyGrid> base_map)
      : config_(config),
        map_config_(map_config),
        inserter_(map_config),
        base_map_(std::move(base_map)),
        from_submaps_(RebuildsFromSubmaps(config, base_map_ != nullptr)),
        thread_([this] { Run(); }) {}

  ~Backend() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }

  // One node: `step` is its pose in the previous node's frame (for node 0, its pose in the map).
  // `step_covariance`: the odometry's covariance of `step`, in the previous node's frame.
  void Submit(size_t index, const grid::Pose2& step, const Eigen::Matrix3d& step_covariance,
              std::shared_ptr<const KeptScan> scan) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      jobs_.push_back({index, step, step_covariance, std::move(scan), false});
    }
    wake_.notify_all();
  }

  // Waits until every node up to `index` has been processed.
  void WaitProcessed(size_t index) {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return processed_ > index; });
  }

  // Waits for every submitted node, then optimises once more if closures came since the last time.
  void Flush() {
    std::unique_lock<std::mutex> lock(mutex_);
    jobs_.push_back({0, {}, Eigen::Matrix3d::Zero(), nullptr, true});
    wake_.notify_all();
    done_.wait(lock, [&] { return jobs_.empty() && !busy_; });
  }

  // The newest result computed after a node <= `limit` (older ones are dropped: a result holds every
  // pose), if any.
  std::optional<BackendResult> TakeResult(size_t limit) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::optional<BackendResult> taken;
    while (!results_.empty() && results_.front().last_node <= limit) {
      taken = std::move(results_.front());
      results_.pop_front();
    }
    return taken;
  }

  LoopClosureStats stats() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return stats_;
  }

 private:
  struct Job {
    size_t index;
    grid::Pose2 step;
    Eigen::Matrix3d step_covariance;
    std::shared_ptr<const KeptScan> scan;
    bool flush;
  };
  // A finished submap: its scans inserted in its own frame, a graph node tied to each of its scans'
  // nodes (Cartographer's intra-submap constraints), so its pose follows all of them rather than one.
  struct FrozenSubmap {
    size_t first_node, last_node;  // scan nodes
    size_t graph_node;
    double resolution_m;
    grid::Point2 origin;
    int width, height;
    std::vector<uint8_t> match_values;  // round(255 * MatchValue), row-major
    // For the map rebuild: the cells of its nodes but the last, which is the next submap's first,
    // so every node is merged once (map_rebuild: submaps only).
    grid::CellBlock map_cells;
  };
  // A closure the search found: the pose of scan node `node` (graph node `scan_graph`) in the frame of
  // the submap with graph node `anchor`.
  struct Candidate {
    size_t anchor, node, scan_graph;
    grid::Pose2 measured;
    double score;
    Eigen::Matrix3d information;
  };

  // The curvature of the closure's score on the submap, its eigenvalues capped at the closure sigmas;
  // nullopt when some direction has less than closure_min_information_ratio of the cap (a corridor
  // seen from inside it: the match cannot tell where along it the robot is).
  std::optional<Eigen::Matrix3d> ClosureInformation(const MaxPooledPyramid& pyramid, const std::vector<BeamEnd>& ends,
                                                    const KeptScan& scan, const CorrelativeMatch& match) const {
    const auto score = [&](const grid::Pose2& p) { return InterpolatedScore(pyramid, ends, scan.mount, p); };
    const Eigen::Matrix3d curvature =
        CurvatureInformation(score, match.pose, config_.closure_curvature_step_m, config_.closure_curvature_step_rad,
                             config_.closure_score_temperature, match.score);
    const Eigen::Matrix3d cap = Information(config_.closure_sigma_xy_m, config_.closure_sigma_yaw_rad);
    // In coordinates where the cap is the identity, the eigenvalues are limited to 1.
    const Eigen::Matrix3d root = cap.cwiseSqrt(), inverse_root = root.inverse();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(inverse_root * curvature * inverse_root);
    const Eigen::Vector3d capped = eigen.eigenvalues().cwiseMax(0.0).cwiseMin(1.0);
    if (capped.minCoeff() < config_.closure_min_information_ratio) return std::nullopt;
    const Eigen::Matrix3d whitened = eigen.eigenvectors() * capped.asDiagonal() * eigen.eigenvectors().transpose();
    // The graph's closure error is in the measured pose's frame (pose_graph.hpp Eq. 1), the
    // curvature in the submap's: rotated by the measured yaw.
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    const double c = std::cos(match.pose.yaw_rad), s = std::sin(match.pose.yaw_rad);
    rotation.topLeftCorner<2, 2>() << c, -s, s, c;
    const Eigen::Matrix3d information = rotation.transpose() * (root * whitened * root) * rotation;
    return (information + information.transpose()) / 2;
  }

  void Run() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (true) {
      wake_.wait(lock, [&] { return stop_ || !jobs_.empty(); });
      if (stop_) return;
      Job job = std::move(jobs_.front());
      jobs_.pop_front();
      // Live: when the front end is far ahead, the new nodes join the graph without a search.
      const bool behind = !config_.deterministic && jobs_.size() > kMaxBacklogNodes;
      busy_ = true;
      lock.unlock();
      std::optional<BackendResult> result = job.flush ? FlushNow() : Process(job, behind);
      lock.lock();
      busy_ = false;
      if (result) results_.push_back(std::move(*result));
      if (!job.flush) processed_ = job.index + 1;
      stats_ = working_stats_;
      done_.notify_all();
    }
  }

  std::optional<BackendResult> Process(const Job& job, bool behind) {
    const size_t k = job.index;
    scan_graph_.push_back(graph_.AddNode(k == 0 ? job.step : grid::Compose(ScanPose(k - 1), job.step)));
    scans_.push_back(job.scan);
    travel_m_.push_back(k == 0 ? 0.0 : travel_m_.back() + std::hypot(job.step.x_m, job.step.y_m));
    working_stats_.memory_bytes += job.scan->MemoryBytes();
    if (k > 0) {
      drift_covariance_ = ComposeCovariance(drift_covariance_, ScanPose(k - 1), job.step, job.step_covariance);
      const double d = std::hypot(job.step.x_m, job.step.y_m);
      graph_.AddEdge({scan_graph_[k - 1], scan_graph_[k], job.step,
                      Information(config_.step_sigma_xy_m + config_.step_sigma_xy_per_m * d,
                                  config_.step_sigma_yaw_rad + config_.step_sigma_yaw_per_m * d),
                      false});
    }
    working_stats_.nodes = k + 1;
    if (k + 1 - active_first_ >= static_cast<size_t>(config_.submap_nodes) ||
        travel_m_[k] - travel_m_[active_first_] >= config_.submap_max_travel_m) {
      Freeze(active_first_, k);
      active_first_ = k;  // consecutive submaps share a node
    }
    if (behind) {
      ++working_stats_.skipped_searches;
    } else if (k % static_cast<size_t>(config_.search_every_nodes) == 0) {
      Search(k);
    }
    DecidePending(k, false);
    if (closures_since_optimisation_ == 0) return std::nullopt;
    const double since_last_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - last_optimisation_end_).count();
    if (OptimisationDue(config_, k, last_optimised_node_, working_stats_.optimisations, since_last_s,
                        working_stats_.last_optimisation_s)) {
      return OptimizeAndRebuild(k);
    }
    return std::nullopt;
  }

  // The end of the data: what is left optimised, and the last map rebuilt exactly from every node:
  // it is what gets saved and later localized on (on the merged submaps' map of Intel, one of
  // RunLocalizationIntel's two runs localized 889 of 910 scans; 903 and 908 on the exact map).
  std::optional<BackendResult> FlushNow() {
    if (scans_.empty()) return std::nullopt;
    DecidePending(scans_.size() - 1, true);
    if (closures_since_optimisation_ > 0) return OptimizeAndRebuild(scans_.size() - 1, true);
    if (from_submaps_ && working_stats_.optimisations > 0) return Rebuild(scans_.size() - 1, true);
    return std::nullopt;
  }

  const grid::Pose2& ScanPose(size_t k) const { return graph_.pose(scan_graph_[k]); }

  void Freeze(size_t first, size_t last) {
    // The submap's frame is its middle node's pose at freezing.
    const grid::Pose2 frame = ScanPose((first + last) / 2);
    const size_t graph_node = graph_.AddNode(frame);
    const std::unique_ptr<grid::OccupancyGrid> grid = EmptyGrid(map_config_, 2 * config_.max_range_m, {0, 0});
    grid::CellBlock map_cells;
    for (size_t i = first; i <= last; ++i) {
      if (i == last && from_submaps_) map_cells = grid::CropObserved(*grid);
      const grid::Pose2 in_submap = grid::Between(frame, ScanPose(i));
      InsertKept(inserter_, *grid, in_submap, *scans_[i]);
      graph_.AddEdge({graph_node, scan_graph_[i], in_submap,
                      Information(config_.submap_sigma_xy_m, config_.submap_sigma_yaw_rad), false});
    }
    FrozenSubmap submap{first,         last,           graph_node, grid->resolution_m(), grid->origin(),
                        grid->width(), grid->height(), {},         std::move(map_cells)};
    submap.match_values.resize(static_cast<size_t>(grid->width()) * static_cast<size_t>(grid->height()));
    for (int y = 0; y < grid->height(); ++y) {
      for (int x = 0; x < grid->width(); ++x) {
        submap.match_values[static_cast<size_t>(y) * static_cast<size_t>(grid->width()) + static_cast<size_t>(x)] =
            static_cast<uint8_t>(std::lround(255.0f * grid->MatchValue({x, y})));
      }
    }
    working_stats_.memory_bytes += submap.match_values.capacity() + submap.map_cells.MemoryBytes();
    submaps_.push_back(std::move(submap));
    working_stats_.submaps = submaps_.size();
  }

  // The pyramid of frozen submap `s`, from the cache or built (the least recently used one dropped).
  std::shared_ptr<const MaxPooledPyramid> PyramidOf(size_t s) {
    for (auto it = pyramids_.begin(); it != pyramids_.end(); ++it) {
      if (it->first != s) continue;
      pyramids_.splice(pyramids_.begin(), pyramids_, it);
      return it->second;
    }
    const FrozenSubmap& m = submaps_[s];
    auto pyramid = std::make_shared<const MaxPooledPyramid>(m.resolution_m, m.origin, m.width, m.height, m.match_values,
                                                            config_.pyramid_depth);
    pyramids_.emplace_front(s, pyramid);
    working_stats_.memory_bytes += PyramidBytes(m);
    if (pyramids_.size() > static_cast<size_t>(config_.pyramid_cache)) {
      working_stats_.memory_bytes -= PyramidBytes(submaps_[pyramids_.back().first]);
      pyramids_.pop_back();
    }
    return pyramid;
  }

  size_t PyramidBytes(const FrozenSubmap& m) const {
    const size_t pad = (size_t{1} << (config_.pyramid_depth - 1)) - 1;
    return static_cast<size_t>(config_.pyramid_depth) * (static_cast<size_t>(m.width) + pad) *
           (static_cast<size_t>(m.height) + pad) * sizeof(float);
  }

  // The nearest frozen submaps within reach of node k, searched for a closure.
  void Search(size_t k) {
    const grid::Pose2 pose = ScanPose(k);
    // The window covers window_sigmas of the drift since the last closure, within the bounds.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> xy(drift_covariance_.topLeftCorner<2, 2>());
    const double window_m = std::clamp(config_.window_sigmas * std::sqrt(std::max(0.0, xy.eigenvalues()(1))),
                                       config_.window_m, config_.window_max_m);
    const double window_rad = std::clamp(config_.window_sigmas * std::sqrt(std::max(0.0, drift_covariance_(2, 2))),
                                         config_.window_min_rad, config_.window_rad);
    std::vector<std::pair<double, size_t>> near;
    for (size_t s = 0; s < submaps_.size(); ++s) {
      if (submaps_[s].last_node + static_cast<size_t>(config_.skip_recent_nodes) > k) continue;
      double nearest_m = std::numeric_limits<double>::infinity();
      for (size_t i = submaps_[s].first_node; i <= submaps_[s].last_node; ++i) {
        const grid::Pose2& p = ScanPose(i);
        nearest_m = std::min(nearest_m, std::hypot(p.x_m - pose.x_m, p.y_m - pose.y_m));
      }
      if (nearest_m <= window_m + config_.search_reach_m) near.emplace_back(nearest_m, s);
    }
    std::sort(near.begin(), near.end());
    if (near.size() > static_cast<size_t>(config_.max_submaps_per_search))
      near.resize(static_cast<size_t>(config_.max_submaps_per_search));
    if (near.empty()) return;
    const std::vector<BeamEnd> ends = scans_[k]->Ends(static_cast<size_t>(config_.search_beams));
    for (const auto& [distance_m, s] : near) {
      const size_t anchor = submaps_[s].graph_node;
      ++working_stats_.searches;
      const std::shared_ptr<const MaxPooledPyramid> pyramid = PyramidOf(s);
      const std::optional<CorrelativeMatch> match =
          MatchInWindow(*pyramid, ends, scans_[k]->mount, grid::Between(graph_.pose(anchor), pose),
                        {window_m, window_rad}, config_.min_score);
      if (!match) continue;
      ++working_stats_.candidates;
      // Off the search's cell and angle grid.
      const CorrelativeMatch refined =
          RefineMatch(*pyramid, ends, scans_[k]->mount, match->pose, AngularStep(*pyramid, ends, scans_[k]->mount));
      const std::optional<Eigen::Matrix3d> information = ClosureInformation(*pyramid, ends, *scans_[k], refined);
      if (!information) {
        ++working_stats_.degenerate_candidates;
        continue;
      }
      const Candidate candidate{anchor, k, scan_graph_[k], refined.pose, match->score, *information};
      if (Within(grid::Between(ScanPose(k), Implied(candidate)), config_.verify_m, config_.verify_rad)) {
        AcceptWithAgreeing(candidate);
      } else {
        if (PriorDistanceSquared(candidate) > config_.window_sigmas * config_.window_sigmas)
          ++working_stats_.implausible_candidates;
        pending_.push_back(candidate);
      }
    }
  }

  // The map-frame pose of the candidate's node that it implies.
  grid::Pose2 Implied(const Candidate& c) const { return grid::Compose(graph_.pose(c.anchor), c.measured); }

  // Whether two candidates tell the same correction: the relative pose of their nodes they imply
  // agrees with the graph's within verify_m and verify_rad (for one node: the same pose).
  bool Agree(const Candidate& a, const Candidate& b) const {
    const grid::Pose2 by_graph = grid::Between(graph_.pose(a.scan_graph), graph_.pose(b.scan_graph));
    const grid::Pose2 by_closures = grid::Between(Implied(a), Implied(b));
    return Within(grid::Between(by_graph, by_closures), config_.verify_m, config_.verify_rad);
  }

  // The squared Mahalanobis distance of the candidate's implied pose from the graph's, under the
  // drift since the last closure plus the closure's own caps.
  double PriorDistanceSquared(const Candidate& c) const {
    const grid::Pose2& estimate = graph_.pose(c.scan_graph);
    const grid::Pose2 implied = Implied(c);
    const Eigen::Vector3d error(implied.x_m - estimate.x_m, implied.y_m - estimate.y_m,
                                grid::Between(estimate, implied).yaw_rad);
    const Eigen::Matrix3d cap = Information(config_.closure_sigma_xy_m, config_.closure_sigma_yaw_rad).inverse();
    return MahalanobisSquared(error, drift_covariance_ + cap);
  }

  // A candidate that agrees with the graph within verify_m and verify_rad is accepted at once, with
  // the waiting candidates that agree with it; the others are dropped.
  void AcceptWithAgreeing(const Candidate& c) {
    Accept(c);
    for (const Candidate& waiting : pending_) {
      const bool same = waiting.node == c.node && waiting.anchor == c.anchor;
      if (!same && Agree(waiting, c)) Accept(waiting);
    }
    pending_.clear();
  }

  // The other candidates wait verify_nodes nodes for one another (or the end of the data). Then the
  // hypothesis taken is the one told by candidates at two nodes or more that lies nearest the graph's
  // pose (Mahalanobis, as above), or else a lone candidate within window_sigmas of it. Where a place
  // repeats (a ring corridor around a round core, a row of doors), a partial view fits several copies
  // of it equally well and consecutive nodes match the same copy, so a pair agreeing is not enough:
  // copies lie farther from the graph's pose than the place itself (measured in docs/simulator.md).
  void DecidePending(size_t k, bool end_of_data) {
    if (pending_.empty()) return;
    if (!end_of_data && pending_.front().node + static_cast<size_t>(config_.verify_nodes) >= k) return;
    const Candidate* chosen = nullptr;
    bool chosen_supported = false;
    double chosen_distance = std::numeric_limits<double>::infinity();
    for (const Candidate& c : pending_) {
      const bool supported = std::any_of(pending_.begin(), pending_.end(), [&](const Candidate& other) {
        return other.node != c.node && Agree(other, c);
      });
      const double distance = PriorDistanceSquared(c);
      if (!supported && distance > config_.window_sigmas * config_.window_sigmas) continue;
      if (chosen != nullptr &&
          (chosen_supported > supported || (chosen_supported == supported && chosen_distance <= distance))) {
        continue;
      }
      chosen = &c;
      chosen_supported = supported;
      chosen_distance = distance;
    }
    if (chosen != nullptr) {
      const Candidate taken = *chosen;
      AcceptWithAgreeing(taken);
      return;
    }
    while (!pending_.empty() &&
           (end_of_data || pending_.front().node + static_cast<size_t>(config_.verify_nodes) < k)) {
      pending_.pop_front();
    }
  }

  void Accept(const Candidate& c) {
    graph_.AddEdge({c.anchor, c.scan_graph, c.measured, c.information, true});
    ++working_stats_.closures;
    ++closures_since_optimisation_;
  }

  BackendResult OptimizeAndRebuild(size_t k, bool exact_map = false) {
    const auto start = std::chrono::steady_clock::now();
    const posegraph::SolverSummary solved = graph_.Optimize();
    drift_covariance_.setZero();  // the newest node is tied to the map by the closures again
    const double solve_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    BackendResult result = Rebuild(k, exact_map);
    closures_since_optimisation_ = 0;
    last_optimised_node_ = k;
    last_optimisation_end_ = std::chrono::steady_clock::now();
    const double took_s = std::chrono::duration<double>(last_optimisation_end_ - start).count();
    ++working_stats_.optimisations;
    working_stats_.last_optimisation_s = took_s;
    working_stats_.max_optimisation_s = std::max(working_stats_.max_optimisation_s, took_s);
    working_stats_.total_optimisation_s += took_s;
    working_stats_.max_solve_s = std::max(working_stats_.max_solve_s, solve_s);
    working_stats_.max_solver_iterations = std::max(working_stats_.max_solver_iterations, solved.iterations);
    return result;
  }

  // The graph's poses of nodes 0..k and the map rebuilt from them: the frozen submaps merged and the
  // nodes after them inserted (map_rebuild resolved to submaps, `exact` false), or every node inserted.
  BackendResult Rebuild(size_t k, bool exact) {
    const auto start = std::chrono::steady_clock::now();
    BackendResult result;
    result.last_node = k;
    result.poses.reserve(k + 1);
    for (size_t i = 0; i <= k; ++i) result.poses.push_back(ScanPose(i));
    result.map = base_map_
                     ? std::make_unique<grid::OccupancyGrid>(*base_map_)
                     : EmptyGrid(map_config_, map_config_.initial_size_m, {result.poses[0].x_m, result.poses[0].y_m});
    size_t first_inserted = 0;
    if (from_submaps_ && !exact) {
      // Frozen submaps cover nodes [0, active_first_), each node once.
      for (const FrozenSubmap& submap : submaps_)
        grid::MergeBlock(*result.map, graph_.pose(submap.graph_node), submap.map_cells);
      first_inserted = active_first_;
    }
    for (size_t i = first_inserted; i <= k; ++i) InsertKept(inserter_, *result.map, result.poses[i], *scans_[i]);
    const double rebuild_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    working_stats_.max_rebuild_s = std::max(working_stats_.max_rebuild_s, rebuild_s);
    working_stats_.total_rebuild_s += rebuild_s;
    return result;
  }

  static constexpr size_t kMaxBacklogNodes = 20;

  const LoopClosureConfig config_;
  const MapConfig map_config_;
  const ScanInserter inserter_;
  const std::shared_ptr<const grid::OccupancyGrid> base_map_;
  const bool from_submaps_;  // the map rebuild (map_rebuild, resolved)

  // The worker's own state.
  posegraph::PoseGraph graph_;
  std::vector<std::shared_ptr<const KeptScan>> scans_;
  std::vector<size_t> scan_graph_;  // each scan node's graph node (submaps are graph nodes too)
  std::vector<double> travel_m_;    // distance driven up to each node
  std::vector<FrozenSubmap> submaps_;
  size_t active_first_ = 0;
  std::list<std::pair<size_t, std::shared_ptr<const MaxPooledPyramid>>> pyramids_;  // most recent first
  std::deque<Candidate> pending_;  // closures outside the drift gate, waiting for a second
  size_t closures_since_optimisation_ = 0;
  size_t last_optimised_node_ = 0;
  std::chrono::steady_clock::time_point last_optimisation_end_;
  Eigen::Matrix3d drift_covariance_ = Eigen::Matrix3d::Zero();  // of the newest node, since the last closure
  LoopClosureStats working_stats_;

  // Shared with the front end, under mutex_.
  mutable std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::deque<Job> jobs_;
  std::deque<BackendResult> results_;
  size_t processed_ = 0;
  bool busy_ = false, stop_ = false;
  LoopClosureStats stats_;

  std::thread thread_;  // last: starts once everything above is constructed
};

LoopClosure::LoopClosure(const LoopClosureConfig& config, const MapConfig& map_config,
                         std::shared_ptr<const grid::OccupancyGrid> base_map)
    : config_(config),
      map_config_(map_config),
      backend_(std::make_unique<Backend>(config, map_config, std::move(base_map))) {}

LoopClosure::~LoopClosure() = default;

std::optional<LoopClosure::Correction> LoopClosure::AddScan(const grid::Pose2& pose,
                                                            const Eigen::Matrix3d& step_covariance, const Scan& scan,
                                                            const std::vector<BeamEnd>& ends, float quality,
                                                            const std::vector<float>& no_return_angles_rad) {
  // The step's covariance chained in the frame of the last node.
  if (!scans_.empty()) {
    const grid::Pose2 last = grid::Compose(node_poses_[scans_.back().node], scans_.back().from_node);
    since_node_covariance_ =
        ComposeCovariance(since_node_covariance_, scans_.back().from_node, grid::Between(last, pose), step_covariance);
  }
  const bool node =
      node_poses_.empty() || !Within(grid::Between(node_poses_.back(), pose), config_.node_min_travel_m - 1e-12,
                                     config_.node_min_turn_rad - 1e-12);
  if (node) {
    auto kept = std::make_shared<KeptScan>();
    kept->mount = scan.mount;
    kept->quality = quality;
    kept->no_return_angles_rad = no_return_angles_rad;
    kept->ends_xy_m.reserve(ends.size());
    for (const BeamEnd& e : ends) {
      if (e.range_m <= config_.max_range_m)
        kept->ends_xy_m.push_back({static_cast<float>(e.point.x_m), static_cast<float>(e.point.y_m)});
    }
    const size_t index = node_poses_.size();
    const grid::Pose2 step = index == 0 ? pose : grid::Between(node_poses_.back(), pose);
    node_poses_.push_back(pose);
    scans_.push_back({index, {}});
    recent_.push_back({index, kept});
    backend_->Submit(index, step, since_node_covariance_, std::move(kept));
    since_node_covariance_.setZero();
  } else {
    scans_.push_back({node_poses_.size() - 1, grid::Between(node_poses_.back(), pose)});
  }

  std::optional<BackendResult> result;
  if (!config_.deterministic) {
    result = backend_->TakeResult(std::numeric_limits<size_t>::max());
  } else if (node && node_poses_.size() > static_cast<size_t>(config_.apply_lag_nodes)) {
    const size_t due = node_poses_.size() - 1 - static_cast<size_t>(config_.apply_lag_nodes);
    backend_->WaitProcessed(due);
    result = backend_->TakeResult(due);
  }
  if (!result) return std::nullopt;
  return Apply(std::move(*result));
}

std::optional<LoopClosure::Correction> LoopClosure::Finish() {
  if (node_poses_.empty()) return std::nullopt;
  backend_->Flush();
  std::optional<BackendResult> result = backend_->TakeResult(std::numeric_limits<size_t>::max());
  if (!result) return std::nullopt;
  return Apply(std::move(*result));
}

LoopClosure::Correction LoopClosure::Apply(BackendResult result) {
  const size_t n = result.last_node;
  // Nodes up to n take the optimised poses; later ones move with node n (their steps are kept).
  const grid::Pose2 transform = grid::Compose(result.poses[n], Inverse(node_poses_[n]));
  for (size_t i = 0; i < node_poses_.size(); ++i)
    node_poses_[i] = i <= n ? result.poses[i] : grid::Compose(transform, node_poses_[i]);
  while (!recent_.empty() && recent_.front().index <= n) recent_.pop_front();
  const ScanInserter inserter(map_config_);
  for (const RecentNode& r : recent_) InsertKept(inserter, *result.map, node_poses_[r.index], *r.scan);
  ++corrections_;
  return {transform, std::move(result.map)};
}

std::vector<grid::Pose2> LoopClosure::ScanPoses() const {
  std::vector<grid::Pose2> poses;
  poses.reserve(scans_.size());
  for (const ScanRecord& s : scans_) poses.push_back(grid::Compose(node_poses_[s.node], s.from_node));
  return poses;
}

LoopClosureStats LoopClosure::stats() const {
  LoopClosureStats s = backend_->stats();
  s.corrections = corrections_;
  return s;
}

}  // namespace ddslam::tinyslam
