#pragma once

// The part of a world a run could have mapped at best: the truly free cells a LIDAR sees
// from somewhere a robot of the planning radius can drive to from the start, on the true
// plan. A floor plan drawn from a SLAM image can hold free space behind passages narrower
// than the robot, or reached only by one-pixel ray streaks; this ceiling tells those cells
// apart from the ones a strategy left unexplored (map_05_03_2019_4: 89.7 % explorable,
// every strategy stopped at 83-84 %; every polygon plan of the bench: 100 %).

#include <cstdint>
#include <vector>

#include "sceam/grid/planning_grid.hpp"
#include "sceam/planning/path_planning_options.hpp"
#include "sceam/simulation/world.hpp"

namespace sceam {

struct ExplorableOptions {
  PathPlanningOptions paths;  // as the robot plans: its radius, planning cells, snap
  double range_max_m = 18.0;  // the LIDAR's
  int beams = 720;
  // Views are taken from reachable planning cells no two closer than this, so that every
  // reachable cell lies within it of one. Views from everywhere in between can only see
  // more: views from every planning cell saw 0.15-0.35 % more of the free space on SLAM
  // maps (map_05_03_2019_4, RRCE home 2, lab_e), none on generated houses, at 4x the cost.
  double view_spacing_m = 0.25;

  friend bool operator==(const ExplorableOptions&, const ExplorableOptions&) = default;
};

// A flag per cell of `truth` (CoverageTruth of the world's free space), row-major: 1 for
// the truly free cells a view reaches. All zero when the start is not traversable.
std::vector<std::uint8_t> ExplorableCells(const World& world, const PlanningGrid& truth,
                                          const Point2& start,
                                          const ExplorableOptions& options = {});

}  // namespace sceam
