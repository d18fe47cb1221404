#pragma once

// The scores of one run, as the issue defines them. Everything here is a function of the
// world, the run's record and the final map, so it repeats exactly for a seed; the wall
// clock (decision compute time) is measured by the caller and kept apart.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sceam/grid/planning_grid.hpp"
#include "sceam/simulation/explorable_space.hpp"
#include "sceam/simulation/map_coverage.hpp"
#include "sceam/simulation/oracle_tour.hpp"
#include "sceam/simulation/path_repetition.hpp"
#include "sceam/simulation/run_record.hpp"
#include "sceam/simulation/world.hpp"

namespace sceam {

struct RunMetricsOptions {
  CoverageOptions coverage;
  PathRepetitionOptions repetition;
  OracleTourOptions oracle;
  ExplorableOptions explorable;
};

// A scored room no reached goal (nor the start) lay in.
struct MissedRoom {
  int room = 0;
  double area_m2 = 0.0;
  BoundingBox bounds;
};

struct RunMetrics {
  double area_explored = 0.0;  // fraction of the true free cells the map marks free
  double false_free_percent = 0.0;
  double explored_area_m2 = 0.0;
  double true_free_area_m2 = 0.0;
  // The ceiling (ExplorableCells): the fraction of the true free cells a robot of the
  // planning radius could have seen from where it fits, and the area explored of those.
  double explorable_fraction = 0.0;
  double explorable_area_m2 = 0.0;
  double area_explored_of_explorable = 0.0;
  double path_length_m = 0.0;
  double sim_time_s = 0.0;
  int decisions = 0;
  int goals_reached = 0;
  int goals_failed = 0;
  int goals_unreachable = 0;
  int goals_superseded = 0;
  int rooms = 0;
  int rooms_visited = 0;  // rooms where the robot stood at a reached goal or started
  std::optional<double> rooms_visited_fraction;  // none without room ground truth
  std::vector<MissedRoom> rooms_missed;
  std::optional<double> viewpoint_error_mean_m;  // none without goals or viewpoints
  // The same over the goals the strategy proposed as viewpoints (none for frontier
  // strategies): SCEAM's predictions without its completion's frontiers.
  std::optional<double> viewpoint_goal_error_mean_m;
  double path_repetition = 0.0;
  std::optional<double> oracle_tour_m;
  std::optional<double> oracle_ratio;
  double trajectory_rms_error_m = 0.0;  // corrected poses against the true ones
  double final_position_error_m = 0.0;
  bool completed = false;  // the strategy said explored
  std::string stop_reason;
  std::string stop_message;
};

// `truth_viewpoints`: DetectViewpoints of the complete plan (the viewpoint issue's).
// `explorable`: ExplorableCells for this world, start, map resolution and options.explorable
// when the caller keeps it between runs (it is the costliest metric); computed otherwise.
RunMetrics ComputeRunMetrics(const World& world, const RunRecord& record,
                             const PlanningGrid& final_map,
                             const std::vector<Point2>& truth_viewpoints,
                             const RunMetricsOptions& options = {},
                             const std::vector<std::uint8_t>* explorable = nullptr);

}  // namespace sceam
