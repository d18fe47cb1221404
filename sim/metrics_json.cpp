#include "metrics_json.hpp"

#include <algorithm>
#include <numeric>
#include <optional>

namespace sceam::sim {
namespace {

nlohmann::json Optional(const std::optional<double>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

nlohmann::json PointJson(const Point2& point) { return {point.x(), point.y()}; }

nlohmann::json GoalsJson(const RunRecord& record) {
  nlohmann::json goals = nlohmann::json::array();
  for (const GoalRecord& goal : record.goals) {
    goals.push_back({{"id", goal.id},
                     {"position", PointJson(goal.position)},
                     {"outcome", ToString(goal.outcome)},
                     {"kind", ToString(goal.kind)},
                     {"reason", goal.reason},
                     {"issued_s", goal.issued_s},
                     {"finished_s", goal.finished_s},
                     {"robot", {goal.true_pose.x, goal.true_pose.y, goal.true_pose.theta}}});
  }
  return goals;
}

nlohmann::json DecisionsJson(const RunRecord& record) {
  nlohmann::json decisions = nlohmann::json::array();
  for (const DecisionRecord& decision : record.decision_log) {
    nlohmann::json candidates = nlohmann::json::array();
    for (const Point2& candidate : decision.candidates) candidates.push_back(PointJson(candidate));
    decisions.push_back({{"stamp_s", decision.stamp_s},
                         {"status", ToString(decision.status)},
                         {"candidates", candidates},
                         {"remaining", decision.remaining},
                         {"goals", decision.goals},
                         {"dropped", decision.dropped},
                         {"search_radius_m", decision.search_radius_m},
                         {"reason", decision.reason}});
  }
  return decisions;
}

nlohmann::json MissedRoomsJson(const std::vector<MissedRoom>& rooms) {
  nlohmann::json missed = nlohmann::json::array();
  for (const MissedRoom& room : rooms) {
    const BoundingBox& box = room.bounds;
    missed.push_back({{"room", room.room},
                      {"area_m2", room.area_m2},
                      {"bounds", {box.min.x(), box.min.y(), box.max.x(), box.max.y()}}});
  }
  return missed;
}

}  // namespace

nlohmann::json MetricsToJson(const RunMetrics& metrics) {
  return {{"area_explored", metrics.area_explored},
          {"false_free_percent", metrics.false_free_percent},
          {"explored_area_m2", metrics.explored_area_m2},
          {"true_free_area_m2", metrics.true_free_area_m2},
          {"explorable_fraction", metrics.explorable_fraction},
          {"explorable_area_m2", metrics.explorable_area_m2},
          {"area_explored_of_explorable", metrics.area_explored_of_explorable},
          {"path_length_m", metrics.path_length_m},
          {"sim_time_s", metrics.sim_time_s},
          {"decisions", metrics.decisions},
          {"goals_reached", metrics.goals_reached},
          {"goals_failed", metrics.goals_failed},
          {"goals_unreachable", metrics.goals_unreachable},
          {"goals_superseded", metrics.goals_superseded},
          {"rooms", metrics.rooms},
          {"rooms_visited", metrics.rooms_visited},
          {"rooms_visited_fraction", Optional(metrics.rooms_visited_fraction)},
          {"rooms_missed", MissedRoomsJson(metrics.rooms_missed)},
          {"viewpoint_error_mean_m", Optional(metrics.viewpoint_error_mean_m)},
          {"viewpoint_goal_error_mean_m", Optional(metrics.viewpoint_goal_error_mean_m)},
          {"path_repetition", metrics.path_repetition},
          {"oracle_tour_m", Optional(metrics.oracle_tour_m)},
          {"oracle_ratio", Optional(metrics.oracle_ratio)},
          {"trajectory_rms_error_m", metrics.trajectory_rms_error_m},
          {"final_position_error_m", metrics.final_position_error_m},
          {"completed", metrics.completed},
          {"stop_reason", metrics.stop_reason},
          {"stop_message", metrics.stop_message}};
}

nlohmann::json WallClockToJson(const ExperimentResult& result) {
  const std::vector<double>& decisions = result.timings.decision_s;
  const double decision_total = std::accumulate(decisions.begin(), decisions.end(), 0.0);
  const double decision_max =
      decisions.empty() ? 0.0 : *std::max_element(decisions.begin(), decisions.end());
  return {{"total_s", result.wall_s},
          {"decision_total_s", decision_total},
          {"decision_mean_ms", decisions.empty() ? 0.0 : 1e3 * decision_total / decisions.size()},
          {"decision_max_ms", 1e3 * decision_max},
          {"decision_ms",
           [&] {
             nlohmann::json each = nlohmann::json::array();
             for (double seconds : decisions) each.push_back(1e3 * seconds);
             return each;
           }()},
          {"mapping_total_s", result.timings.mapping_s},
          {"mapping_mean_ms",
           result.timings.scans == 0 ? 0.0 : 1e3 * result.timings.mapping_s / result.timings.scans},
          {"map_fetch_total_s", result.timings.map_fetch_s}};
}

nlohmann::json ExperimentToJson(const ExperimentPlan& plan, const ExperimentResult& result) {
  nlohmann::json viewpoints = nlohmann::json::array();
  for (const Point2& viewpoint : plan.truth_viewpoints) viewpoints.push_back(PointJson(viewpoint));
  const Pose2& start = result.record.start;
  return {{"plan", result.plan},
          {"strategy", ToString(result.strategy)},
          {"seed", result.seed},
          {"config", server::EncodeSessionConfig(result.config)},
          {"start", {start.x, start.y, start.theta}},
          {"metrics", MetricsToJson(result.metrics)},
          {"counts",
           {{"scans", result.record.samples.size()},
            {"replans", result.record.replans},
            {"backtracks", result.record.backtracks},
            {"bumps", result.record.bumps}}},
          {"goals", GoalsJson(result.record)},
          {"decision_log", DecisionsJson(result.record)},
          {"truth",
           {{"viewpoints", viewpoints},
            {"rooms", plan.world->rooms().size()},
            {"room_truth", plan.room_truth}}},
          {"error", result.error},
          {"wall_clock", WallClockToJson(result)}};
}

}  // namespace sceam::sim
