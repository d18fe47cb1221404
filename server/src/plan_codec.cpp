#include "sceam/server/plan_codec.hpp"

#include <array>
#include <cmath>
#include <utility>

#include "sceam/server/api_error.hpp"
#include "sceam/server/geometry_codec.hpp"

namespace sceam::server {
namespace {

// Poses and points of a plan lie in a building; farther is a client's bug.
constexpr double kMaxCoordinateM = 1e6;
constexpr std::size_t kMaxReasonBytes = 1000;

constexpr std::array kPlanStatuses{PlanStatus::kGoalsAhead, PlanStatus::kExplored,
                                   PlanStatus::kNoReachableGoal, PlanStatus::kRobotBlocked};
constexpr std::array kDropReasons{GoalDropReason::kOutsideRegion, GoalDropReason::kBlacklisted,
                                  GoalDropReason::kNoTraversableCell, GoalDropReason::kUnreachable,
                                  GoalDropReason::kDuplicate};
constexpr std::array kGoalKinds{GoalKind::kFrontier, GoalKind::kViewpoint};
constexpr std::array<std::pair<OrderMethod, const char*>, 3> kOrderMethods{
    {{OrderMethod::kTrivial, "trivial"},
     {OrderMethod::kHeldKarp, "held_karp"},
     {OrderMethod::kAntColony, "ant_colony"}}};

template <typename Enum, std::size_t N>
Enum FromName(const JsonReader& reader, const std::array<Enum, N>& values) {
  const std::string name = reader.String();
  for (const Enum value : values) {
    if (ToString(value) == name) return value;
  }
  throw ApiError::BadRequest(reader.path(), "unknown value '" + name + "'");
}

const char* OrderMethodName(OrderMethod method) {
  for (const auto& [value, name] : kOrderMethods) {
    if (value == method) return name;
  }
  return "trivial";
}

Point2 DecodePoint(const JsonReader& reader) {
  if (reader.ArraySize() != 2) {
    throw ApiError::BadRequest(reader.path(), "expected [x, y]");
  }
  const Point2 point(reader.Element(0).Number(), reader.Element(1).Number());
  if (std::abs(point.x()) > kMaxCoordinateM || std::abs(point.y()) > kMaxCoordinateM) {
    throw ApiError::Unprocessable(reader.path(), "farther than 1e6 m from the origin");
  }
  return point;
}

nlohmann::json EncodePoints(const std::vector<Point2>& points) {
  nlohmann::json array = nlohmann::json::array();
  for (const Point2& point : points) array.push_back(EncodePoint(point));
  return array;
}

std::vector<Point2> DecodePoints(const JsonReader& reader) {
  std::vector<Point2> points(reader.ArraySize());
  for (std::size_t i = 0; i < points.size(); ++i) points[i] = DecodePoint(reader.Element(i));
  return points;
}

nlohmann::json EncodeGoal(const PlannedGoal& goal) {
  return {{"id", goal.id},
          {"position", EncodePoint(goal.position)},
          {"requested", EncodePoint(goal.requested)},
          {"score", goal.score},
          {"distance_m", goal.distance_m},
          {"arrival_radius_m", goal.arrival_radius_m},
          {"kind", ToString(goal.kind)},
          {"clearance_m", goal.clearance_m ? nlohmann::json(*goal.clearance_m) : nlohmann::json()}};
}

PlannedGoal DecodeGoal(const JsonReader& reader) {
  PlannedGoal goal;
  goal.id = reader.Required("id").Unsigned();
  goal.position = DecodePoint(reader.Required("position"));
  goal.requested = DecodePoint(reader.Required("requested"));
  goal.score = reader.Required("score").Number();
  goal.distance_m = reader.Required("distance_m").Number();
  goal.arrival_radius_m = reader.Required("arrival_radius_m").Number();
  goal.kind = FromName(reader.Required("kind"), kGoalKinds);
  // Absent from goals journalled before the squeeze existed.
  if (auto clearance = reader.Optional("clearance_m")) goal.clearance_m = clearance->Number();
  return goal;
}

Pose2 DecodeBoundedPose(const JsonReader& reader) {
  const Pose2 pose = DecodePose(reader);
  if (std::abs(pose.x) > kMaxCoordinateM || std::abs(pose.y) > kMaxCoordinateM) {
    throw ApiError::Unprocessable(reader.path(), "farther than 1e6 m from the origin");
  }
  return pose;
}

StrategyPreset DecodeStrategy(const JsonReader& reader) {
  const std::string name = reader.String();
  const Result<StrategyPreset> preset = ParseStrategyPreset(name);
  if (!preset) throw ApiError::Unprocessable(reader.path(), preset.error().message);
  return *preset;
}

}  // namespace

std::optional<StrategyPreset> ParseStrategyName(const std::string& name) {
  const Result<StrategyPreset> preset = ParseStrategyPreset(name);
  return preset ? std::optional(*preset) : std::nullopt;
}

PlanRequest DecodePlanRequest(const std::string& body) {
  if (body.empty()) return {};
  const nlohmann::json json = ParseJsonBody(body);
  return DecodePlanRequest(JsonReader(json, ""));
}

PlanRequest DecodePlanRequest(const JsonReader& root) {
  PlanRequest request;
  root.OnlyKeys({"strategy", "pose"});
  if (auto strategy = root.Optional("strategy")) request.strategy = DecodeStrategy(*strategy);
  if (auto pose = root.Optional("pose")) request.pose = DecodeBoundedPose(*pose);
  return request;
}

nlohmann::json EncodePlanRequest(const PlanRequest& request) {
  nlohmann::json json = nlohmann::json::object();
  if (request.strategy) json["strategy"] = ToString(*request.strategy);
  if (request.pose) json["pose"] = EncodePose(*request.pose);
  return json;
}

nlohmann::json EncodeIssuedPlan(const IssuedPlan& issued) {
  const Plan& plan = issued.plan;
  nlohmann::json goals = nlohmann::json::array();
  for (const PlannedGoal& goal : plan.goals) goals.push_back(EncodeGoal(goal));
  nlohmann::json dropped = nlohmann::json::array();
  for (const DroppedGoal& goal : plan.dropped) {
    dropped.push_back(
        {{"position", EncodePoint(goal.position)}, {"reason", ToString(goal.reason)}});
  }
  nlohmann::json meshes = nlohmann::json::array();
  if (plan.visibility_mesh) meshes.push_back("visibility");
  if (plan.informative_mesh) meshes.push_back("informative");
  if (plan.combined_mesh) meshes.push_back("combined");
  const PlannedGoal* first = plan.FirstGoal();
  return {{"plan_id", issued.plan_id},
          {"revision", issued.revision},
          {"strategy", ToString(issued.strategy)},
          {"pose", EncodePose(issued.pose)},
          {"status", ToString(plan.status)},
          {"done", plan.done},
          {"reason", plan.reason},
          {"goals", std::move(goals)},
          {"first_goal", first ? nlohmann::json(first->id) : nlohmann::json()},
          {"path", EncodePoints(plan.path)},
          {"path_length_m", plan.path_length_m},
          {"candidates", EncodePoints(plan.candidates)},
          {"remaining", EncodePoints(plan.remaining)},
          {"dropped", std::move(dropped)},
          {"order",
           {{"method", OrderMethodName(plan.order_method)},
            {"proven_optimal", plan.order_proven_optimal},
            {"iterations", plan.order_iterations},
            {"length_m", plan.order_length_m}}},
          {"search_radius_m", plan.search_radius_m},
          {"clearance_m", plan.clearance_m ? nlohmann::json(*plan.clearance_m) : nlohmann::json()},
          {"meshes", std::move(meshes)},
          {"compute_ms", issued.compute_ms}};
}

IssuedPlan DecodeIssuedPlan(const nlohmann::json& json) {
  const JsonReader root(json, "plan");
  IssuedPlan issued;
  issued.plan_id = root.Required("plan_id").Unsigned();
  issued.revision = root.Required("revision").Unsigned();
  issued.strategy = DecodeStrategy(root.Required("strategy"));
  issued.pose = DecodePose(root.Required("pose"));
  issued.compute_ms = root.Required("compute_ms").Number();
  Plan& plan = issued.plan;
  plan.status = FromName(root.Required("status"), kPlanStatuses);
  plan.done = root.Required("done").Boolean();
  plan.reason = root.Required("reason").String();
  const JsonReader goals = root.Required("goals");
  for (std::size_t i = 0; i < goals.ArraySize(); ++i) {
    plan.goals.push_back(DecodeGoal(goals.Element(i)));
  }
  plan.path = DecodePoints(root.Required("path"));
  plan.path_length_m = root.Required("path_length_m").Number();
  plan.candidates = DecodePoints(root.Required("candidates"));
  plan.remaining = DecodePoints(root.Required("remaining"));
  const JsonReader dropped = root.Required("dropped");
  for (std::size_t i = 0; i < dropped.ArraySize(); ++i) {
    const JsonReader goal = dropped.Element(i);
    plan.dropped.push_back(
        {DecodePoint(goal.Required("position")), FromName(goal.Required("reason"), kDropReasons)});
  }
  const JsonReader order = root.Required("order");
  const std::string method = order.Required("method").String();
  for (const auto& [value, name] : kOrderMethods) {
    if (method == name) plan.order_method = value;
  }
  plan.order_proven_optimal = order.Required("proven_optimal").Boolean();
  plan.order_iterations = static_cast<int>(order.Required("iterations").Integer());
  plan.order_length_m = order.Required("length_m").Number();
  plan.search_radius_m = root.Required("search_radius_m").Number();
  // Absent from plans journalled before the squeeze existed.
  if (auto clearance = root.Optional("clearance_m")) plan.clearance_m = clearance->Number();
  return issued;
}

namespace {

GoalResult DecodeGoalResultFields(std::uint64_t goal_id, const JsonReader& body) {
  GoalResult result;
  result.goal_id = goal_id;
  const JsonReader outcome = body.Required("outcome");
  result.outcome = outcome.String();
  if (result.outcome != "reached" && result.outcome != "failed" &&
      result.outcome != "unreachable") {
    throw ApiError::Unprocessable(outcome.path(), "'" + result.outcome +
                                                      "' is not one of: reached, failed, "
                                                      "unreachable");
  }
  result.reached = result.outcome == "reached";
  if (auto reason = body.Optional("reason")) result.reason = reason->String();
  if (result.reason.size() > kMaxReasonBytes) {
    throw ApiError::Unprocessable(body.ChildPath("reason"), "longer than 1000 bytes");
  }
  if (!result.reached && result.reason.empty()) {
    throw ApiError::Unprocessable(body.ChildPath("reason"),
                                  "required when the outcome is " + result.outcome);
  }
  if (auto position = body.Optional("position")) result.position = DecodePoint(*position);
  return result;
}

}  // namespace

GoalResult DecodeGoalResult(const std::string& goal_id, const JsonReader& body) {
  const bool digits = !goal_id.empty() && goal_id.size() <= 19 &&
                      goal_id.find_first_not_of("0123456789") == std::string::npos;
  if (!digits) throw ApiError::BadRequest("goal_id", "'" + goal_id + "' is not a goal id");
  body.OnlyKeys({"outcome", "reason", "position"});
  return DecodeGoalResultFields(std::stoull(goal_id), body);
}

GoalResult DecodeStoredGoalResult(const JsonReader& stored) {
  stored.OnlyKeys({"goal_id", "outcome", "reason", "position", "state", "type"});
  return DecodeGoalResultFields(stored.Required("goal_id").Unsigned(), stored);
}

nlohmann::json EncodeGoalResult(const GoalResult& result) {
  nlohmann::json json = {{"goal_id", result.goal_id}, {"outcome", result.outcome}};
  if (!result.reason.empty()) json["reason"] = result.reason;
  if (result.position) json["position"] = EncodePoint(*result.position);
  return json;
}

nlohmann::json EncodeStrategyState(const StrategyState& state) {
  nlohmann::json issued = nlohmann::json::array();
  for (const IssuedGoal& goal : state.issued_goals) {
    issued.push_back({{"id", goal.id}, {"position", EncodePoint(goal.position)}});
  }
  nlohmann::json json = {
      {"search_radius_m",
       state.search_radius_m ? nlohmann::json(*state.search_radius_m) : nlohmann::json()},
      {"failed_goals", EncodePoints(state.failed_goals)},
      {"reached_goals", EncodePoints(state.reached_goals)},
      {"issued_goals", std::move(issued)},
      {"next_goal_id", state.next_goal_id}};
  // Only when set: a journal written before they existed replays to the same state.
  if (!state.frontier_goals.empty()) json["frontier_goals"] = EncodePoints(state.frontier_goals);
  if (!state.closed_frontiers.empty()) {
    json["closed_frontiers"] = EncodePoints(state.closed_frontiers);
  }
  return json;
}

StrategyState DecodeStrategyState(const JsonReader& json) {
  json.OnlyKeys({"search_radius_m", "failed_goals", "reached_goals", "issued_goals", "next_goal_id",
                 "frontier_goals", "closed_frontiers"});
  StrategyState state;
  if (auto radius = json.Optional("search_radius_m")) state.search_radius_m = radius->Number();
  state.failed_goals = DecodePoints(json.Required("failed_goals"));
  state.reached_goals = DecodePoints(json.Required("reached_goals"));
  const JsonReader issued = json.Required("issued_goals");
  for (std::size_t i = 0; i < issued.ArraySize(); ++i) {
    const JsonReader goal = issued.Element(i);
    state.issued_goals.push_back(
        {goal.Required("id").Unsigned(), DecodePoint(goal.Required("position"))});
  }
  state.next_goal_id = json.Required("next_goal_id").Unsigned();
  if (auto goals = json.Optional("frontier_goals")) state.frontier_goals = DecodePoints(*goals);
  if (auto closed = json.Optional("closed_frontiers")) {
    state.closed_frontiers = DecodePoints(*closed);
  }
  return state;
}

}  // namespace sceam::server
