// Session's decision side: plans, goal results, the unvisited set and iSCEAM's layers.

#include <algorithm>
#include <chrono>

#include "sceam/exploration/isceam_meshes.hpp"
#include "sceam/exploration/map_view.hpp"
#include "sceam/grid/grid_raster.hpp"
#include "sceam/grid/planning_grid_from_occupancy.hpp"
#include "sceam/server/api_error.hpp"
#include "sceam/server/session.hpp"
#include "session_support.hpp"

namespace sceam::server {
namespace {

using session_support::Clock;
using session_support::Pack;
using session_support::SecondsSince;

nlohmann::json GoalIds(const Plan& plan) {
  nlohmann::json ids = nlohmann::json::array();
  for (const PlannedGoal& goal : plan.goals) ids.push_back(goal.id);
  return ids;
}

bool Issued(const StrategyState& state, std::uint64_t id) {
  return std::any_of(state.issued_goals.begin(), state.issued_goals.end(),
                     [id](const IssuedGoal& goal) { return goal.id == id; });
}

}  // namespace

PlanningGrid Session::GridLocked() const {
  if (mapper_->scan_count() > 0) return FromOccupancyGrid(mapper_->grid());
  // A floor plan alone: its raster at the grid's resolution, walls occupied.
  return RasterizeFloorPlan(*floor_plan_, config_.mapping.grid.resolution_m);
}

Session::DecisionInputs Session::DecisionInputsLocked(const std::optional<Pose2>& pose,
                                                      bool flush) {
  RequireOpenLocked();
  if (SourceLocked() == MapSource::kNone) {
    throw ApiError::Conflict("no-map",
                             "the session has no map yet: PUT a floor plan or POST scans");
  }
  const bool scanned = mapper_->scan_count() > 0;
  if (!pose && !scanned && !last_plan_) {
    throw ApiError::Conflict(
        "no-pose", "the session has no corrected pose yet: POST scans or give a pose", "pose");
  }
  DecisionInputs inputs;
  if (flush && scanned) mapper_->Polygons();
  const PolygonView polygons = PolygonsLocked();
  inputs.revision = polygons.revision;
  inputs.source = polygons.source;
  inputs.polygons = polygons.polygons;
  inputs.grid = GridLocked();
  inputs.nodes = mapper_->trajectory().nodes();
  // A floor plan without scans has no corrected pose: the last plan's stands in.
  inputs.pose = pose      ? *pose
                : scanned ? mapper_->trajectory().poses().back().pose
                          : last_plan_->pose;
  inputs.state = strategy_state_;
  inputs.state_version = state_version_;
  return inputs;
}

std::shared_ptr<const IssuedPlan> Session::Decide(const PlanRequest& request) {
  std::lock_guard decision(decision_mutex_);
  DecisionInputs inputs;
  {
    std::lock_guard lock(mutex_);
    inputs = DecisionInputsLocked(request.pose, true);
  }
  auto issued = std::make_shared<IssuedPlan>();
  issued->revision = inputs.revision;
  issued->strategy = request.strategy.value_or(config_.exploration.strategy);
  issued->pose = inputs.pose;
  const auto start = Clock::now();
  auto stage_start = start;
  const std::unique_ptr<ExplorationStrategy> strategy =
      MakeStrategy(issued->strategy, StrategyOptionsFor(inputs.source));
  const MapView view{*inputs.polygons, inputs.grid, inputs.nodes};
  issued->plan = strategy->Decide(view, inputs.pose, inputs.state, [&](std::string_view stage) {
    metrics_.ObserveStage("decision_" + std::string(stage), SecondsSince(stage_start));
    stage_start = Clock::now();
  });
  issued->compute_ms = SecondsSince(start) * 1e3;
  metrics_.ObserveStage("decision", issued->compute_ms / 1e3);

  std::lock_guard lock(mutex_);
  RequireOpenLocked();
  issued->plan_id = plans_ + 1;
  const PlanRequest resolved{issued->strategy, issued->pose};
  JournalLocked({JournalEntry::Kind::kPlan, std::nullopt,
                 Pack({{"request", EncodePlanRequest(resolved)}, {"plan_id", issued->plan_id}}),
                 Pack({{"revision", issued->revision},
                       {"goals", GoalIds(issued->plan)},
                       {"state", EncodeStrategyState(inputs.state)}})});
  plans_ = issued->plan_id;
  strategy_state_ = std::move(inputs.state);
  last_plan_state_version_ = ++state_version_;
  last_plan_ = issued;
  const PlannedGoal* first = issued->plan.FirstGoal();
  events_.Publish("plan", {{"plan_id", issued->plan_id},
                           {"revision", issued->revision},
                           {"strategy", ToString(issued->strategy)},
                           {"status", ToString(issued->plan.status)},
                           {"done", issued->plan.done},
                           {"goals", GoalIds(issued->plan)},
                           {"first_goal", first ? nlohmann::json(first->id) : nlohmann::json()}});
  if (issued->plan.done) {
    events_.Publish("done", {{"plan_id", issued->plan_id},
                             {"revision", issued->revision},
                             {"status", ToString(issued->plan.status)},
                             {"reason", issued->plan.reason}});
  }
  return issued;
}

GoalResultView Session::ReportGoal(const GoalResult& result) {
  std::lock_guard decision(decision_mutex_);
  std::lock_guard lock(mutex_);
  RequireOpenLocked();
  StrategyState state = strategy_state_;
  const bool known = Issued(state, result.goal_id);
  if (!state.Report(result.goal_id, result.position, result.reached)) {
    throw ApiError(404, "not-found", "Not found",
                   "goal " + std::to_string(result.goal_id) +
                       " is not in the last plan; send its position to report it",
                   "goal_id");
  }
  JournalLocked({JournalEntry::Kind::kGoalResult, std::nullopt, Pack(EncodeGoalResult(result)),
                 Pack({{"state", EncodeStrategyState(state)}})});
  strategy_state_ = std::move(state);
  ++state_version_;
  events_.Publish("goal", {{"goal_id", result.goal_id},
                           {"outcome", result.outcome},
                           {"reason", result.reason},
                           {"known", known}});
  return {result.goal_id,
          result.outcome,
          known,
          RevisionLocked(),
          strategy_state_.failed_goals.size(),
          strategy_state_.reached_goals.size()};
}

UnvisitedView Session::Unvisited(std::optional<StrategyPreset> requested) {
  const StrategyPreset preset = requested.value_or(config_.exploration.strategy);
  DecisionInputs inputs;
  std::shared_ptr<const IssuedPlan> last;
  {
    std::lock_guard lock(mutex_);
    inputs = DecisionInputsLocked(std::nullopt, false);
    if (last_plan_ && last_plan_->revision == inputs.revision && last_plan_->strategy == preset &&
        last_plan_state_version_ == state_version_) {
      last = last_plan_;
    }
  }
  UnvisitedView view;
  view.revision = inputs.revision;
  view.strategy = std::string(ToString(preset));
  Plan plan;
  if (last) {
    plan = last->plan;
    view.plan_id = last->plan_id;
  } else {
    const MapView map{*inputs.polygons, inputs.grid, inputs.nodes};
    plan = MakeStrategy(preset, StrategyOptionsFor(inputs.source))
               ->Decide(map, inputs.pose, inputs.state);
  }
  view.candidates = std::move(plan.candidates);
  view.remaining = std::move(plan.remaining);
  view.search_radius_m = plan.search_radius_m;
  view.done = plan.done;
  view.status = std::string(ToString(plan.status));
  return view;
}

StrategyState Session::State() const {
  std::lock_guard lock(mutex_);
  return strategy_state_;
}

std::shared_ptr<const IssuedPlan> Session::LastPlan() const {
  std::lock_guard lock(mutex_);
  return last_plan_;
}

MeshLayerView Session::MeshLayer(const std::string& layer) {
  const ViewpointView visibility = Viewpoints();
  if (layer == "visibility") {
    return {visibility.revision,
            std::shared_ptr<const Mesh>(visibility.result, &visibility.result->mesh)};
  }
  PlanningGrid grid;
  {
    std::lock_guard lock(mutex_);
    RequireGridLocked();
    grid = GridLocked();
  }
  std::shared_ptr<const MeshLayers> layers;
  {
    std::lock_guard lock(layers_mutex_);
    if (layers_ && layers_->revision == visibility.revision) layers = layers_;
  }
  if (!layers) {
    const auto start = Clock::now();
    const IsceamOptions& isceam = config_.exploration.isceam;
    auto computed = std::make_shared<MeshLayers>();
    computed->revision = visibility.revision;
    const Mesh& mesh = visibility.result->mesh;
    computed->informative = InformativeMesh(grid, mesh, isceam.informative);
    computed->combined =
        CombinedMesh(mesh, computed->informative ? &*computed->informative : nullptr,
                     isceam.informative_weight, isceam.zeta);
    metrics_.ObserveStage("mesh_layers", SecondsSince(start));
    layers = computed;
    std::lock_guard lock(layers_mutex_);
    if (!layers_ || layers_->revision < computed->revision) layers_ = computed;
  }
  if (layer == "informative") {
    if (!layers->informative) {
      throw ApiError::Conflict("no-informative-mesh",
                               "the occupancy grid has no uncertain cell to train on");
    }
    return {layers->revision, std::shared_ptr<const Mesh>(layers, &*layers->informative)};
  }
  return {layers->revision, std::shared_ptr<const Mesh>(layers, &layers->combined)};
}

void Session::RestorePlan(const nlohmann::json& request, std::uint64_t plan_id,
                          std::uint64_t revision, const nlohmann::json& goals,
                          StrategyState state) {
  std::lock_guard decision(decision_mutex_);
  std::lock_guard lock(mutex_);
  RequireOpenLocked();
  if (mapper_->scan_count() > 0) mapper_->Polygons();  // where the recorded decision did
  JournalLocked(
      {JournalEntry::Kind::kPlan, std::nullopt, Pack({{"request", request}, {"plan_id", plan_id}}),
       Pack({{"revision", revision}, {"goals", goals}, {"state", EncodeStrategyState(state)}})});
  plans_ = plan_id;
  strategy_state_ = std::move(state);
  ++state_version_;
}

}  // namespace sceam::server
