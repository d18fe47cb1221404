#pragma once

// A plain snapshot of an occupancy grid for the decision layer, so that planning does not
// depend on how the live map is stored. Values follow nav_msgs/OccupancyGrid: -1 unknown,
// else round(100 p). Conventions: square cells of resolution_m; cell (x, y) covers
// [origin.x + x res, origin.x + (x + 1) res) x [origin.y + y res, origin.y + (y + 1) res);
// (0, 0) is the lower-left cell and values are row-major from it, rows going up (+y).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sceam/geometry/polygon.hpp"

namespace sceam {

inline constexpr std::int8_t kUnknownCell = -1;
inline constexpr std::int8_t kFreeCell = 0;
inline constexpr std::int8_t kOccupiedCell = 100;

// A cell of a grid in its own local indices (column x, row y from the lower-left).
struct GridCoord {
  int x = 0;
  int y = 0;
  friend bool operator==(const GridCoord&, const GridCoord&) = default;
};

struct PlanningGrid {
  double resolution_m = 0.05;
  Point2 origin{0.0, 0.0};  // map-frame corner of the lower-left cell
  int width = 0;
  int height = 0;
  std::vector<std::int8_t> values;  // width * height, row-major from the lower-left

  std::size_t Index(const GridCoord& cell) const {
    return static_cast<std::size_t>(cell.y) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(cell.x);
  }
  bool Contains(const GridCoord& cell) const {
    return cell.x >= 0 && cell.y >= 0 && cell.x < width && cell.y < height;
  }
  // The cell holding a map-frame point (possibly outside the grid).
  GridCoord CellAt(const Point2& point) const {
    return {static_cast<int>(std::floor((point.x() - origin.x()) / resolution_m)),
            static_cast<int>(std::floor((point.y() - origin.y()) / resolution_m))};
  }
  Point2 CellCenter(const GridCoord& cell) const {
    return {origin.x() + (cell.x + 0.5) * resolution_m, origin.y() + (cell.y + 0.5) * resolution_m};
  }
  // kUnknownCell outside the grid.
  std::int8_t At(const GridCoord& cell) const {
    return Contains(cell) ? values[Index(cell)] : kUnknownCell;
  }
  BoundingBox Extent() const {
    return {origin, origin + Point2(width * resolution_m, height * resolution_m)};
  }
};

// How the decision layer reads a cell: unknown, open (observed and below the occupied
// threshold, i.e. a robot may stand there) or occupied. map_server's occupied threshold
// (0.65) is the default; cells between its free threshold and 0.65 count as open, since a
// log-odds grid needs several misses to call a cell free and planning must not wait for it.
struct CellThresholds {
  double occupied = 0.65;

  bool IsOccupied(std::int8_t value) const { return value >= 0 && value >= occupied * 100.0; }
  bool IsOpen(std::int8_t value) const { return value >= 0 && value < occupied * 100.0; }
  static bool IsUnknown(std::int8_t value) { return value < 0; }

  friend bool operator==(const CellThresholds&, const CellThresholds&) = default;
};

// A grid of `width` x `height` cells, all `value`, with the given corner.
PlanningGrid MakePlanningGrid(int width, int height, double resolution_m, const Point2& origin,
                              std::int8_t value);

}  // namespace sceam
