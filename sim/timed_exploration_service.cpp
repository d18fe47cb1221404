#include "timed_exploration_service.hpp"

#include <chrono>

namespace sceam::sim {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

Result<ScanOutcome> TimedExplorationService::AddScan(const OdometryScan& scan) {
  const Clock::time_point start = Clock::now();
  Result<ScanOutcome> outcome = inner_.AddScan(scan);
  timings_.mapping_s += SecondsSince(start);
  ++timings_.scans;
  return outcome;
}

Result<PlanningGrid> TimedExplorationService::Occupancy() {
  const Clock::time_point start = Clock::now();
  Result<PlanningGrid> grid = inner_.Occupancy();
  timings_.map_fetch_s += SecondsSince(start);
  return grid;
}

Result<Plan> TimedExplorationService::RequestPlan(const Pose2& robot) {
  const Clock::time_point start = Clock::now();
  Result<Plan> plan = inner_.RequestPlan(robot);
  timings_.decision_s.push_back(SecondsSince(start));
  return plan;
}

}  // namespace sceam::sim
