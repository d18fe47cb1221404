#include "sceam/simulation/map_coverage.hpp"

#include <cassert>

#include "sceam/grid/grid_raster.hpp"

namespace sceam {

double MapCoverage::ExploredFraction() const {
  return true_free_cells == 0 ? 0.0 : static_cast<double>(explored_cells) / true_free_cells;
}

double MapCoverage::FalseFreePercent() const {
  return marked_free_cells == 0 ? 0.0 : 100.0 * false_free_cells / marked_free_cells;
}

double MapCoverage::ExplorableFraction() const {
  return true_free_cells == 0 ? 0.0 : static_cast<double>(explorable_cells) / true_free_cells;
}

double MapCoverage::ExploredOfExplorable() const {
  return explorable_cells == 0 ? 0.0
                               : static_cast<double>(explored_explorable_cells) / explorable_cells;
}

PlanningGrid CoverageTruth(const MultiPolygon& free_space, double resolution_m) {
  // RasterizeFloorPlan puts its corner on a multiple of the resolution, as the map's cells;
  // the one-cell margin keeps the walls on the top and right edges inside the grid.
  return RasterizeFloorPlan(free_space, resolution_m, resolution_m);
}

MapCoverage ComputeMapCoverage(const MultiPolygon& free_space, const PlanningGrid& map,
                               const CoverageOptions& options,
                               std::span<const std::uint8_t> explorable) {
  MapCoverage coverage;
  coverage.cell_area_m2 = map.resolution_m * map.resolution_m;
  const double free_below = options.free_probability * 100.0;
  auto marked_free = [&](std::int8_t value) { return value >= 0 && value < free_below; };
  const PlanningGrid truth = CoverageTruth(free_space, map.resolution_m);
  assert(explorable.empty() || explorable.size() == truth.values.size());
  const std::vector<std::uint8_t> centre_inside = RasterizeInside(free_space, truth);
  for (int y = 0; y < truth.height; ++y) {
    for (int x = 0; x < truth.width; ++x) {
      const GridCoord cell{x, y};
      if (truth.values[truth.Index(cell)] != kFreeCell) continue;
      ++coverage.true_free_cells;
      const bool explored = marked_free(map.At(map.CellAt(truth.CellCenter(cell))));
      if (explored) ++coverage.explored_cells;
      if (!explorable.empty() && explorable[truth.Index(cell)]) {
        ++coverage.explorable_cells;
        if (explored) ++coverage.explored_explorable_cells;
      }
    }
  }
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) {
      const GridCoord cell{x, y};
      if (!marked_free(map.values[map.Index(cell)])) continue;
      ++coverage.marked_free_cells;
      const GridCoord truth_cell = truth.CellAt(map.CellCenter(cell));
      if (!truth.Contains(truth_cell) || !centre_inside[truth.Index(truth_cell)]) {
        ++coverage.false_free_cells;
      }
    }
  }
  return coverage;
}

}  // namespace sceam
