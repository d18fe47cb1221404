#include "sceam/simulation/in_process_exploration_service.hpp"

#include "sceam/exploration/map_view.hpp"
#include "sceam/grid/planning_grid_from_occupancy.hpp"

namespace sceam {

InProcessExplorationService::InProcessExplorationService(const MapperOptions& mapper,
                                                         StrategyPreset preset,
                                                         const StrategyOptions& strategy)
    : mapper_(mapper), strategy_(MakeStrategy(preset, ForScanPolygons(strategy))) {}

Result<ScanOutcome> InProcessExplorationService::AddScan(const OdometryScan& scan) {
  return mapper_.AddScan(scan);
}

Result<PlanningGrid> InProcessExplorationService::Occupancy() {
  return FromOccupancyGrid(mapper_.grid());
}

Result<MultiPolygon> InProcessExplorationService::Polygons() { return mapper_.Polygons(); }

Result<Plan> InProcessExplorationService::RequestPlan(const Pose2& robot) {
  const PlanningGrid grid = FromOccupancyGrid(mapper_.grid());
  const MultiPolygon& polygons = mapper_.Polygons();
  const MapView view{polygons, grid, mapper_.trajectory().nodes()};
  return strategy_->Decide(view, robot, state_);
}

Result<Valid> InProcessExplorationService::ReportGoal(const GoalReport& report) {
  state_.Report(report.goal_id, report.position, report.outcome == GoalOutcome::kReached);
  return Valid{};
}

}  // namespace sceam
