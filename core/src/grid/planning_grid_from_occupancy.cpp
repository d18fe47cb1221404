#include "sceam/grid/planning_grid_from_occupancy.hpp"

namespace sceam {

PlanningGrid FromOccupancyGrid(const OccupancyGrid& grid) {
  PlanningGrid snapshot;
  snapshot.resolution_m = grid.resolution();
  snapshot.origin = grid.OriginM();
  snapshot.width = grid.width();
  snapshot.height = grid.height();
  snapshot.values = grid.RosValues();
  return snapshot;
}

}  // namespace sceam
