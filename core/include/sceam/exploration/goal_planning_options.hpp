#pragma once

#include <optional>

#include "sceam/geometry/polygon.hpp"
#include "sceam/planning/path_planning_options.hpp"
#include "sceam/tsp/open_path_solver.hpp"

namespace sceam {

// How every strategy turns its candidates into goals: where goals may lie, how they are
// reached and in what order they are visited.
struct GoalPlanningOptions {
  PathPlanningOptions paths;
  // The ant colony's `iterations` is the ordering's budget per decision.
  GoalOrderOptions order;
  // No goal within this distance of a failed one. explore_lite uses 5 cells (0.25 m at
  // 5 cm); a goal that failed usually fails again a little further on, so ours is wider.
  double blacklist_radius_m = 0.5;
  // A goal keeps the id of the last plan's goal this close.
  double id_match_radius_m = 0.5;
  // Goals only inside this region (e.g. the part of a building the user wants explored).
  std::optional<MultiPolygon> region;
};

}  // namespace sceam
