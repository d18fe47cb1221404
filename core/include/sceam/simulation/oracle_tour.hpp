#pragma once

// The yardstick of a run's path: the shortest open tour from the start through every
// complete-map viewpoint, over path lengths on the true plan (rasterised, inflated by the
// robot's radius, as the robot plans), ordered exactly up to the solver's exact limit
// and by the ant colony beyond. An explorer that knew the plan could do no better than
// visit these places in this order; oracle ratio = path length / this.

#include <optional>
#include <vector>

#include "sceam/geometry/polygon.hpp"
#include "sceam/planning/path_planning_options.hpp"
#include "sceam/tsp/open_path_solver.hpp"

namespace sceam {

struct OracleTourOptions {
  PathPlanningOptions paths;
  GoalOrderOptions order;
  double raster_resolution_m = 0.05;
  // The start counts as a goal the robot stood at (RunMetrics' rooms do the same), so a
  // viewpoint within a goal's arrival radius of it is visited before the tour begins:
  // otherwise a plan whose one viewpoint is the start has a tour of centimetres and an
  // oracle ratio over a hundred (RRCE home 2: 110).
  double visited_at_start_m = 1.0;
};

struct OracleTour {
  double length_m = 0.0;
  std::vector<Point2> order;  // the reachable viewpoints in visiting order
  int unreachable = 0;        // viewpoints with no path from the start
  int visited_at_start = 0;   // viewpoints closer to the start than visited_at_start_m
};

// None when the start itself is not on traversable space.
std::optional<OracleTour> ComputeOracleTour(const MultiPolygon& free_space, const Point2& start,
                                            const std::vector<Point2>& viewpoints,
                                            const OracleTourOptions& options = {});

}  // namespace sceam
