#include "sceam/simulation/run_record.hpp"

namespace sceam {

std::string_view ToString(StopReason reason) {
  switch (reason) {
    case StopReason::kExplored:
      return "explored";
    case StopReason::kNoReachableGoal:
      return "no_reachable_goal";
    case StopReason::kSimTimeCap:
      return "sim_time_cap";
    case StopReason::kDecisionCap:
      return "decision_cap";
    case StopReason::kRobotBlocked:
      return "robot_blocked";
    case StopReason::kServiceError:
      return "service_error";
  }
  return "unknown";
}

std::string_view ToString(GoalOutcome outcome) {
  switch (outcome) {
    case GoalOutcome::kReached:
      return "reached";
    case GoalOutcome::kFailed:
      return "failed";
    case GoalOutcome::kUnreachable:
      return "unreachable";
    case GoalOutcome::kSuperseded:
      return "superseded";
  }
  return "unknown";
}

}  // namespace sceam
