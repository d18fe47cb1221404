#pragma once

// The service contract served in process: scans go through core's Mapper (ICP, occupancy
// grid, polygon map, trajectory), decisions through one strategy with its memory, exactly
// as sceamd's session does, without the HTTP. What batch experiments run on.

#include <memory>

#include "sceam/exploration/strategy.hpp"
#include "sceam/exploration/strategy_factory.hpp"
#include "sceam/exploration/strategy_state.hpp"
#include "sceam/mapping/mapper.hpp"
#include "sceam/simulation/exploration_service.hpp"

namespace sceam {

class InProcessExplorationService : public ExplorationService {
 public:
  InProcessExplorationService(const MapperOptions& mapper, StrategyPreset preset,
                              const StrategyOptions& strategy);

  Result<ScanOutcome> AddScan(const OdometryScan& scan) override;
  Result<PlanningGrid> Occupancy() override;
  Result<MultiPolygon> Polygons() override;
  Result<Plan> RequestPlan(const Pose2& robot) override;
  Result<Valid> ReportGoal(const GoalReport& report) override;

  const Mapper& mapper() const { return mapper_; }
  const StrategyState& state() const { return state_; }

 private:
  Mapper mapper_;
  std::unique_ptr<ExplorationStrategy> strategy_;
  StrategyState state_;
};

}  // namespace sceam
