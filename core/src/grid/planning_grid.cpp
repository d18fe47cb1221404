#include "sceam/grid/planning_grid.hpp"

#include <cassert>

namespace sceam {

PlanningGrid MakePlanningGrid(int width, int height, double resolution_m, const Point2& origin,
                              std::int8_t value) {
  assert(width >= 0 && height >= 0 && resolution_m > 0.0);
  PlanningGrid grid;
  grid.resolution_m = resolution_m;
  grid.origin = origin;
  grid.width = width;
  grid.height = height;
  grid.values.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), value);
  return grid;
}

}  // namespace sceam
