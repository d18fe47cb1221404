#include "sceam/simulation/navigator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include "sceam/planning/geodesic_distances.hpp"

namespace sceam {
namespace {

std::string ShortNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

}  // namespace

Navigator::Navigator(const NavigatorOptions& options, const DriveOptions& limits)
    : options_(options),
      follower_(options.follower, limits),
      max_speed_mps_(limits.max_speed_mps) {}

void Navigator::AllowFor(const std::vector<Point2>& path) {
  double length_m = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length_m += (path[i] - path[i - 1]).norm();
  if (max_speed_mps_ > 0.0) travel_s_ = std::max(travel_s_, length_m / max_speed_mps_);
}

void Navigator::SetGoal(const Point2& goal, std::vector<Point2> path, const Point2& robot,
                        double now_s, std::optional<double> arrival_radius_m) {
  state_ = NavigationState::kActive;
  reason_.clear();
  goal_ = goal;
  const double tolerance = arrival_radius_m.value_or(options_.goal_tolerance_m);
  tolerance_m_ = (robot - goal).norm() <= tolerance
                     ? std::min(tolerance, options_.near_goal_tolerance_m)
                     : tolerance;
  goal_start_s_ = now_s;
  travel_s_ = 0.0;
  AllowFor(path);
  planned_on_map_ = false;
  squeezing_ = false;
  follower_.SetLookahead(options_.follower.lookahead_m);
  follower_.SetPath(std::move(path));
  stuck_anchor_s_ = now_s;
  stuck_anchor_ = Point2::Constant(std::numeric_limits<double>::quiet_NaN());  // set by Update
}

void Navigator::MoveGoal(const Point2& goal, std::vector<Point2> path) {
  if (state_ == NavigationState::kReached) state_ = NavigationState::kActive;
  goal_ = goal;
  planned_on_map_ = !path.empty();
  AllowFor(path);
  follower_.SetPath(std::move(path));
}

void Navigator::Fail(std::string reason) {
  state_ = NavigationState::kFailed;
  reason_ = std::move(reason);
}

bool Navigator::WantsMap(double now_s) const {
  return state_ == NavigationState::kActive &&
         (!planned_on_map_ || !last_map_s_ || now_s - *last_map_s_ >= options_.map_period_s);
}

void Navigator::UpdateMap(const PlanningGrid& map, const Pose2& pose, double now_s) {
  if (state_ != NavigationState::kActive) return;
  wide_.emplace(map, options_.planning);
  tight_.reset();
  if (squeezing_) tight_.emplace(map, options_.planning.Squeezed());
  last_map_s_ = now_s;
  if (!planned_on_map_ || now_s - last_plan_s_ >= options_.replan_period_s || PathBlocked()) {
    last_plan_s_ = now_s;
    Replan(map, pose);
  }
}

Navigator::Planner::Planner(const PlanningGrid& map, const PathPlanningOptions& options)
    : grid(std::make_unique<TraversabilityGrid>(map, options)),
      search(std::make_unique<GridSearch>(*grid)) {}

bool Navigator::PathBlocked() const {
  const TraversabilityGrid& grid = *(squeezing_ ? tight_ : wide_)->grid;
  const std::vector<Point2>& path = follower_.path();
  const double step = grid.resolution() / 2.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Point2 edge = path[i] - path[i - 1];
    const int samples = static_cast<int>(edge.norm() / step) + 1;
    for (int k = 0; k <= samples; ++k) {
      const Point2 point = path[i - 1] + edge * (static_cast<double>(k) / samples);
      if (!grid.IsTraversable(grid.CellAt(point))) return true;
    }
  }
  return false;
}

std::optional<std::vector<Point2>> Navigator::PathOn(const Planner& planner,
                                                     const PathPlanningOptions& planning,
                                                     const Pose2& pose, std::string& why) const {
  const double snap = planning.goal_snap_radius_m;
  const std::optional<int> start = planner.grid->NearestTraversable(pose.Translation(), snap);
  if (!start) {
    why = "the robot stands in an obstacle's inflation on its own map (no free cell within " +
          ShortNumber(snap) + " m)";
    return std::nullopt;
  }
  const std::optional<int> goal = planner.grid->NearestTraversable(goal_, snap);
  if (!goal) {
    why = "the goal lies in an obstacle, its inflation or unknown space on the robot's map (no " +
          std::string("free cell within ") + ShortNumber(snap) + " m)";
    return std::nullopt;
  }
  const std::optional<GridPath> path = planner.search->AStar(*start, *goal);
  if (!path) {
    why = "no path to the goal on the robot's map inflated by " +
          ShortNumber(planning.robot_radius_m) + " m (a passage narrower than the robot?)";
    return std::nullopt;
  }
  return PathPolyline(*planner.grid, *path);
}

void Navigator::Replan(const PlanningGrid& map, const Pose2& pose) {
  ++replans_;
  std::string why;
  std::optional<std::vector<Point2>> polyline = PathOn(*wide_, options_.planning, pose, why);
  squeezing_ = false;
  if (!polyline && options_.planning.CanSqueeze()) {
    const PathPlanningOptions squeezed = options_.planning.Squeezed();
    if (!tight_) tight_.emplace(map, squeezed);
    std::string squeezed_why;
    polyline = PathOn(*tight_, squeezed, pose, squeezed_why);
    squeezing_ = polyline.has_value();
    if (!squeezing_) why += "; squeezed: " + squeezed_why;
  }
  if (!polyline) {
    Fail(std::move(why));
    return;
  }
  polyline->front() = pose.Translation();  // start where the robot is, not at its cell centre
  follower_.SetLookahead(squeezing_ ? options_.squeeze_lookahead_m : options_.follower.lookahead_m);
  AllowFor(*polyline);
  follower_.SetPath(std::move(*polyline));
  planned_on_map_ = true;
}

NavigationStatus Navigator::Update(const Pose2& pose, double now_s) {
  if (state_ != NavigationState::kActive) return {state_, {}, reason_};
  const Point2 position = pose.Translation();
  const bool at_goal = (position - goal_).norm() <= tolerance_m_;
  const bool at_path_end = planned_on_map_ && !follower_.path().empty() &&
                           (position - follower_.path().back()).norm() <= tolerance_m_;
  if (at_goal || at_path_end) {
    state_ = NavigationState::kReached;
    return {state_, {}, {}};
  }
  if (now_s - goal_start_s_ >= options_.timeout_s + travel_s_) {
    Fail("not reached within " + ShortNumber(std::round(options_.timeout_s + travel_s_)) +
         " s of simulated time (" + ShortNumber(options_.timeout_s) +
         " s more than its path takes at full speed)");
    return {state_, {}, reason_};
  }
  if (!((position - stuck_anchor_).norm() <= options_.stuck_distance_m)) {
    stuck_anchor_ = position;
    stuck_anchor_s_ = now_s;
  } else if (now_s - stuck_anchor_s_ >= options_.stuck_timeout_s) {
    Fail("stuck: moved less than " + ShortNumber(options_.stuck_distance_m) + " m in " +
         ShortNumber(options_.stuck_timeout_s) + " s");
    return {state_, {}, reason_, true};
  }
  return {state_, follower_.Command(pose), {}};
}

}  // namespace sceam
