#include "sceam/planning/traversability_grid.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace sceam {
namespace {

enum CellState : std::uint8_t { kUnknown = 0, kOpen = 1, kOccupied = 2 };

}  // namespace

TraversabilityGrid::MapWindow TraversabilityGrid::Window(const PlanningGrid& map, int factor,
                                                         bool unknown_is_traversable) {
  if (unknown_is_traversable) return {{0, 0}, map.width - 1, map.height - 1, factor};
  // The map cells that are not unknown, boxed: nothing outside can be traversed, so the
  // planning grid of a growing map need not cover its empty margin.
  GridCoord min{map.width, map.height};
  GridCoord max{-1, -1};
  for (int y = 0; y < map.height; ++y) {
    const std::int8_t* row = map.values.data() + static_cast<std::size_t>(y) * map.width;
    int first = 0;
    while (first < map.width && row[first] < 0) ++first;
    if (first == map.width) continue;
    int last = map.width - 1;
    while (row[last] < 0) --last;
    min = {std::min(min.x, first), std::min(min.y, y)};
    max = {std::max(max.x, last), y};
  }
  if (max.x < 0) return {{0, 0}, -1, -1, factor};
  // Aligned to whole planning cells of the uncropped grid, so that cells do not shift
  // between decisions while the map grows.
  return {{min.x / factor * factor, min.y / factor * factor}, max.x, max.y, factor};
}

TraversabilityGrid::TraversabilityGrid(const PlanningGrid& map,
                                       const PathPlanningOptions& options) {
  assert(map.resolution_m > 0.0 && options.resolution_m > 0.0);
  const int factor =
      std::max(1, static_cast<int>(std::lround(options.resolution_m / map.resolution_m)));
  const MapWindow window = Window(map, factor, options.unknown_is_traversable);
  resolution_m_ = factor * map.resolution_m;
  origin_ = map.origin + Point2(window.first.x, window.first.y) * map.resolution_m;
  width_ = window.max_x < window.first.x ? 0 : (window.max_x - window.first.x) / factor + 1;
  height_ = window.max_y < window.first.y ? 0 : (window.max_y - window.first.y) / factor + 1;
  stride_ = width_ + 2;
  neighbour_offsets_ = {1,           -1,          stride_,      -stride_,
                        stride_ + 1, stride_ - 1, -stride_ + 1, -stride_ - 1};
  Classify(map, window, options);
  Inflate(map, window, options);
}

void TraversabilityGrid::Classify(const PlanningGrid& map, const MapWindow& window,
                                  const PathPlanningOptions& options) {
  const std::size_t size =
      static_cast<std::size_t>(stride_) * static_cast<std::size_t>(height_ + 2);
  std::vector<std::uint8_t> state(size, kUnknown);
  for (int y = window.first.y; y <= window.max_y; ++y) {
    const std::int8_t* row = map.values.data() + static_cast<std::size_t>(y) * map.width;
    for (int x = window.first.x; x <= window.max_x; ++x) {
      std::uint8_t& cell = state[Index(window.PlanningCell(x, y))];
      if (options.thresholds.IsOccupied(row[x])) {
        cell = kOccupied;
      } else if (cell == kUnknown && options.thresholds.IsOpen(row[x])) {
        cell = kOpen;
      }
    }
  }
  occupied_.assign(size, 0);
  traversable_.assign(size, 0);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      const int i = Index({x, y});
      occupied_[i] = state[i] == kOccupied;
      traversable_[i] =
          state[i] == kOpen || (state[i] == kUnknown && options.unknown_is_traversable);
    }
  }
}

void TraversabilityGrid::Inflate(const PlanningGrid& map, const MapWindow& window,
                                 const PathPlanningOptions& options) {
  // Measured on the map's cells so that the clearance does not depend on the planning
  // resolution. Only occupied cells that border a non-occupied one are stamped: interior
  // wall cells add nothing their border does not.
  const double radius = options.robot_radius_m;
  if (radius <= 0.0) return;
  const double half = 0.5 * map.resolution_m;
  const int reach = static_cast<int>(std::ceil((radius + half) / resolution_m_)) + 1;
  auto occupied_at = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < map.width && y < map.height &&
           options.thresholds.IsOccupied(map.values[static_cast<std::size_t>(y) * map.width + x]);
  };
  for (int y = window.first.y; y <= window.max_y; ++y) {
    for (int x = window.first.x; x <= window.max_x; ++x) {
      if (!occupied_at(x, y)) continue;
      const bool border =
          !(occupied_at(x - 1, y) && occupied_at(x + 1, y) && occupied_at(x, y - 1) &&
            occupied_at(x, y + 1) && occupied_at(x - 1, y - 1) && occupied_at(x + 1, y - 1) &&
            occupied_at(x - 1, y + 1) && occupied_at(x + 1, y + 1));
      if (!border) continue;
      const Point2 centre = map.CellCenter({x, y});
      const GridCoord home = window.PlanningCell(x, y);
      for (int cy = home.y - reach; cy <= home.y + reach; ++cy) {
        for (int cx = home.x - reach; cx <= home.x + reach; ++cx) {
          const GridCoord cell{cx, cy};
          if (!Contains(cell)) continue;
          // From the planning cell's centre to the map cell's square.
          const Point2 gap = ((CellCenter(cell) - centre).cwiseAbs().array() - half).cwiseMax(0.0);
          if (gap.squaredNorm() < radius * radius - 1e-12) traversable_[Index(cell)] = 0;
        }
      }
    }
  }
}

GridCoord TraversabilityGrid::CellAt(const Point2& point) const {
  return {static_cast<int>(std::floor((point.x() - origin_.x()) / resolution_m_)),
          static_cast<int>(std::floor((point.y() - origin_.y()) / resolution_m_))};
}

Point2 TraversabilityGrid::CellCenter(const GridCoord& cell) const {
  return {origin_.x() + (cell.x + 0.5) * resolution_m_,
          origin_.y() + (cell.y + 0.5) * resolution_m_};
}

bool TraversabilityGrid::IsOccupied(const GridCoord& cell) const {
  return Contains(cell) && occupied_[Index(cell)] != 0;
}

std::optional<int> TraversabilityGrid::NearestTraversable(const Point2& point,
                                                          double radius_m) const {
  const GridCoord centre = CellAt(point);
  if (IsTraversable(centre)) return Index(centre);
  const int reach = static_cast<int>(std::ceil(radius_m / resolution_m_)) + 1;
  std::optional<int> best;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int y = centre.y - reach; y <= centre.y + reach; ++y) {
    for (int x = centre.x - reach; x <= centre.x + reach; ++x) {
      if (!IsTraversable(GridCoord{x, y})) continue;
      const double distance = (CellCenter(GridCoord{x, y}) - point).norm();
      if (distance <= radius_m && distance < best_distance) {
        best_distance = distance;
        best = Index({x, y});
      }
    }
  }
  return best;
}

}  // namespace sceam
