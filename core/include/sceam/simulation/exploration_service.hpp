#pragma once

// The robot's side of the service contract: what a robot (here the simulator) sends to and
// asks of the mapping service. One small interface with two implementations: in process
// over core's Mapper and strategies (InProcessExplorationService), and over REST against a
// live sceamd (in sim/, added with sceamd's plan routes). Every call can fail, as a call
// over a network can; the in-process one fails only on input the mapper refuses.

#include <cstdint>
#include <string>

#include "sceam/common/result.hpp"
#include "sceam/exploration/plan.hpp"
#include "sceam/geometry/polygon.hpp"
#include "sceam/grid/planning_grid.hpp"
#include "sceam/mapping/mapper.hpp"
#include "sceam/scan/laser_scan.hpp"

namespace sceam {

enum class GoalOutcome {
  kReached,
  kFailed,       // the robot set out and gave up (no path, stuck, timed out)
  kUnreachable,  // the last plan dropped it: no path from the robot (never set out)
  kSuperseded,   // a frontier given up for a room that came into view on the way: never reported
};

struct GoalReport {
  std::uint64_t goal_id = 0;
  Point2 position{0.0, 0.0};
  GoalOutcome outcome = GoalOutcome::kReached;
  std::string reason;
};

class ExplorationService {
 public:
  virtual ~ExplorationService() = default;

  // One scan with the odometry at its stamp; answers the corrected pose.
  virtual Result<ScanOutcome> AddScan(const OdometryScan& scan) = 0;
  // The robot's map as the service holds it (nav_msgs values), for its own navigation.
  virtual Result<PlanningGrid> Occupancy() = 0;
  // The polygon map, brought up to date.
  virtual Result<MultiPolygon> Polygons() = 0;
  // The next decision from the robot's (corrected) pose.
  virtual Result<Plan> RequestPlan(const Pose2& robot) = 0;
  // Reached or failed, for the strategy's memory and blacklist.
  virtual Result<Valid> ReportGoal(const GoalReport& report) = 0;
};

std::string_view ToString(GoalOutcome outcome);

}  // namespace sceam
