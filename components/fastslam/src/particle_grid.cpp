// The per-particle occupancy grid (see particle_grid.hpp).
#include "fastslam/particle_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "grid/ray_trace.hpp"

namespace ddslam::fastslam {

LaserRays RaysOf(const grid::LaserScan& scan) {
  LaserRays rays;
  rays.mount = scan.mount;
  for (const grid::BeamEnd& end : grid::UsableReturns(scan)) rays.hits_m.push_back(end.point);
  return rays;
}

ParticleGrid::ParticleGrid(const GridConfig& config) {
  config.Validate();
  auto layout = std::make_shared<Layout>();
  layout->config = config;
  layout->cells = static_cast<int>(std::ceil(config.size_m / config.resolution_m));
  layout->tiles_per_side = (layout->cells + kTileCells - 1) / kTileCells;
  const double half = layout->cells * config.resolution_m / 2;
  layout->origin_m = {-half, -half};
  layout_ = std::move(layout);
  table_ = std::make_shared<TileTable>(static_cast<size_t>(layout_->tiles_per_side * layout_->tiles_per_side));
}

int ParticleGrid::width_cells() const { return layout_ ? layout_->cells : 0; }
double ParticleGrid::resolution_m() const { return layout_ ? layout_->config.resolution_m : 0.0; }
grid::Point2 ParticleGrid::origin_m() const { return layout_ ? layout_->origin_m : grid::Point2{}; }

ParticleGrid::CellState* ParticleGrid::Writable(int cx, int cy) {
  if (cx < 0 || cy < 0 || cx >= layout_->cells || cy >= layout_->cells) return nullptr;
  if (table_.use_count() > 1) table_ = std::make_shared<TileTable>(*table_);  // the table, then the tile
  auto& tile = (*table_)[static_cast<size_t>((cy / kTileCells) * layout_->tiles_per_side + cx / kTileCells)];
  if (!tile) {
    tile = std::make_shared<Tile>();
  } else if (tile.use_count() > 1) {
    tile = std::make_shared<Tile>(*tile);
  }
  return &(*tile)[static_cast<size_t>((cy % kTileCells) * kTileCells + cx % kTileCells)];
}

// Occupied evidence decays as l * 2^(-dt / half_life) (only l > 0: free space does not fade).
static double Decayed(const ParticleGrid::CellState& cell, double now_s, double half_life_s) {
  const double l = cell.log_odds_steps * ParticleGrid::kLogOddsStep;
  if (l <= 0 || half_life_s <= 0) return l;
  return l * std::exp2(-std::max(0.0, now_s - cell.updated_s) / half_life_s);
}

void ParticleGrid::Observe(CellState& cell, float change, double now_s) const {
  const GridConfig& c = layout_->config;
  double l = Decayed(cell, now_s, c.occupied_half_life_s) + change;  // log-odds update, l += l_hit or l_miss
  l = std::clamp(l, -c.log_odds_limit, c.log_odds_limit);
  auto steps = static_cast<int16_t>(std::lround(l / kLogOddsStep));
  if (steps == 0) steps = change > 0 ? 1 : -1;  // observed cells never read as unknown
  cell.log_odds_steps = steps;
  cell.updated_s = static_cast<float>(now_s);
  cell.behind_hits = 0;
}

void ParticleGrid::Integrate(const grid::Pose2& robot_pose, const LaserRays& rays, double now_s) {
  if (!layout_ || rays.hits_m.empty()) return;
  const GridConfig& c = layout_->config;
  const grid::Pose2 laser = grid::Compose(robot_pose, rays.mount);
  const auto cell_of = [&](const grid::Point2& p) {
    return grid::Cell{static_cast<int>(std::floor((p.x_m - layout_->origin_m.x_m) / c.resolution_m)),
                      static_cast<int>(std::floor((p.y_m - layout_->origin_m.y_m) / c.resolution_m))};
  };
  const grid::Cell from = cell_of({laser.x_m, laser.y_m});
  const size_t n = rays.hits_m.size(), used = std::min(n, static_cast<size_t>(c.beams));
  for (size_t k = 0; k < used; ++k) {
    const grid::Point2& local = rays.hits_m[k * n / used];
    const double range = std::hypot(local.x_m, local.y_m);
    if (!(range > 0) || !std::isfinite(range)) continue;
    const grid::Point2 hit = grid::Transform(laser, local);
    const grid::Cell to = cell_of(hit);
    grid::TraceLine(from, to, [&](grid::Cell cell) {
      if (CellState* s = Writable(cell.x, cell.y)) {
        const bool is_hit = cell.x == to.x && cell.y == to.y;
        Observe(*s, static_cast<float>(is_hit ? c.log_odds_hit : c.log_odds_miss), now_s);
      }
    });
    if (c.behind_hit_depth_m <= 0) continue;
    const double scale = (range + c.behind_hit_depth_m) / range;
    const grid::Cell beyond = cell_of(grid::Transform(laser, {local.x_m * scale, local.y_m * scale}));
    grid::TraceLine(to, beyond, [&](grid::Cell cell) {
      if (cell.x == to.x && cell.y == to.y) return;
      if (LogOdds(cell.x, cell.y, now_s) == 0) return;  // unknown: nothing to forget
      CellState* s = Writable(cell.x, cell.y);
      if (s == nullptr) return;
      if (++s->behind_hits >= c.behind_hit_reset_count) *s = CellState{};  // back to unknown
    });
  }
}

double ParticleGrid::LogOdds(int cx, int cy, double now_s) const {
  if (!layout_ || cx < 0 || cy < 0 || cx >= layout_->cells || cy >= layout_->cells) return 0;
  const auto& tile = (*table_)[static_cast<size_t>((cy / kTileCells) * layout_->tiles_per_side + cx / kTileCells)];
  if (!tile) return 0;
  return Decayed((*tile)[static_cast<size_t>((cy % kTileCells) * kTileCells + cx % kTileCells)], now_s,
                 layout_->config.occupied_half_life_s);
}

std::vector<int8_t> ParticleGrid::ToOccupancy(double now_s) const {
  const int w = width_cells();
  std::vector<int8_t> out(static_cast<size_t>(w) * static_cast<size_t>(w), -1);
  for (int y = 0; y < w; ++y) {
    for (int x = 0; x < w; ++x) {
      const double l = LogOdds(x, y, now_s);
      if (l == 0) continue;
      // p = 1 - 1 / (1 + e^l), the probability of the log odds l.
      out[static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)] =
          static_cast<int8_t>(std::lround(100.0 * (1.0 - 1.0 / (1.0 + std::exp(l)))));
    }
  }
  return out;
}

size_t ParticleGrid::tiles() const {
  if (!table_) return 0;
  return static_cast<size_t>(std::count_if(table_->begin(), table_->end(), [](const auto& t) { return t != nullptr; }));
}

size_t ParticleGrid::unshared_tiles() const {
  if (!table_ || table_.use_count() > 1) return 0;  // a shared table shares every tile
  return static_cast<size_t>(
      std::count_if(table_->begin(), table_->end(), [](const auto& t) { return t != nullptr && t.use_count() == 1; }));
}

}  // namespace ddslam::fastslam

namespace ddslam::fastslam {

std::vector<std::pair<uint32_t, ParticleGrid::Tile>> ParticleGrid::StoredTiles() const {
  std::vector<std::pair<uint32_t, Tile>> tiles;
  if (!table_) return tiles;
  for (size_t i = 0; i < table_->size(); ++i) {
    if ((*table_)[i]) tiles.emplace_back(static_cast<uint32_t>(i), *(*table_)[i]);
  }
  return tiles;
}

void ParticleGrid::RestoreTiles(const std::vector<std::pair<uint32_t, Tile>>& tiles) {
  if (!layout_) throw std::invalid_argument("the grid is disabled");
  auto table = std::make_shared<TileTable>(table_->size());
  for (const auto& [index, tile] : tiles) {
    if (index >= table->size()) {
      throw std::invalid_argument("tile " + std::to_string(index) + " outside a table of " +
                                  std::to_string(table->size()));
    }
    (*table)[index] = std::make_shared<Tile>(tile);
  }
  table_ = std::move(table);
}

}  // namespace ddslam::fastslam
