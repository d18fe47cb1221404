#pragma once

// Floor plans turned into planning grids: how tests, benchmarks and the simulator get an
// occupancy grid without a laser. A cell is inside a plan when its centre is (even–odd
// over all rings, so holes are outside); every cell whose interior a boundary edge
// crosses is a wall too, so that a wall thinner than a cell still blocks.

#include <cstdint>
#include <vector>

#include "sceam/geometry/polygon.hpp"
#include "sceam/grid/planning_grid.hpp"

namespace sceam {

// Free inside the plan, occupied on and outside its walls. The grid covers the plan's
// bounding box grown by margin_m, its corner on a multiple of the resolution.
PlanningGrid RasterizeFloorPlan(const MultiPolygon& plan, double resolution_m,
                                double margin_m = 0.2);

// 1 for the cells of `grid` whose centre lies inside the polygons, else 0; row-major.
std::vector<std::uint8_t> RasterizeInside(const MultiPolygon& polygons, const PlanningGrid& grid);

// Sets every cell whose centre lies outside `region` to `value` (e.g. kUnknownCell to
// hide the unexplored part of a plan).
void FillOutside(PlanningGrid& grid, const MultiPolygon& region, std::int8_t value);

}  // namespace sceam
