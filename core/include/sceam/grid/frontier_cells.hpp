#pragma once

#include <vector>

#include "sceam/grid/occupancy_grid.hpp"

namespace sceam {

// Frontier cells (Yamauchi 1997): free cells (p below the grid's free threshold) with an
// unknown 4-neighbour; cells beyond the grid's edge count as unknown. Row-major order.
std::vector<CellIndex> FrontierCells(const OccupancyGrid& grid);

}  // namespace sceam
