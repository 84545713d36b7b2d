// Branch-and-bound correlative matching over a max-pooled pyramid (see correlative_matcher.hpp).
#include "tinyslam/correlative_matcher.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ddslam::tinyslam {

MaxPooledPyramid::MaxPooledPyramid(double resolution_m, grid::Point2 origin, int width, int height, int depth)
    : resolution_m_(resolution_m), origin_(origin), width_(width), height_(height), pad_(0) {
  if (depth < 1 || depth > 16) throw std::invalid_argument("max-pooled pyramid: depth must be in [1, 16]");
  pad_ = (1 << (depth - 1)) - 1;
  const size_t row = static_cast<size_t>(width_ + pad_);
  levels_.assign(static_cast<size_t>(depth), std::vector<float>(row * static_cast<size_t>(height_ + pad_), 0.0f));
}

MaxPooledPyramid::MaxPooledPyramid(const grid::OccupancyGrid& grid, int depth)
    : MaxPooledPyramid(grid.resolution_m(), grid.origin(), grid.width(), grid.height(), depth) {
  const size_t row = static_cast<size_t>(width_ + pad_);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      levels_[0][static_cast<size_t>(y + pad_) * row + static_cast<size_t>(x + pad_)] = grid.MatchValue({x, y});
    }
  }
  Pool();
}

MaxPooledPyramid::MaxPooledPyramid(double resolution_m, grid::Point2 origin, int width, int height,
                                   const std::vector<uint8_t>& match_values, int depth)
    : MaxPooledPyramid(resolution_m, origin, width, height, depth) {
  if (match_values.size() != static_cast<size_t>(width) * static_cast<size_t>(height)) {
    throw std::invalid_argument("max-pooled pyramid: " + std::to_string(match_values.size()) + " values for " +
                                std::to_string(width) + " x " + std::to_string(height) + " cells");
  }
  const size_t row = static_cast<size_t>(width_ + pad_);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      levels_[0][static_cast<size_t>(y + pad_) * row + static_cast<size_t>(x + pad_)] =
          match_values[static_cast<size_t>(y) * static_cast<size_t>(width_) + static_cast<size_t>(x)] / 255.0f;
    }
  }
  Pool();
}

void MaxPooledPyramid::Pool() {
  const size_t row = static_cast<size_t>(width_ + pad_);
  // L_d(x, y) = max of L_{d-1} at (x, y), (x + s, y), (x, y + s), (x + s, y + s), s = 2^(d-1).
  for (int d = 1; d < depth(); ++d) {
    const int s = 1 << (d - 1);
    std::vector<float>& level = levels_[static_cast<size_t>(d)];
    for (int y = -pad_; y < height_; ++y) {
      for (int x = -pad_; x < width_; ++x) {
        level[static_cast<size_t>(y + pad_) * row + static_cast<size_t>(x + pad_)] =
            std::max(std::max(Value(d - 1, x, y), Value(d - 1, x + s, y)),
                     std::max(Value(d - 1, x, y + s), Value(d - 1, x + s, y + s)));
      }
    }
  }
}

void MaxPooledPyramid::CellOf(double x_m, double y_m, int& x, int& y) const {
  x = static_cast<int>(std::floor((x_m - origin_.x_m) / resolution_m_));
  y = static_cast<int>(std::floor((y_m - origin_.y_m) / resolution_m_));
}

double MaxPooledPyramid::InterpolatedValue(double x_m, double y_m) const {
  const double gx = (x_m - origin_.x_m) / resolution_m_ - 0.5, gy = (y_m - origin_.y_m) / resolution_m_ - 0.5;
  const int x0 = static_cast<int>(std::floor(gx)), y0 = static_cast<int>(std::floor(gy));
  const double fx = gx - x0, fy = gy - y0;
  return (1 - fy) * ((1 - fx) * Value(0, x0, y0) + fx * Value(0, x0 + 1, y0)) +
         fy * ((1 - fx) * Value(0, x0, y0 + 1) + fx * Value(0, x0 + 1, y0 + 1));
}

double AngularStep(const MaxPooledPyramid& pyramid, const std::vector<BeamEnd>& ends, const grid::Pose2& mount) {
  const double r = pyramid.resolution_m();
  double farthest_m = r;
  for (const BeamEnd& e : ends) {
    const grid::Point2 p = grid::Transform(mount, e.point);
    farthest_m = std::max(farthest_m, std::hypot(p.x_m, p.y_m));
  }
  return std::acos(1.0 - r * r / (2.0 * farthest_m * farthest_m));
}

double InterpolatedScore(const MaxPooledPyramid& pyramid, const std::vector<BeamEnd>& ends, const grid::Pose2& mount,
                         const grid::Pose2& pose) {
  if (ends.empty()) return 0.0;
  const grid::Pose2 laser = grid::Compose(pose, mount);
  double sum = 0;
  for (const BeamEnd& e : ends) {
    const grid::Point2 p = grid::Transform(laser, e.point);
    sum += pyramid.InterpolatedValue(p.x_m, p.y_m);
  }
  return sum / static_cast<double>(ends.size());
}

CorrelativeMatch RefineMatch(const MaxPooledPyramid& pyramid, const std::vector<BeamEnd>& ends,
                             const grid::Pose2& mount, const grid::Pose2& start, double angular_step_rad,
                             int halvings) {
  CorrelativeMatch best{start, InterpolatedScore(pyramid, ends, mount, start), 1};
  double step_m = pyramid.resolution_m() / 2, step_rad = angular_step_rad / 2;
  for (int h = 0; h <= halvings; ++h, step_m /= 2, step_rad /= 2) {
    for (bool improved = true; improved;) {
      improved = false;
      const grid::Pose2 around = best.pose;
      const grid::Pose2 moves[6] = {{step_m, 0, 0},  {-step_m, 0, 0},  {0, step_m, 0},
                                    {0, -step_m, 0}, {0, 0, step_rad}, {0, 0, -step_rad}};
      for (const grid::Pose2& m : moves) {
        const grid::Pose2 candidate{around.x_m + m.x_m, around.y_m + m.y_m,
                                    grid::WrapAngle(around.yaw_rad + m.yaw_rad)};
        const double score = InterpolatedScore(pyramid, ends, mount, candidate);
        ++best.candidates_scored;
        if (score > best.score + 1e-12) {
          best.pose = candidate;
          best.score = score;
          improved = true;
        }
      }
    }
  }
  return best;
}

namespace {

// The end points' cells for each searched yaw, with the window in cells.
struct SearchSpace {
  std::vector<double> yaws_rad;
  std::vector<std::vector<std::pair<int, int>>> cells;  // per yaw: each end point's cell at offset 0
  int linear_cells = 0;
};

SearchSpace Discretise(const MaxPooledPyramid& pyramid, const std::vector<BeamEnd>& ends, const grid::Pose2& mount,
                       const grid::Pose2& centre, const CorrelativeWindow& window) {
  SearchSpace space;
  const double r = pyramid.resolution_m();
  const double step_rad = AngularStep(pyramid, ends, mount);
  const int yaw_steps = static_cast<int>(std::ceil(window.angular_rad / step_rad));
  space.linear_cells = static_cast<int>(std::ceil(window.linear_m / r));
  for (int k = -yaw_steps; k <= yaw_steps; ++k) {
    const double yaw = grid::WrapAngle(centre.yaw_rad + k * step_rad);
    const grid::Pose2 laser = grid::Compose({centre.x_m, centre.y_m, yaw}, mount);
    std::vector<std::pair<int, int>> cells;
    cells.reserve(ends.size());
    for (const BeamEnd& e : ends) {
      const grid::Point2 p = grid::Transform(laser, e.point);
      int x = 0, y = 0;
      pyramid.CellOf(p.x_m, p.y_m, x, y);
      cells.emplace_back(x, y);
    }
    space.yaws_rad.push_back(yaw);
    space.cells.push_back(std::move(cells));
  }
  return space;
}

struct Candidate {
  int yaw_index = 0, x = 0, y = 0;  // offsets in cells
  double score = 0;
};

double ScoreAt(const MaxPooledPyramid& pyramid, int level, const std::vector<std::pair<int, int>>& cells, int dx,
               int dy) {
  double sum = 0;
  for (const auto& [x, y] : cells) sum += pyramid.Value(level, x + dx, y + dy);
  return cells.empty() ? 0.0 : sum / static_cast<double>(cells.size());
}

// The best full-resolution candidates found so far, best first: at most `count`, no two within the
// separation of each other (the best of each neighbourhood stands for it). A candidate must score
// above Bound() to enter: min_score until `count` are held, then the worst held.
class Leaders {
 public:
  Leaders(const SearchSpace& space, size_t count, int separation_cells, double separation_rad, double min_score)
      : space_(space),
        count_(count),
        separation_cells_(separation_cells),
        separation_rad_(separation_rad),
        min_score_(min_score - 1e-12) {}

  double Bound() const { return held_.size() < count_ ? min_score_ : held_.back().score; }
  void Offer(const Candidate& c) {
    if (c.score <= Bound()) return;
    for (const Candidate& h : held_) {
      if (Near(h, c) && h.score >= c.score) return;
    }
    held_.erase(std::remove_if(held_.begin(), held_.end(), [&](const Candidate& h) { return Near(h, c); }),
                held_.end());
    held_.insert(std::upper_bound(held_.begin(), held_.end(), c,
                                  [](const Candidate& a, const Candidate& b) { return a.score > b.score; }),
                 c);
    if (held_.size() > count_) held_.pop_back();
  }
  const std::vector<Candidate>& held() const { return held_; }

 private:
  bool Near(const Candidate& a, const Candidate& b) const {
    if (std::abs(a.x - b.x) > separation_cells_ || std::abs(a.y - b.y) > separation_cells_) return false;
    const double yaw_a = space_.yaws_rad[static_cast<size_t>(a.yaw_index)];
    const double yaw_b = space_.yaws_rad[static_cast<size_t>(b.yaw_index)];
    return a.yaw_index == b.yaw_index || std::abs(grid::WrapAngle(yaw_a - yaw_b)) <= separation_rad_;
  }

  const SearchSpace& space_;
  size_t count_;
  int separation_cells_;
  double separation_rad_;
  double min_score_;
  std::vector<Candidate> held_;
};

// Depth first, best bound first, into `leaders`.
void Branch(const MaxPooledPyramid& pyramid, const SearchSpace& space, int level, std::vector<Candidate> candidates,
            Leaders& leaders, size_t& scored) {
  std::sort(candidates.begin(), candidates.end(),
            [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
  for (const Candidate& c : candidates) {
    if (c.score <= leaders.Bound()) break;  // sorted: no later one can enter either
    if (level == 0) {
      leaders.Offer(c);
      continue;
    }
    const int half = 1 << (level - 1);
    std::vector<Candidate> children;
    for (const int dx : {0, half}) {
      for (const int dy : {0, half}) {
        if (c.x + dx > space.linear_cells || c.y + dy > space.linear_cells) continue;
        Candidate child{c.yaw_index, c.x + dx, c.y + dy, 0.0};
        child.score = ScoreAt(pyramid, level - 1, space.cells[static_cast<size_t>(c.yaw_index)], child.x, child.y);
        ++scored;
        children.push_back(child);
      }
    }
    Branch(pyramid, space, level - 1, std::move(children), leaders, scored);
  }
}

CorrelativeMatch ToMatch(const MaxPooledPyramid& pyramid, const SearchSpace& space, const grid::Pose2& centre,
                         const Candidate& c, size_t scored) {
  const double r = pyramid.resolution_m();
  return {
      {centre.x_m + c.x * r, centre.y_m + c.y * r, space.yaws_rad[static_cast<size_t>(c.yaw_index)]}, c.score, scored};
}

}  // namespace

std::optional<CorrelativeMatch> MatchInWindow(const MaxPooledPyramid& pyramid, const std::vector<BeamEnd>& ends,
                                              const grid::Pose2& mount, const grid::Pose2& centre,
                                              const CorrelativeWindow& window, double min_score) {
  std::vector<CorrelativeMatch> best =
      BestMatchesInWindow(pyramid, ends, mount, centre, window, min_score, 1, CorrelativeWindow{0.0, 0.0});
  if (best.empty()) return std::nullopt;
  return best.front();
}

std::vector<CorrelativeMatch> BestMatchesInWindow(const MaxPooledPyramid& pyramid, const std::vector<BeamEnd>& ends,
                                                  const grid::Pose2& mount, const grid::Pose2& centre,
                                                  const CorrelativeWindow& window, double min_score, size_t count,
                                                  const CorrelativeWindow& separation) {
  if (ends.empty() || count == 0) return {};
  const SearchSpace space = Discretise(pyramid, ends, mount, centre, window);
  const int top = pyramid.depth() - 1;
  const int stride = 1 << top;
  std::vector<Candidate> candidates;
  size_t scored = 0;
  for (size_t k = 0; k < space.yaws_rad.size(); ++k) {
    for (int x = -space.linear_cells; x <= space.linear_cells; x += stride) {
      for (int y = -space.linear_cells; y <= space.linear_cells; y += stride) {
        candidates.push_back({static_cast<int>(k), x, y, ScoreAt(pyramid, top, space.cells[k], x, y)});
        ++scored;
      }
    }
  }
  Leaders leaders(space, count, static_cast<int>(std::floor(separation.linear_m / pyramid.resolution_m())),
                  separation.angular_rad, min_score);
  Branch(pyramid, space, top, std::move(candidates), leaders, scored);
  std::vector<CorrelativeMatch> matches;
  for (const Candidate& c : leaders.held()) matches.push_back(ToMatch(pyramid, space, centre, c, scored));
  return matches;
}

std::optional<CorrelativeMatch> MatchInWindowExhaustively(const MaxPooledPyramid& pyramid,
                                                          const std::vector<BeamEnd>& ends, const grid::Pose2& mount,
                                                          const grid::Pose2& centre, const CorrelativeWindow& window,
                                                          double min_score) {
  if (ends.empty()) return std::nullopt;
  const SearchSpace space = Discretise(pyramid, ends, mount, centre, window);
  Candidate best{-1, 0, 0, min_score - 1e-12};
  size_t scored = 0;
  for (size_t k = 0; k < space.yaws_rad.size(); ++k) {
    for (int x = -space.linear_cells; x <= space.linear_cells; ++x) {
      for (int y = -space.linear_cells; y <= space.linear_cells; ++y) {
        const double score = ScoreAt(pyramid, 0, space.cells[k], x, y);
        ++scored;
        if (score > best.score) best = {static_cast<int>(k), x, y, score};
      }
    }
  }
  if (best.yaw_index < 0) return std::nullopt;
  return ToMatch(pyramid, space, centre, best, scored);
}

}  // namespace ddslam::tinyslam
