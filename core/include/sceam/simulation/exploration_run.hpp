#pragma once

// One simulated exploration: the robot scans, every scan goes to the service, and whenever
// the robot has no goal (at the start, or after reaching or failing one) it asks the
// service for a plan and sets out for its first goal. The run stops when the strategy
// says done, or at a cap. Everything happens in simulated time, one LIDAR period per step,
// so a run is deterministic for given options and seeds, and its speed is limited only by
// the computation.

#include <cstdint>
#include <optional>
#include <string_view>

#include "sceam/simulation/differential_drive.hpp"
#include "sceam/simulation/exploration_service.hpp"
#include "sceam/simulation/navigator.hpp"
#include "sceam/simulation/run_record.hpp"
#include "sceam/simulation/simulated_lidar.hpp"
#include "sceam/simulation/world.hpp"

namespace sceam {

// Reasons a goal is superseded on the way (GoalRecord::reason), for whoever reads a run.
inline constexpr std::string_view kRoomCameIntoView = "a room came into view on the way";
inline constexpr std::string_view kFrontierSeenOnTheWay = "its frontier was seen on the way";

struct ExplorationRunOptions {
  LidarOptions lidar;
  DriveOptions drive;
  NavigatorOptions navigator;
  double max_sim_time_s = 3600.0;
  int max_decisions = 1000;  // plans asked for without a goal (those while driving not counted)
  // Decisions in a row that find the robot off traversable space, each followed by a
  // turn in place (move_base's rotate recovery), before the run gives up.
  int max_blocked_decisions = 5;
  double recovery_turn_s = 2.0;
  // A plan with nothing reachable while the robot can reach less than pocket_area_m2 of
  // its own map means that it drove into a pocket its map closed behind it (a narrow
  // passage whose wall came into view): it came in, so it can get out the way it came.
  // The robot drives back backtrack_m along its trajectory, then asks again, at most
  // max_backtracks times in a row (each further back along the way it came) without a
  // goal reached in between.
  int max_backtracks = 3;
  double backtrack_m = 2.0;
  double pocket_area_m2 = 4.0;
  // A goal failed because the robot stopped moving (its body against clutter its map lets
  // the path through): it backs out this far the way it came before it plans again.
  double stuck_backout_m = 1.0;
  // While driving, ask for a plan this often (0: only when a goal is reached or failed):
  // a viewpoint of a room seen through its door moves as the room comes into view, and
  // the robot follows it; a frontier gives way to a room that came into view. SCEAM's
  // mean viewpoint error over 27 plans: 1.58 m planning on arrival, 0.84 m every 2 s,
  // 0.69 m every 1 s, 0.63 m every 0.5 s (at twice the decisions of 1 s).
  double retarget_period_s = 1.0;
  // A goal that moved farther than the plan's id match radius is followed to the nearest
  // goal of its kind within this distance of where it was.
  double retarget_follow_radius_m = 2.0;
  // On arrival at a viewpoint goal the robot asks once more: the position it drove to came
  // from a room partly seen, and the map's viewpoint it follows (the nearest within
  // retarget_follow_radius_m, among all the map's viewpoints: the memory no longer keeps
  // it) may have moved. When it moved at least arrival_check_min_shift_m and lies beyond
  // the arrival radius, the robot drives on to it, at most max_arrival_checks times a goal
  // (0: none). SCEAM over 27 plans x 3 seeds: viewpoint goals 0.47 -> 0.30 m from the
  // complete-map viewpoints, path 68.6 -> 66.9 m.
  int max_arrival_checks = 3;
  double arrival_check_min_shift_m = 0.3;
  // A frontier goal no plan has any more (its cells were seen on the way, or it became
  // unreachable) gives way to the plan's first goal while the robot is at least this far
  // from it; nearer, the robot goes on, so that it stands in the room it is entering.
  double seen_frontier_release_m = 1.5;
  std::optional<Pose2> start;  // default: World::DefaultStart

  // Gives every stochastic component its own seed derived from one.
  void Seed(std::uint64_t seed);
};

class ExplorationRun {
 public:
  ExplorationRun(const World& world, ExplorationService& service,
                 const ExplorationRunOptions& options);

  RunRecord Run();

 private:
  bool Scan();
  void Stop(StopReason reason, std::string message);
  bool Decide();
  Result<Plan> RequestPlan();
  void Retarget();
  // On arrival at a viewpoint goal: where its viewpoint moved to, from a fresh plan, or none
  // (not a viewpoint, checked often enough, moved too little, or within the arrival radius).
  std::optional<Point2> ViewpointMovedOnArrival();
  // Sets out for the plan's first goal, along its path.
  void SetOut(Plan plan);
  GoalRecord CurrentGoalRecord(GoalOutcome outcome, std::string reason) const;
  void Finish(GoalOutcome outcome, std::string reason);
  bool Advance(const DriveCommand& command);
  // Whether the robot can reach less than pocket_area_m2 of its own map.
  bool InPocket();
  // Drives back way_m along the estimated trajectory; false when there is no way back left.
  bool Backtrack(double way_m);

  ExplorationService& service_;
  ExplorationRunOptions options_;
  DifferentialDrive drive_;
  SimulatedLidar lidar_;
  Navigator navigator_;
  double step_s_;
  double now_s_ = 0.0;
  std::uint64_t seq_ = 0;
  Pose2 estimate_;
  std::optional<PlannedGoal> goal_;
  double goal_issued_s_ = 0.0;
  int arrival_checks_ = 0;
  double last_plan_s_ = 0.0;
  int goal_decisions_ = 0;
  int blocked_decisions_ = 0;
  int backtracks_ = 0;
  // Where the next backtrack resumes along record_.samples (a backtrack never retraces
  // the previous one).
  std::size_t way_back_sample_ = 0;
  std::optional<Point2> last_instant_goal_;
  bool stopped_ = false;
  RunRecord record_;
};

}  // namespace sceam
