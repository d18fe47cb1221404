#pragma once

#include <vector>

#include "sceam/geometry/polygon.hpp"
#include "sceam/grid/planning_grid.hpp"

namespace sceam {

struct FrontierDetectionOptions {
  // explore_lite's min_frontier_size: shorter frontiers are noise between scans.
  double min_frontier_size_m = 0.5;
  CellThresholds thresholds;
  // A frontier cell must be this surely free: missed by a beam and never hit (one miss
  // gives 0.40). explore_lite takes FREE_SPACE only for the same reason: a wall's
  // face, seen at a grazing angle, is open but undecided; beside the unknown behind the
  // wall it would be a frontier no scan can ever clear.
  double free_below = 0.45;
  // When the robot's own cell is not open, the search starts at the nearest open cell
  // this close.
  double start_search_radius_m = 0.5;
};

// A frontier: an 8-connected group of frontier cells, i.e. open cells beside unknown
// space, where the map will grow when the robot looks.
struct Frontier {
  std::vector<GridCoord> cells;  // in the order the search met them
  double size_m = 0.0;           // cells × resolution, as explore_lite measures it
  Point2 centroid{0.0, 0.0};
  GridCoord closest;        // the cell nearest the robot (straight line)
  GridCoord middle;         // the cell nearest the centroid
  double distance_m = 0.0;  // from the robot to `closest`, straight line
};

}  // namespace sceam
