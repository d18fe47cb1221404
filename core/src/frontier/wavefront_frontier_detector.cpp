#include "sceam/frontier/wavefront_frontier_detector.hpp"

#include <cmath>
#include <limits>

namespace sceam {

std::optional<GridCoord> WavefrontFrontierDetector::StartCell(const PlanningGrid& grid,
                                                              const Point2& robot) const {
  const GridCoord centre = grid.CellAt(robot);
  if (options_.thresholds.IsOpen(grid.At(centre))) return centre;
  const int reach = static_cast<int>(std::ceil(options_.start_search_radius_m / grid.resolution_m));
  std::optional<GridCoord> best;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int y = centre.y - reach; y <= centre.y + reach; ++y) {
    for (int x = centre.x - reach; x <= centre.x + reach; ++x) {
      if (!options_.thresholds.IsOpen(grid.At({x, y}))) continue;
      const double distance = (grid.CellCenter({x, y}) - robot).norm();
      if (distance <= options_.start_search_radius_m && distance < best_distance) {
        best_distance = distance;
        best = GridCoord{x, y};
      }
    }
  }
  return best;
}

bool WavefrontFrontierDetector::IsFrontierCell(const PlanningGrid& grid, int x, int y) const {
  const std::int8_t value = grid.At({x, y});
  if (value < 0 || value >= options_.free_below * 100.0) return false;
  return CellThresholds::IsUnknown(grid.At({x - 1, y})) ||
         CellThresholds::IsUnknown(grid.At({x + 1, y})) ||
         CellThresholds::IsUnknown(grid.At({x, y - 1})) ||
         CellThresholds::IsUnknown(grid.At({x, y + 1}));
}

std::vector<Frontier> WavefrontFrontierDetector::Detect(const PlanningGrid& grid,
                                                        const Point2& robot) {
  const std::size_t size = grid.values.size();
  reached_.assign(size, 0);
  grouped_.assign(size, 0);
  queue_.clear();
  std::vector<Frontier> frontiers;
  const std::optional<GridCoord> start = StartCell(grid, robot);
  if (!start) return frontiers;

  // The wavefront: every open cell the robot can reach, in breadth-first order.
  const int width = grid.width;
  queue_.push_back(static_cast<int>(grid.Index(*start)));
  reached_[queue_.front()] = 1;
  for (std::size_t head = 0; head < queue_.size(); ++head) {
    const int cell = queue_[head];
    const int x = cell % width, y = cell / width;
    const GridCoord neighbours[4] = {{x + 1, y}, {x - 1, y}, {x, y + 1}, {x, y - 1}};
    for (const GridCoord& next : neighbours) {
      if (!grid.Contains(next)) continue;
      const std::size_t index = grid.Index(next);
      if (reached_[index] || !options_.thresholds.IsOpen(grid.values[index])) continue;
      reached_[index] = 1;
      queue_.push_back(static_cast<int>(index));
    }
  }
  for (int cell : queue_) {
    if (grouped_[cell] || !IsFrontierCell(grid, cell % width, cell / width)) continue;
    Frontier frontier = Grow(grid, static_cast<std::size_t>(cell), robot);
    if (frontier.size_m >= options_.min_frontier_size_m) frontiers.push_back(std::move(frontier));
  }
  return frontiers;
}

Frontier WavefrontFrontierDetector::Grow(const PlanningGrid& grid, std::size_t seed,
                                         const Point2& robot) {
  Frontier frontier;
  const int width = grid.width;
  group_queue_.assign(1, static_cast<int>(seed));
  grouped_[seed] = 1;
  Point2 sum(0.0, 0.0);
  frontier.distance_m = std::numeric_limits<double>::infinity();
  for (std::size_t head = 0; head < group_queue_.size(); ++head) {
    const int cell = group_queue_[head];
    const GridCoord here{cell % width, cell / width};
    frontier.cells.push_back(here);
    const Point2 centre = grid.CellCenter(here);
    sum += centre;
    const double distance = (centre - robot).norm();
    if (distance < frontier.distance_m) {
      frontier.distance_m = distance;
      frontier.closest = here;
    }
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const GridCoord next{here.x + dx, here.y + dy};
        if (!grid.Contains(next)) continue;
        const std::size_t index = grid.Index(next);
        if (grouped_[index] || !reached_[index] || !IsFrontierCell(grid, next.x, next.y)) continue;
        grouped_[index] = 1;
        group_queue_.push_back(static_cast<int>(index));
      }
    }
  }
  frontier.size_m = static_cast<double>(frontier.cells.size()) * grid.resolution_m;
  frontier.centroid = sum / static_cast<double>(frontier.cells.size());
  double middle_distance = std::numeric_limits<double>::infinity();
  for (const GridCoord& cell : frontier.cells) {
    const double distance = (grid.CellCenter(cell) - frontier.centroid).squaredNorm();
    if (distance < middle_distance) {
      middle_distance = distance;
      frontier.middle = cell;
    }
  }
  return frontier;
}

}  // namespace sceam
