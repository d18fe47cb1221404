#pragma once

#include "sceam/grid/planning_grid.hpp"

namespace sceam {

// How goals are reached: the map is coarsened to planning cells and inflated by the
// robot's radius, and every search (A*, Dijkstra) runs on that grid.
struct PathPlanningOptions {
  // Planning cells, a whole multiple of the map's (rounded); 0.1 m keeps a 1 m door five
  // cells wide after inflation while one search over a house costs about a millisecond.
  double resolution_m = 0.1;
  double robot_radius_m = 0.25;
  CellThresholds thresholds;
  // Off: paths stay on observed cells (goals of every strategy lie there).
  bool unknown_is_traversable = false;
  // A goal inside an obstacle's inflation moves to the nearest traversable cell this close,
  // or is dropped. Also applied to the robot's own cell.
  double goal_snap_radius_m = 0.5;

  friend bool operator==(const PathPlanningOptions&, const PathPlanningOptions&) = default;
};

}  // namespace sceam
