#pragma once

// What happened in one simulated exploration, as plain data: the raw material of the
// metrics and of the files a run writes.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "sceam/geometry/pose2.hpp"
#include "sceam/simulation/exploration_service.hpp"

namespace sceam {

enum class StopReason {
  kExplored,         // the strategy said done: nothing left to explore
  kNoReachableGoal,  // the strategy said done: what is left cannot be reached
  kSimTimeCap,
  kDecisionCap,
  kRobotBlocked,  // the robot stayed off traversable space through every recovery
  kServiceError,  // the service refused a call
};

std::string_view ToString(StopReason reason);

struct GoalRecord {
  std::uint64_t id = 0;
  Point2 position{0.0, 0.0};  // where the strategy sent the robot, map frame
  GoalOutcome outcome = GoalOutcome::kReached;
  std::string reason;  // why it failed or was unreachable; empty when reached
  double issued_s = 0.0;
  double finished_s = 0.0;
  Pose2 true_pose;  // the robot's true pose when it finished, world frame
  GoalKind kind = GoalKind::kFrontier;
};

// One entry per plan asked for: enough to see why a run went where it did.
struct DecisionRecord {
  double stamp_s = 0.0;
  PlanStatus status = PlanStatus::kGoalsAhead;
  std::vector<Point2> candidates;
  int remaining = 0;
  int goals = 0;
  int dropped = 0;
  double search_radius_m = 0.0;
  std::string reason;
};

// One entry per scan.
struct RunSample {
  double stamp_s = 0.0;
  Pose2 true_pose;
  Pose2 odometry;
  Pose2 estimate;  // the service's corrected pose
};

struct RunRecord {
  Pose2 start;
  std::vector<RunSample> samples;
  std::vector<GoalRecord> goals;
  std::vector<DecisionRecord> decision_log;
  int decisions = 0;
  int replans = 0;     // navigator A* replans
  int bumps = 0;       // motions a wall stopped
  int backtracks = 0;  // drives back along the trajectory when nothing was reachable
  double sim_time_s = 0.0;
  double path_length_m = 0.0;  // true distance driven
  StopReason stop = StopReason::kSimTimeCap;
  std::string stop_message;
};

}  // namespace sceam
