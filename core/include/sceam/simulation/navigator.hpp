#pragma once

// Goal-directed navigation like move_base: A* on the robot's own map (coarsened and
// inflated by the robot's radius, never the ground truth), a path follower, a replan
// whenever a fresh map blocks the path and at a fixed period as the map grows, and a
// verdict: reached, or failed with a reason a person can act on (no path, goal blocked,
// stuck, or not reached timeout_s after its path should have brought it there).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sceam/grid/planning_grid.hpp"
#include "sceam/planning/grid_search.hpp"
#include "sceam/planning/path_planning_options.hpp"
#include "sceam/planning/traversability_grid.hpp"
#include "sceam/simulation/path_follower.hpp"

namespace sceam {

struct NavigatorOptions {
  PathPlanningOptions planning;
  PathFollowerOptions follower;
  double goal_tolerance_m = 0.3;
  // A goal set within goal_tolerance_m of the robot must be approached this close instead:
  // the strategy chose it knowing where the robot stood (a frontier beside a door jamb
  // clears only from the frontier itself).
  double near_goal_tolerance_m = 0.1;
  // Give-up time for one goal, counted beyond the time the longest path planned to it
  // takes at full speed: a flat 60 s failed every goal farther than ~25 m, which left the
  // far wing of an office floor unexplored (ipa office_g: 80.8 % of its area).
  double timeout_s = 60.0;
  // How often a fresh map is taken and the path checked against it: each take copies and
  // inflates the map, which at 1 s costs more than the rest of the robot together.
  double map_period_s = 2.0;
  double replan_period_s = 4.0;   // replan even when not blocked: the map grew
  double stuck_timeout_s = 10.0;  // failed when it moved less than stuck_distance_m for this long
  double stuck_distance_m = 0.1;
  // Pure pursuit's lookahead on a squeezed path: with no margin left, the default cuts a
  // corner into the wall.
  double squeeze_lookahead_m = 0.15;
};

enum class NavigationState { kIdle, kActive, kReached, kFailed };

struct NavigationStatus {
  NavigationState state = NavigationState::kIdle;
  DriveCommand command;
  std::string reason;  // why it failed; empty otherwise
  bool stuck = false;  // failed because the robot stopped moving
};

class Navigator {
 public:
  Navigator(const NavigatorOptions& options, const DriveOptions& limits);

  // Starts from `robot` towards `goal`; `path` (from the planner that chose it, may be
  // empty) is followed until the first map arrives. The goal is reached within
  // `arrival_radius_m` (the plan's), or goal_tolerance_m when none is given.
  void SetGoal(const Point2& goal, std::vector<Point2> path, const Point2& robot, double now_s,
               std::optional<double> arrival_radius_m = std::nullopt);
  // The same goal, moved (the strategy's better guess on a grown map): its give-up clock and
  // arrival radius stay; an empty `path` is planned on the next map. A goal reached is
  // set out for again.
  void MoveGoal(const Point2& goal, std::vector<Point2> path);
  void Cancel() { state_ = NavigationState::kIdle; }

  // Whether a fresh map should be passed to UpdateMap now.
  bool WantsMap(double now_s) const;
  void UpdateMap(const PlanningGrid& map, const Pose2& pose, double now_s);
  // The command for this step, or the verdict.
  NavigationStatus Update(const Pose2& pose, double now_s);

  const Point2& goal() const { return goal_; }
  const std::vector<Point2>& path() const { return follower_.path(); }
  int replans() const { return replans_; }
  NavigationState state() const { return state_; }

 private:
  void Fail(std::string reason);
  // Extends the give-up time to what `path` takes at full speed, if that is longer.
  void AllowFor(const std::vector<Point2>& path);
  // A planning grid and the search over it.
  struct Planner {
    Planner(const PlanningGrid& map, const PathPlanningOptions& options);
    std::unique_ptr<TraversabilityGrid> grid;
    std::unique_ptr<GridSearch> search;
  };
  bool PathBlocked() const;
  // The path to goal_ on `planner`'s grid, or none and why.
  std::optional<std::vector<Point2>> PathOn(const Planner& planner,
                                            const PathPlanningOptions& planning, const Pose2& pose,
                                            std::string& why) const;
  // On the robot's radius, or else squeezed through with planning.squeeze_radius_m.
  void Replan(const PlanningGrid& map, const Pose2& pose);

  NavigatorOptions options_;
  PathFollower follower_;
  NavigationState state_ = NavigationState::kIdle;
  std::string reason_;
  Point2 goal_{0.0, 0.0};
  double tolerance_m_ = 0.0;
  double goal_start_s_ = 0.0;
  double travel_s_ = 0.0;  // the longest path planned to the goal, at full speed
  double max_speed_mps_ = 0.0;
  std::optional<double> last_map_s_;
  double last_plan_s_ = 0.0;
  bool planned_on_map_ = false;
  Point2 stuck_anchor_{0.0, 0.0};
  double stuck_anchor_s_ = 0.0;
  int replans_ = 0;
  std::optional<Planner> wide_;   // inflated by the robot's radius
  std::optional<Planner> tight_;  // by the squeeze radius; built when needed
  bool squeezing_ = false;        // the path follows tight_
};

}  // namespace sceam
