#pragma once

// How much of the true free space the robot's map got right, compared in the world frame
// (the map frame is the world frame at the first scan, so drift that survives correction
// costs coverage). The truth is rasterised at the map's resolution on the same global
// lattice. A cell is truly free when it lies wholly in the plan's free space (no wall
// passes through it: RasterizeFloorPlan's rule), and truly occupied when its centre lies
// outside the free space; the cells a wall passes through with their centre inside are
// neither required nor held against the map.

#include <cstddef>
#include <cstdint>
#include <span>

#include "sceam/geometry/polygon.hpp"
#include "sceam/grid/planning_grid.hpp"

namespace sceam {

struct CoverageOptions {
  // A map cell counts as free below this probability: map_server's free threshold, the
  // value an exported map shows as white.
  double free_probability = 0.196;
};

struct MapCoverage {
  std::size_t true_free_cells = 0;
  std::size_t explored_cells = 0;     // truly free and marked free
  std::size_t marked_free_cells = 0;  // every cell the map marks free
  std::size_t false_free_cells = 0;   // marked free, centre in a wall or outside
  // With an explorable mask (ExplorableCells), else 0.
  std::size_t explorable_cells = 0;
  std::size_t explored_explorable_cells = 0;
  double cell_area_m2 = 0.0;

  double ExploredFraction() const;
  double FalseFreePercent() const;
  double ExplorableFraction() const;    // explorable of the true free cells
  double ExploredOfExplorable() const;  // explored of the explorable cells
};

// The truth the map is compared with, at `resolution_m` on the map's lattice.
PlanningGrid CoverageTruth(const MultiPolygon& free_space, double resolution_m);

// `explorable`: empty, or a flag per cell of CoverageTruth(free_space, map.resolution_m).
MapCoverage ComputeMapCoverage(const MultiPolygon& free_space, const PlanningGrid& map,
                               const CoverageOptions& options = {},
                               std::span<const std::uint8_t> explorable = {});

}  // namespace sceam
