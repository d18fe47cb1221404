#include "sceam/exploration/plan.hpp"

namespace sceam {

std::string_view ToString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kGoalsAhead:
      return "goals_ahead";
    case PlanStatus::kExplored:
      return "explored";
    case PlanStatus::kNoReachableGoal:
      return "no_reachable_goal";
    case PlanStatus::kRobotBlocked:
      return "robot_blocked";
  }
  return "unknown";
}

std::string_view ToString(GoalDropReason reason) {
  switch (reason) {
    case GoalDropReason::kOutsideRegion:
      return "outside_region";
    case GoalDropReason::kBlacklisted:
      return "blacklisted";
    case GoalDropReason::kNoTraversableCell:
      return "no_traversable_cell";
    case GoalDropReason::kUnreachable:
      return "unreachable";
    case GoalDropReason::kDuplicate:
      return "duplicate";
  }
  return "unknown";
}

std::string_view ToString(GoalKind kind) {
  return kind == GoalKind::kViewpoint ? "viewpoint" : "frontier";
}

}  // namespace sceam
