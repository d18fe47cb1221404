#pragma once

// The files of one run in a directory: metrics.json, trajectory.csv (true, odometry and
// corrected poses per scan), the final occupancy grid as a map_server pair (map.pgm +
// map.yaml), the grid the robot plans on made from it (traversable.pgm + .yaml: 254 where
// the robot's centre may go, 0 walls, 205 unknown or within its radius of a wall; what
// to look at when a run ends with no reachable goal) and the final polygon map
// (polygons.geojson). The render issue adds its PNGs beside these, from the same
// ExperimentResult.

#include <string>
#include <string_view>

#include "experiment.hpp"
#include "sceam/common/result.hpp"
#include "sceam/grid/map_server_export.hpp"
#include "sceam/planning/path_planning_options.hpp"
#include "sceam/planning/traversability_grid.hpp"

namespace sceam::sim {

// Creates the directory when missing. Names the file on failure. `planning` is the
// robot's, for traversable.pgm.
Result<Valid> WriteRunOutputs(const std::string& directory, const ExperimentPlan& plan,
                              const ExperimentResult& result, const PathPlanningOptions& planning);

// The text of each file, for tests and for writers elsewhere.
std::string TrajectoryCsv(const RunRecord& record);
MapServerFiles TraversabilityMapServer(const TraversabilityGrid& grid,
                                       std::string_view image_file_name);
std::string PolygonsGeoJson(const MultiPolygon& polygons);

// Writes text to path; an InputError naming the path when it cannot.
Result<Valid> WriteTextFile(const std::string& path, const std::string& text);

}  // namespace sceam::sim
