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
  // Goals and paths no search reaches at robot_radius_m are searched again with this
  // clearance (move_base's last recovery, which gives up the safety margin, not the body):
  // speckled clutter and range noise on the robot's own map close passages the robot fits
  // through. 0 (or not below robot_radius_m): off, the default, as the robot's margin is
  // its owner's to give up. At the simulator's 0.2 m body it gains 20-30 area points on
  // two cluttered SLAM maps for 2-4 times their path, and 3 points summed over 19 other
  // plans for 8 % more path (sim/SIMULATOR.md).
  double squeeze_radius_m = 0.0;

  bool CanSqueeze() const { return squeeze_radius_m > 0.0 && squeeze_radius_m < robot_radius_m; }
  // These options with robot_radius_m = squeeze_radius_m.
  PathPlanningOptions Squeezed() const {
    PathPlanningOptions squeezed = *this;
    squeezed.robot_radius_m = squeeze_radius_m;
    return squeezed;
  }

  friend bool operator==(const PathPlanningOptions&, const PathPlanningOptions&) = default;
};

}  // namespace sceam
