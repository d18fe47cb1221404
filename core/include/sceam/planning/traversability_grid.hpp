#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "sceam/grid/planning_grid.hpp"
#include "sceam/planning/path_planning_options.hpp"

namespace sceam {

// The grid the robot plans on: the map coarsened to planning cells (a planning cell is
// occupied when any map cell in it is, else open when any is, else unknown) and inflated
// by the robot's radius, as a costmap's lethal inflation is: a planning cell is blocked
// when its centre lies closer than the radius to an occupied map cell (to the cell's
// square, so the clearance is the map's, whatever the planning resolution). It covers
// only the box of the map's known cells unless unknown space is traversable.
//
// Cells are addressed by a flat index over the grid padded by one blocked cell on every
// side, so that searches visit neighbours without bounds checks. Index conventions:
// local coordinates as PlanningGrid's, (0, 0) lower-left.
class TraversabilityGrid {
 public:
  TraversabilityGrid(const PlanningGrid& map, const PathPlanningOptions& options);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_m_; }
  const Point2& origin() const { return origin_; }

  int Index(const GridCoord& cell) const { return (cell.y + 1) * stride_ + cell.x + 1; }
  GridCoord Coord(int index) const { return {index % stride_ - 1, index / stride_ - 1}; }
  bool Contains(const GridCoord& cell) const {
    return cell.x >= 0 && cell.y >= 0 && cell.x < width_ && cell.y < height_;
  }
  GridCoord CellAt(const Point2& point) const;
  Point2 CellCenter(const GridCoord& cell) const;
  Point2 CellCenter(int index) const { return CellCenter(Coord(index)); }

  bool IsTraversable(int index) const { return traversable_[index] != 0; }
  bool IsTraversable(const GridCoord& cell) const {
    return Contains(cell) && IsTraversable(Index(cell));
  }
  // Occupied before inflation (walls, not their safety margin).
  bool IsOccupied(const GridCoord& cell) const;
  bool IsOccupied(int index) const { return occupied_[index] != 0; }

  // The traversable cell nearest to `point` (by centre distance, ties in row order) no
  // farther than radius_m, or none.
  std::optional<int> NearestTraversable(const Point2& point, double radius_m) const;

  std::size_t padded_size() const { return traversable_.size(); }
  // Index offsets of the 8 neighbours: the 4 straight ones first, then the diagonals.
  const std::array<int, 8>& neighbour_offsets() const { return neighbour_offsets_; }

 private:
  // The map cells the planning grid covers, and how they map onto planning cells.
  struct MapWindow {
    GridCoord first;  // the map cell at the lower-left corner of planning cell (0, 0)
    int max_x = -1;   // the last map column and row covered (inclusive)
    int max_y = -1;
    int factor = 1;  // map cells per planning cell, along each axis
    GridCoord PlanningCell(int x, int y) const {
      return {(x - first.x) / factor, (y - first.y) / factor};
    }
  };
  static MapWindow Window(const PlanningGrid& map, int factor, bool unknown_is_traversable);
  void Classify(const PlanningGrid& map, const MapWindow& window,
                const PathPlanningOptions& options);
  void Inflate(const PlanningGrid& map, const MapWindow& window,
               const PathPlanningOptions& options);

  int width_ = 0;
  int height_ = 0;
  int stride_ = 2;
  double resolution_m_ = 0.1;
  Point2 origin_{0.0, 0.0};
  std::vector<std::uint8_t> traversable_;  // padded
  std::vector<std::uint8_t> occupied_;     // padded, before inflation
  std::array<int, 8> neighbour_offsets_{};
};

}  // namespace sceam
