#pragma once

#include <optional>
#include <span>

#include "sceam/exploration/goal_planning_options.hpp"
#include "sceam/exploration/plan.hpp"
#include "sceam/exploration/strategy_state.hpp"
#include "sceam/exploration/viewpoint_detector.hpp"
#include "sceam/geometry/pose2.hpp"
#include "sceam/grid/planning_grid.hpp"

namespace sceam {

struct GoalCandidate {
  Point2 position{0, 0};
  double score = 0.0;  // kept on the goal; ties in the cost order go to the higher score
  double gain = 0.0;   // for kLowestCost: what visiting it is worth (frontier size, metres)
  double arrival_radius_m = 0.3;  // copied to the PlannedGoal
  GoalKind kind = GoalKind::kFrontier;
  // Where to go instead when `position` is not reachable (a frontier's middle, seen
  // through a doorway edge-on, can lie in a streak of free cells no robot fits in).
  std::optional<Point2> fallback = std::nullopt;
};

// kShortestOpenPath visits every goal in the order of the shortest open path from the
// robot over path lengths (SCEAM). kLowestCost sorts goals by
// distance_weight · path length − gain_weight · gain (explore_lite's frontier cost).
struct GoalOrdering {
  enum class Kind { kShortestOpenPath, kLowestCost };
  Kind kind = Kind::kShortestOpenPath;
  double distance_weight = 1.0;
  double gain_weight = 0.0;
};

// The half of a decision every strategy shares: candidates outside the region or near a
// failed goal are dropped, the others are moved onto the nearest traversable planning
// cell (or dropped), their path lengths from the robot found by one Dijkstra
// (unreachable ones dropped), then ordered, given stable ids, and the path to the first
// one planned with A*. With paths.squeeze_radius_m on, candidates unreachable at the
// robot's radius are searched again at the squeeze's: those it reaches follow the others
// (by path length, clearance_m set), or are the plan when no other is. Fills plan.goals,
// dropped, path, the order fields and the status (kNoReachableGoal when no candidate
// survives, kRobotBlocked when the robot is not on traversable space). Stages: "planning_grid",
// "reachability", "geodesics" (open-path ordering only), "order", "path".
void SequenceGoals(std::span<const GoalCandidate> candidates, const GoalOrdering& ordering,
                   const PlanningGrid& grid, const Pose2& robot, const GoalPlanningOptions& options,
                   StrategyState& state, Plan& plan, const StageCallback& on_stage_done = nullptr);

}  // namespace sceam
