#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sceam/geometry/polygon.hpp"
#include "sceam/gp/mesh.hpp"
#include "sceam/tsp/open_path_solver.hpp"

namespace sceam {

enum class PlanStatus {
  kGoalsAhead,       // goals[0] is the next place to go
  kExplored,         // done: nothing is left to explore
  kNoReachableGoal,  // done: what is left cannot be reached (or every goal failed)
  kRobotBlocked,     // not done: the robot is not on traversable space; recover first
};

enum class GoalDropReason {
  kOutsideRegion,      // outside the region polygon the caller set
  kBlacklisted,        // near a goal reported failed
  kNoTraversableCell,  // in an obstacle (or its inflation) with no free cell close by
  kUnreachable,        // no path from the robot
  kDuplicate,          // snapped onto the same cell as a better goal
};

// What a goal is for: a viewpoint is where to stand (and scan); a frontier is where to
// look past the known map.
enum class GoalKind { kFrontier, kViewpoint };

std::string_view ToString(PlanStatus status);
std::string_view ToString(GoalDropReason reason);
std::string_view ToString(GoalKind kind);

struct PlannedGoal {
  std::uint64_t id = 0;     // stable across plans while the goal moves less than a match radius
  Point2 position{0, 0};    // where to go: a traversable planning cell's centre
  Point2 requested{0, 0};   // the candidate as the strategy proposed it
  double score = 0.0;       // the strategy's: peak height, or minus the frontier cost
  double distance_m = 0.0;  // path length from the robot
  // How close counts as reached. A viewpoint is visited from anywhere within SCEAM's
  // memory radius, so driving to its very centre and back out costs path for nothing
  // (a 10-room house: 110 m with 0.3 m, 78 m with 1 m); a frontier must be stood on to
  // be seen past.
  double arrival_radius_m = 0.3;
  GoalKind kind = GoalKind::kFrontier;
  // Set when the goal is reachable only with the paths' squeeze_radius_m: the robot must
  // give up its safety margin to get there. Such goals come after the others.
  std::optional<double> clearance_m = std::nullopt;
};

struct DroppedGoal {
  Point2 position{0, 0};
  GoalDropReason reason = GoalDropReason::kUnreachable;
};

// One decision. Meshes are those the strategy computed (visibility for SCEAM; all three
// for iSCEAM; none for the frontier baselines). Stage timings are the caller's, through
// the StageCallback each strategy takes.
struct Plan {
  std::vector<Point2> candidates;    // everything the strategy proposed
  std::vector<Point2> remaining;     // the candidates its memory keeps (still to visit)
  std::vector<PlannedGoal> goals;    // the reachable remaining ones, in visiting order
  std::vector<DroppedGoal> dropped;  // the remaining ones that are not goals, and why
  std::vector<Point2> path;          // robot to goals[0]: A* polyline of cell centres
  double path_length_m = 0.0;
  PlanStatus status = PlanStatus::kGoalsAhead;
  bool done = false;
  std::string reason;  // for people: why done, or what went wrong
  OrderMethod order_method = OrderMethod::kTrivial;
  bool order_proven_optimal = false;
  int order_iterations = 0;
  double order_length_m = 0.0;        // robot through every goal, metres
  double search_radius_m = 0.0;       // SCEAM's memory radius in use (0 for frontiers)
  std::optional<double> clearance_m;  // the first goal's: the path's
  std::optional<Mesh> visibility_mesh;
  std::optional<Mesh> informative_mesh;
  std::optional<Mesh> combined_mesh;

  const PlannedGoal* FirstGoal() const { return goals.empty() ? nullptr : &goals.front(); }
};

}  // namespace sceam
