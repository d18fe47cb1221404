#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "sceam/exploration/plan.hpp"
#include "sceam/geometry/polygon.hpp"

namespace sceam {

struct IssuedGoal {
  std::uint64_t id = 0;
  Point2 position{0, 0};
};

// What strategies remember between decisions. The caller (a session) owns it, keeps it
// with its maps and may persist it: every member is plain data.
struct StrategyState {
  // SCEAM's search radius as it decays; unset until the first decision.
  std::optional<double> search_radius_m;
  // Goals reported failed (explore_lite's blacklist): no goal is planned near them.
  std::vector<Point2> failed_goals;
  // Goals reported reached: SCEAM counts them as visited, like trajectory nodes.
  std::vector<Point2> reached_goals;
  // The last frontier plan's goals, and where one of them went (seen or closed) while the
  // robot could still drive there: FrontierStrategy.
  std::vector<Point2> frontier_goals;
  std::vector<Point2> closed_frontiers;
  // The last plan's goals, so that the next plan can keep their ids.
  std::vector<IssuedGoal> issued_goals;
  std::uint64_t next_goal_id = 1;

  // By id, from the last plan; false when no issued goal has that id.
  bool ReportFailed(std::uint64_t id);
  bool ReportReached(std::uint64_t id);
  void ReportFailed(const Point2& goal) { failed_goals.push_back(goal); }
  void ReportReached(const Point2& goal) { reached_goals.push_back(goal); }
  // The rule every caller reports by: by id when the last plan issued the goal, else at
  // `position` when one is given; false when neither applies.
  bool Report(std::uint64_t id, const std::optional<Point2>& position, bool reached);

  bool IsBlacklisted(const Point2& point, double radius_m) const;
  // Whether a frontier closed within radius_m of `point`.
  bool ClosedNear(const Point2& point, double radius_m) const;
  // Whether a goal reported reached lies within radius_m of `point`.
  bool WasReachedNear(const Point2& point, double radius_m) const;

  // Gives each goal the id of the last plan's goal within match_radius_m (closest pairs
  // first, one to one), or a new id, and remembers these goals as issued.
  void AssignIds(std::vector<PlannedGoal>& goals, double match_radius_m);
};

}  // namespace sceam
