#include "sceam/simulation/exploration_run.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "sceam/planning/grid_search.hpp"
#include "sceam/planning/traversability_grid.hpp"

namespace sceam {
namespace {

// A goal reached where the last one was reached, without moving, would be proposed again
// and again (a frontier the robot's scans cannot clear): it is reported failed instead,
// so that the blacklist removes it.
constexpr double kSameGoalM = 0.5;

GoalRecord Unreachable(const DroppedGoal& dropped) {
  GoalRecord record;
  record.position = dropped.position;
  record.outcome = GoalOutcome::kUnreachable;
  record.reason = "dropped by the last plan: " + std::string(ToString(dropped.reason));
  return record;
}

}  // namespace

void ExplorationRunOptions::Seed(std::uint64_t seed) {
  // Distinct odd multipliers keep the streams apart for neighbouring seeds.
  lidar.seed = seed * 0x9E3779B97F4A7C15ULL + 1;
  drive.drift.seed = seed * 0xC2B2AE3D27D4EB4FULL + 2;
}

ExplorationRun::ExplorationRun(const World& world, ExplorationService& service,
                               const ExplorationRunOptions& options)
    : service_(service),
      options_(options),
      drive_(world, options.drive, options.start.value_or(world.DefaultStart())),
      lidar_(world.walls(), options.lidar),
      navigator_(options.navigator, options.drive),
      step_s_(1.0 / options.lidar.rate_hz) {
  record_.start = drive_.pose();
}

void ExplorationRun::Stop(StopReason reason, std::string message) {
  stopped_ = true;
  record_.stop = reason;
  record_.stop_message = std::move(message);
}

bool ExplorationRun::Scan() {
  const LaserScan scan = lidar_.Scan(drive_.pose(), now_s_, seq_++);
  const Pose2 odometry = drive_.ReadOdometry();
  const Result<ScanOutcome> outcome = service_.AddScan({scan, odometry});
  if (!outcome) {
    Stop(StopReason::kServiceError,
         "scan " + std::to_string(scan.seq) + " refused: " + outcome.error().ToString());
    return false;
  }
  estimate_ = outcome->pose;
  record_.samples.push_back({now_s_, drive_.pose(), odometry, estimate_});
  return true;
}

bool ExplorationRun::Advance(const DriveCommand& command) {
  drive_.Step(command, step_s_);
  now_s_ += step_s_;
  return Scan();
}

Result<Plan> ExplorationRun::RequestPlan() {
  Result<Plan> plan = service_.RequestPlan(estimate_);
  ++record_.decisions;
  last_plan_s_ = now_s_;
  if (!plan) {
    Stop(StopReason::kServiceError, "plan refused: " + plan.error().ToString());
    return plan;
  }
  record_.decision_log.push_back(
      {now_s_, plan->status, plan->candidates, static_cast<int>(plan->remaining.size()),
       static_cast<int>(plan->goals.size()), static_cast<int>(plan->dropped.size()),
       plan->search_radius_m, plan->reason});
  return plan;
}

bool ExplorationRun::Decide() {
  if (goal_decisions_ >= options_.max_decisions) {
    Stop(StopReason::kDecisionCap, std::to_string(goal_decisions_) + " decisions");
    return false;
  }
  ++goal_decisions_;
  Result<Plan> plan = RequestPlan();
  if (!plan) return false;
  if (plan->status == PlanStatus::kRobotBlocked) {
    if (++blocked_decisions_ > options_.max_blocked_decisions) {
      Stop(StopReason::kRobotBlocked, plan->reason);
      return false;
    }
    const DriveCommand turn{0.0, options_.drive.max_turn_rate_rad_s};
    for (double t = 0.0; t < options_.recovery_turn_s && !stopped_; t += step_s_) Advance(turn);
    return false;
  }
  blocked_decisions_ = 0;
  if (plan->done || plan->goals.empty()) {
    if (plan->status == PlanStatus::kNoReachableGoal && backtracks_ < options_.max_backtracks &&
        InPocket() && Backtrack(options_.backtrack_m)) {
      return false;
    }
    for (const DroppedGoal& dropped : plan->dropped) {
      if (dropped.reason == GoalDropReason::kUnreachable ||
          dropped.reason == GoalDropReason::kNoTraversableCell) {
        record_.goals.push_back(Unreachable(dropped));
        record_.goals.back().issued_s = record_.goals.back().finished_s = now_s_;
        record_.goals.back().true_pose = drive_.pose();
      }
    }
    const bool explored = plan->status == PlanStatus::kExplored;
    Stop(explored ? StopReason::kExplored : StopReason::kNoReachableGoal,
         plan->reason.empty() ? std::string(ToString(plan->status)) : plan->reason);
    return false;
  }
  SetOut(std::move(*plan));
  return true;
}

bool ExplorationRun::InPocket() {
  const Result<PlanningGrid> map = service_.Occupancy();
  if (!map) return false;
  const PathPlanningOptions& planning = options_.navigator.planning;
  const TraversabilityGrid grid(*map, planning);
  const std::optional<int> robot =
      grid.NearestTraversable(estimate_.Translation(), planning.goal_snap_radius_m);
  if (!robot) return true;
  GridSearch search(grid);
  search.Dijkstra(*robot);
  const double cell_m2 = grid.resolution() * grid.resolution();
  return static_cast<double>(search.settled_count()) * cell_m2 < options_.pocket_area_m2;
}

bool ExplorationRun::Backtrack(double way_m) {
  if (backtracks_ == 0) way_back_sample_ = record_.samples.size();
  std::vector<Point2> way_back{estimate_.Translation()};
  double length_m = 0.0;
  while (way_back_sample_ > 0 && length_m < way_m) {
    const Point2 point = record_.samples[--way_back_sample_].estimate.Translation();
    const double step_m = (point - way_back.back()).norm();
    if (step_m < 0.05) continue;
    length_m += step_m;
    way_back.push_back(point);
  }
  // Pure pursuit stops within its slow-down ramp of the end: a shorter way would not move
  // the robot.
  if (length_m < options_.navigator.follower.slow_down_m) return false;
  ++backtracks_;
  ++record_.backtracks;
  // Close behind the way back, not cutting its corners: it is the one way known to be free.
  PathFollowerOptions tight = options_.navigator.follower;
  tight.lookahead_m = 0.15;
  PathFollower follower(tight, options_.drive);
  follower.SetPath(std::move(way_back));
  // Time to turn round and to drive the way at half speed.
  const double until_s = now_s_ + 2.0 * length_m / options_.drive.max_speed_mps +
                         std::numbers::pi / options_.drive.max_turn_rate_rad_s;
  while (!stopped_ && now_s_ < until_s && follower.RemainingM() > 0.1) {
    Advance(follower.Command(estimate_));
  }
  return true;
}

void ExplorationRun::SetOut(Plan plan) {
  goal_ = plan.goals.front();
  goal_issued_s_ = now_s_;
  arrival_checks_ = 0;
  navigator_.SetGoal(goal_->position, std::move(plan.path), estimate_.Translation(), now_s_,
                     goal_->arrival_radius_m);
}

GoalRecord ExplorationRun::CurrentGoalRecord(GoalOutcome outcome, std::string reason) const {
  return {goal_->id,      goal_->position, outcome,       std::move(reason),
          goal_issued_s_, now_s_,          drive_.pose(), goal_->kind};
}

void ExplorationRun::Retarget() {
  Result<Plan> plan = RequestPlan();
  // A plan without goals mid-way (the robot in a doorway's inflation, say) changes nothing:
  // the navigator has a path to the goal it follows, and Decide has the last word on
  // arrival.
  if (!plan || plan->goals.empty()) return;
  std::vector<PlannedGoal>& goals = plan->goals;
  auto follow = std::find_if(goals.begin(), goals.end(),
                             [&](const PlannedGoal& goal) { return goal.id == goal_->id; });
  if (follow == goals.end()) {
    // A goal that moved farther than the id match radius has a new id: a viewpoint as its
    // room comes into view, a frontier's middle as the frontier shrinks.
    double nearest = options_.retarget_follow_radius_m;
    for (auto it = goals.begin(); it != goals.end(); ++it) {
      const double distance = (it->position - goal_->position).norm();
      if (it->kind == goal_->kind && distance <= nearest) {
        nearest = distance;
        follow = it;
      }
    }
  }
  if (follow != goals.end()) {
    if (follow->id == goal_->id && follow->position == goal_->position) return;
    goal_->id = follow->id;
    goal_->position = follow->position;
    navigator_.MoveGoal(goal_->position,
                        follow == goals.begin() ? std::move(plan->path) : std::vector<Point2>{});
    return;
  }
  // A viewpoint the memory counts as visited once the robot is near is still driven to,
  // so that the robot stands in its room. A frontier gives way to a room that came into
  // view (its viewpoint); to another frontier only once its own is gone, and not when
  // the robot is nearly there.
  if (goal_->kind == GoalKind::kViewpoint) return;
  const bool room_came_into_view = goals.front().kind == GoalKind::kViewpoint;
  if (!room_came_into_view &&
      (goal_->position - estimate_.Translation()).norm() < options_.seen_frontier_release_m) {
    return;
  }
  record_.goals.push_back(CurrentGoalRecord(
      GoalOutcome::kSuperseded,
      std::string(room_came_into_view ? kRoomCameIntoView : kFrontierSeenOnTheWay)));
  SetOut(std::move(*plan));
}

std::optional<Point2> ExplorationRun::ViewpointMovedOnArrival() {
  if (goal_->kind != GoalKind::kViewpoint || arrival_checks_ >= options_.max_arrival_checks) {
    return std::nullopt;
  }
  ++arrival_checks_;
  const Result<Plan> plan = RequestPlan();
  if (!plan) return std::nullopt;
  std::optional<Point2> followed;
  double nearest = options_.retarget_follow_radius_m;
  for (const Point2& viewpoint : plan->candidates) {
    const double distance = (viewpoint - goal_->position).norm();
    if (distance <= nearest) {
      nearest = distance;
      followed = viewpoint;
    }
  }
  if (!followed || nearest < options_.arrival_check_min_shift_m ||
      (*followed - estimate_.Translation()).norm() <= goal_->arrival_radius_m) {
    return std::nullopt;
  }
  return followed;
}

void ExplorationRun::Finish(GoalOutcome outcome, std::string reason) {
  const bool instant = now_s_ == goal_issued_s_;
  if (outcome == GoalOutcome::kReached && instant && last_instant_goal_ &&
      (*last_instant_goal_ - goal_->position).norm() <= kSameGoalM) {
    outcome = GoalOutcome::kFailed;
    reason = "reached again without moving: the robot's map does not change there";
  }
  if (instant && outcome == GoalOutcome::kReached) {
    last_instant_goal_ = goal_->position;
  } else if (!instant) {
    last_instant_goal_.reset();
  }
  record_.goals.push_back(CurrentGoalRecord(outcome, reason));
  if (outcome == GoalOutcome::kReached) backtracks_ = 0;
  const Result<Valid> reported = service_.ReportGoal({goal_->id, goal_->position, outcome, reason});
  goal_.reset();
  navigator_.Cancel();
  if (!reported)
    Stop(StopReason::kServiceError, "goal report refused: " + reported.error().ToString());
}

RunRecord ExplorationRun::Run() {
  if (!Scan()) return record_;
  while (!stopped_) {
    if (now_s_ >= options_.max_sim_time_s) {
      Stop(StopReason::kSimTimeCap,
           "stopped after " + std::to_string(std::lround(now_s_)) + " s of simulated time");
      break;
    }
    if (!goal_) {
      Decide();
      continue;
    }
    if (options_.retarget_period_s > 0.0 && now_s_ - last_plan_s_ >= options_.retarget_period_s) {
      Retarget();
      if (stopped_) break;
    }
    if (navigator_.WantsMap(now_s_)) {
      const Result<PlanningGrid> map = service_.Occupancy();
      if (!map) {
        Stop(StopReason::kServiceError, "map refused: " + map.error().ToString());
        break;
      }
      navigator_.UpdateMap(*map, estimate_, now_s_);
    }
    const NavigationStatus status = navigator_.Update(estimate_, now_s_);
    if (status.state == NavigationState::kReached) {
      if (const std::optional<Point2> moved = ViewpointMovedOnArrival()) {
        goal_->position = *moved;
        navigator_.MoveGoal(*moved, {});
        continue;
      }
      if (stopped_) break;
      Finish(GoalOutcome::kReached, {});
    } else if (status.state == NavigationState::kFailed) {
      Finish(GoalOutcome::kFailed, status.reason);
      // move_base's recovery: a robot that stopped moving (its body against clutter its
      // map lets the path through) backs out the way it came before it plans again.
      if (status.stuck && !stopped_ && backtracks_ < options_.max_backtracks) {
        Backtrack(options_.stuck_backout_m);
      }
    } else {
      Advance(status.command);
    }
  }
  record_.sim_time_s = now_s_;
  record_.path_length_m = drive_.distance_m();
  record_.bumps = drive_.bumps();
  record_.replans = navigator_.replans();
  return record_;
}

}  // namespace sceam
