#include "sceam/exploration/strategy_state.hpp"

#include <algorithm>
#include <tuple>

namespace sceam {
namespace {

const IssuedGoal* FindIssued(const std::vector<IssuedGoal>& issued, std::uint64_t id) {
  const auto it = std::find_if(issued.begin(), issued.end(),
                               [id](const IssuedGoal& goal) { return goal.id == id; });
  return it == issued.end() ? nullptr : &*it;
}

}  // namespace

bool StrategyState::ReportFailed(std::uint64_t id) {
  const IssuedGoal* goal = FindIssued(issued_goals, id);
  if (goal) ReportFailed(goal->position);
  return goal != nullptr;
}

bool StrategyState::Report(std::uint64_t id, const std::optional<Point2>& position, bool reached) {
  if (reached ? ReportReached(id) : ReportFailed(id)) return true;
  if (!position) return false;
  if (reached) {
    ReportReached(*position);
  } else {
    ReportFailed(*position);
  }
  return true;
}

bool StrategyState::ReportReached(std::uint64_t id) {
  const IssuedGoal* goal = FindIssued(issued_goals, id);
  if (goal) ReportReached(goal->position);
  return goal != nullptr;
}

bool StrategyState::IsBlacklisted(const Point2& point, double radius_m) const {
  return AnyWithin(failed_goals, point, radius_m);
}

bool StrategyState::ClosedNear(const Point2& point, double radius_m) const {
  return AnyWithin(closed_frontiers, point, radius_m);
}

bool StrategyState::WasReachedNear(const Point2& point, double radius_m) const {
  return AnyWithin(reached_goals, point, radius_m);
}

void StrategyState::AssignIds(std::vector<PlannedGoal>& goals, double match_radius_m) {
  // (distance, goal, issued) for every pair close enough, closest first.
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
  for (std::size_t g = 0; g < goals.size(); ++g) {
    for (std::size_t i = 0; i < issued_goals.size(); ++i) {
      const double distance = (goals[g].position - issued_goals[i].position).norm();
      if (distance <= match_radius_m) pairs.emplace_back(distance, g, i);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<bool> goal_matched(goals.size(), false);
  std::vector<bool> issued_matched(issued_goals.size(), false);
  for (const auto& [distance, g, i] : pairs) {
    if (goal_matched[g] || issued_matched[i]) continue;
    goal_matched[g] = issued_matched[i] = true;
    goals[g].id = issued_goals[i].id;
  }
  std::vector<IssuedGoal> issued;
  for (std::size_t g = 0; g < goals.size(); ++g) {
    if (!goal_matched[g]) goals[g].id = next_goal_id++;
    issued.push_back({goals[g].id, goals[g].position});
  }
  issued_goals = std::move(issued);
}

}  // namespace sceam
