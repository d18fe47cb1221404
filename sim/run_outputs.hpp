#pragma once

// The files of one run in a directory: metrics.json, trajectory.csv (true, odometry and
// corrected poses per scan), the final occupancy grid as a map_server pair (map.pgm +
// map.yaml) and the final polygon map (polygons.geojson). The render issue adds its PNGs
// beside these, from the same ExperimentResult.

#include <string>

#include "experiment.hpp"
#include "sceam/common/result.hpp"

namespace sceam::sim {

// Creates the directory when missing. Names the file on failure.
Result<Valid> WriteRunOutputs(const std::string& directory, const ExperimentPlan& plan,
                              const ExperimentResult& result);

// The text of each file, for tests and for writers elsewhere.
std::string TrajectoryCsv(const RunRecord& record);
std::string PlanningGridPgm(const PlanningGrid& grid);
std::string PlanningGridYaml(const PlanningGrid& grid, const std::string& image_file);
std::string PolygonsGeoJson(const MultiPolygon& polygons);

// Writes text to path; an InputError naming the path when it cannot.
Result<Valid> WriteTextFile(const std::string& path, const std::string& text);

}  // namespace sceam::sim
