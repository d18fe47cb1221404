#pragma once

// Wall-clock timing of any ExplorationService, kept out of core (which has no clock) and
// out of the metrics that must repeat for a seed: a decorator that forwards every call and
// adds up how long the decisions and the scans took.

#include <vector>

#include "sceam/simulation/exploration_service.hpp"

namespace sceam::sim {

struct ServiceTimings {
  std::vector<double> decision_s;  // one per RequestPlan
  double mapping_s = 0.0;          // all AddScan calls
  double map_fetch_s = 0.0;        // all Occupancy calls (the robot's navigation)
  int scans = 0;
};

class TimedExplorationService : public ExplorationService {
 public:
  explicit TimedExplorationService(ExplorationService& inner) : inner_(inner) {}

  Result<ScanOutcome> AddScan(const OdometryScan& scan) override;
  Result<PlanningGrid> Occupancy() override;
  Result<MultiPolygon> Polygons() override { return inner_.Polygons(); }
  Result<Plan> RequestPlan(const Pose2& robot) override;
  Result<Valid> ReportGoal(const GoalReport& report) override { return inner_.ReportGoal(report); }

  const ServiceTimings& timings() const { return timings_; }

 private:
  ExplorationService& inner_;
  ServiceTimings timings_;
};

}  // namespace sceam::sim
