#include "sceam/simulation/explorable_space.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>
#include <unordered_map>

#include "sceam/planning/grid_search.hpp"
#include "sceam/planning/traversability_grid.hpp"

namespace sceam {
namespace {

// Marks the free cells of `truth` a ray crosses within `length_m` (Amanatides & Woo 1987:
// each cell once, in order).
void MarkAlong(const PlanningGrid& truth, const Point2& origin, const Point2& direction,
               double length_m, std::vector<std::uint8_t>& seen) {
  const double resolution = truth.resolution_m;
  const Point2 local = (origin - truth.origin) / resolution;
  GridCoord cell{static_cast<int>(std::floor(local.x())), static_cast<int>(std::floor(local.y()))};
  const int step_x = direction.x() >= 0.0 ? 1 : -1;
  const int step_y = direction.y() >= 0.0 ? 1 : -1;
  constexpr double kNever = std::numeric_limits<double>::infinity();
  const double delta_x = direction.x() != 0.0 ? resolution / std::abs(direction.x()) : kNever;
  const double delta_y = direction.y() != 0.0 ? resolution / std::abs(direction.y()) : kNever;
  double next_x = direction.x() != 0.0
                      ? ((cell.x + (step_x > 0 ? 1 : 0)) - local.x()) * resolution / direction.x()
                      : kNever;
  double next_y = direction.y() != 0.0
                      ? ((cell.y + (step_y > 0 ? 1 : 0)) - local.y()) * resolution / direction.y()
                      : kNever;
  double along = 0.0;
  while (along <= length_m && truth.Contains(cell)) {
    const std::size_t index = truth.Index(cell);
    if (truth.values[index] == kFreeCell) seen[index] = 1;
    if (next_x < next_y) {
      along = next_x;
      next_x += delta_x;
      cell.x += step_x;
    } else {
      along = next_y;
      next_y += delta_y;
      cell.y += step_y;
    }
  }
}

// Reachable cells, thinned in row order so that no two kept are closer than spacing_m.
std::vector<Point2> ViewOrigins(const TraversabilityGrid& grid, const GridSearch& search,
                                double spacing_m) {
  std::vector<Point2> origins;
  std::unordered_map<std::uint64_t, std::vector<Point2>> buckets;
  auto key = [&](int column, int row) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(column)) << 32) |
           static_cast<std::uint32_t>(row);
  };
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      const int index = grid.Index({x, y});
      if (!std::isfinite(search.Distance(index))) continue;
      const Point2 centre = grid.CellCenter(index);
      const int column = static_cast<int>(std::floor(centre.x() / spacing_m));
      const int row = static_cast<int>(std::floor(centre.y() / spacing_m));
      bool covered = false;
      for (int dy = -1; dy <= 1 && !covered; ++dy) {
        for (int dx = -1; dx <= 1 && !covered; ++dx) {
          const auto bucket = buckets.find(key(column + dx, row + dy));
          if (bucket == buckets.end()) continue;
          for (const Point2& origin : bucket->second) {
            if ((origin - centre).norm() < spacing_m) {
              covered = true;
              break;
            }
          }
        }
      }
      if (covered) continue;
      origins.push_back(centre);
      buckets[key(column, row)].push_back(centre);
    }
  }
  return origins;
}

}  // namespace

std::vector<std::uint8_t> ExplorableCells(const World& world, const PlanningGrid& truth,
                                          const Point2& start, const ExplorableOptions& options) {
  std::vector<std::uint8_t> seen(truth.values.size(), 0);
  // Where the robot can go when it squeezes through: its last resort is still its reach.
  const TraversabilityGrid grid(
      truth, options.paths.CanSqueeze() ? options.paths.Squeezed() : options.paths);
  GridSearch search(grid);
  const std::optional<int> start_cell =
      grid.NearestTraversable(start, options.paths.goal_snap_radius_m);
  if (!start_cell) return seen;
  search.Dijkstra(*start_cell);
  const int beams = std::max(1, options.beams);
  std::vector<Point2> directions;
  for (int beam = 0; beam < beams; ++beam) {
    const double angle = 2.0 * std::numbers::pi * beam / beams;
    directions.emplace_back(std::cos(angle), std::sin(angle));
  }
  for (const Point2& origin : ViewOrigins(grid, search, options.view_spacing_m)) {
    for (const Point2& direction : directions) {
      const double length = world.walls()
                                .CastAlong(origin, direction, options.range_max_m)
                                .value_or(options.range_max_m);
      MarkAlong(truth, origin, direction, length, seen);
    }
  }
  return seen;
}

}  // namespace sceam
