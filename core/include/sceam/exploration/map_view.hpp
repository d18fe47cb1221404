#pragma once

#include <span>

#include "sceam/geometry/polygon.hpp"
#include "sceam/grid/planning_grid.hpp"

namespace sceam {

// What a strategy decides on: the session's maps at one revision, borrowed for the
// length of one decision.
struct MapView {
  const MultiPolygon& polygons;              // the polygon map (free space, holes kept)
  const PlanningGrid& grid;                  // the occupancy grid's snapshot
  std::span<const Point2> trajectory_nodes;  // every tau metres along the path so far
};

}  // namespace sceam
