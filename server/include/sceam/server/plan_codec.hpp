#pragma once

// JSON of the decision routes: plan requests and plans, goal results, and the strategy's
// memory (the journal's and the export's form of it). Encoders and decoders live side by
// side and round-trip exactly (doubles in their shortest exact form), so that a client of
// the REST API (the simulator's HttpExplorationService) rebuilds the very Plan the server
// computed.

#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "sceam/exploration/plan.hpp"
#include "sceam/exploration/strategy_factory.hpp"
#include "sceam/exploration/strategy_state.hpp"
#include "sceam/geometry/pose2.hpp"
#include "sceam/server/json_reader.hpp"

namespace sceam::server {

// POST .../plan: {"strategy"?, "pose"?}; an empty body plans with the session's strategy
// from its last corrected pose.
struct PlanRequest {
  std::optional<StrategyPreset> strategy;
  std::optional<Pose2> pose;
};
PlanRequest DecodePlanRequest(const std::string& body);
PlanRequest DecodePlanRequest(const JsonReader& request);
nlohmann::json EncodePlanRequest(const PlanRequest& request);

// A plan as the session issued it.
struct IssuedPlan {
  std::uint64_t plan_id = 0;  // 1, 2, ... per session
  std::uint64_t revision = 0;
  StrategyPreset strategy = StrategyPreset::kSceam;
  Pose2 pose;
  Plan plan;
  double compute_ms = 0.0;
};
nlohmann::json EncodeIssuedPlan(const IssuedPlan& issued);
// The inverse, for clients; throws ApiError (400) naming the field on a malformed plan.
IssuedPlan DecodeIssuedPlan(const nlohmann::json& json);

// POST .../goals/{goal_id}/result: {"outcome": reached|failed|unreachable, "reason"?,
// "position"?: [x, y]}. A failed or unreachable goal needs a reason. The position serves
// goals the last plan did not issue (they are remembered by where they were).
struct GoalResult {
  std::uint64_t goal_id = 0;
  bool reached = false;
  std::string outcome;  // as sent
  std::string reason;
  std::optional<Point2> position;
};
GoalResult DecodeGoalResult(const std::string& goal_id, const JsonReader& body);
// EncodeGoalResult's form ({goal_id, outcome, reason?, position?}), as the journal and
// the export lines hold it (an export line also carries "type" and "state").
GoalResult DecodeStoredGoalResult(const JsonReader& stored);
nlohmann::json EncodeGoalResult(const GoalResult& result);

nlohmann::json EncodeStrategyState(const StrategyState& state);
StrategyState DecodeStrategyState(const JsonReader& json);

std::optional<StrategyPreset> ParseStrategyName(const std::string& name);

}  // namespace sceam::server
