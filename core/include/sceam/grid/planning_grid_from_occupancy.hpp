#pragma once

#include "sceam/grid/occupancy_grid.hpp"
#include "sceam/grid/planning_grid.hpp"

namespace sceam {

// The decision layer's snapshot of the live map: its nav_msgs values and geometry. The
// only place where planning meets OccupancyGrid, so the two can change independently.
PlanningGrid FromOccupancyGrid(const OccupancyGrid& grid);

}  // namespace sceam
