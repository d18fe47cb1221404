#include "run_outputs.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "metrics_json.hpp"

namespace sceam::sim {
namespace {

nlohmann::json RingCoordinates(const Ring& ring) {
  nlohmann::json points = nlohmann::json::array();
  for (const Point2& point : ring) points.push_back({point.x(), point.y()});
  if (!ring.empty()) points.push_back({ring.front().x(), ring.front().y()});  // GeoJSON closes
  return points;
}

// A binary PGM of a grid whose row 0 is at the bottom, first row on top as map_server
// reads it; pixel(x, y) gives each cell's grey.
template <class Pixel>
std::string TopDownPgm(int width, int height, Pixel pixel) {
  std::string pgm = "P5\n" + std::to_string(width) + " " + std::to_string(height) + "\n255\n";
  for (int y = height - 1; y >= 0; --y) {
    for (int x = 0; x < width; ++x) pgm.push_back(static_cast<char>(pixel(x, y)));
  }
  return pgm;
}

}  // namespace

Result<Valid> WriteTextFile(const std::string& path, const std::string& text) {
  std::ofstream file(path, std::ios::binary);
  file << text;
  if (!file) return InputError{path, "cannot be written"};
  return Valid{};
}

std::string TrajectoryCsv(const RunRecord& record) {
  std::ostringstream csv;
  csv << "stamp_s,true_x,true_y,true_theta,odom_x,odom_y,odom_theta,est_x,est_y,est_theta\n";
  char line[256];
  for (const RunSample& sample : record.samples) {
    std::snprintf(line, sizeof line, "%.3f,%.4f,%.4f,%.5f,%.4f,%.4f,%.5f,%.4f,%.4f,%.5f\n",
                  sample.stamp_s, sample.true_pose.x, sample.true_pose.y, sample.true_pose.theta,
                  sample.odometry.x, sample.odometry.y, sample.odometry.theta, sample.estimate.x,
                  sample.estimate.y, sample.estimate.theta);
    csv << line;
  }
  return csv.str();
}

std::string PlanningGridPgm(const PlanningGrid& grid) {
  // map_saver's trinary convention: 0 occupied, 254 free, 205 unknown.
  const CellThresholds thresholds;
  return TopDownPgm(grid.width, grid.height, [&](int x, int y) {
    const std::int8_t value = grid.values[grid.Index({x, y})];
    return CellThresholds::IsUnknown(value) ? 205
           : thresholds.IsOccupied(value)   ? 0
           : value < 20                     ? 254
                                            : 205;
  });
}

std::string MapServerYaml(const std::string& image_file, double resolution_m,
                          const Point2& origin) {
  std::ostringstream yaml;
  yaml << "image: " << image_file << "\nresolution: " << resolution_m << "\norigin: [" << origin.x()
       << ", " << origin.y() << ", 0.0]\nnegate: 0\n"
       << "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  return yaml.str();
}

std::string PlanningGridYaml(const PlanningGrid& grid, const std::string& image_file) {
  return MapServerYaml(image_file, grid.resolution_m, grid.origin);
}

std::string TraversabilityPgm(const TraversabilityGrid& grid) {
  return TopDownPgm(grid.width(), grid.height(), [&](int x, int y) {
    const GridCoord cell{x, y};
    return grid.IsTraversable(cell) ? 254 : grid.IsOccupied(cell) ? 0 : 205;
  });
}

std::string PolygonsGeoJson(const MultiPolygon& polygons) {
  nlohmann::json coordinates = nlohmann::json::array();
  for (const Polygon& polygon : polygons) {
    nlohmann::json rings = nlohmann::json::array({RingCoordinates(polygon.outer)});
    for (const Ring& hole : polygon.holes) rings.push_back(RingCoordinates(hole));
    coordinates.push_back(rings);
  }
  return nlohmann::json{{"type", "MultiPolygon"}, {"coordinates", coordinates}}.dump() + "\n";
}

Result<Valid> WriteRunOutputs(const std::string& directory, const ExperimentPlan& plan,
                              const ExperimentResult& result, const PathPlanningOptions& planning) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) return InputError{directory, "cannot be created: " + error.message()};
  const std::filesystem::path root(directory);
  const TraversabilityGrid traversable(result.final_map, planning);
  const std::pair<std::string, std::string> files[] = {
      {"metrics.json", ExperimentToJson(plan, result).dump(2) + "\n"},
      {"trajectory.csv", TrajectoryCsv(result.record)},
      {"map.pgm", PlanningGridPgm(result.final_map)},
      {"map.yaml", PlanningGridYaml(result.final_map, "map.pgm")},
      {"traversable.pgm", TraversabilityPgm(traversable)},
      {"traversable.yaml",
       MapServerYaml("traversable.pgm", traversable.resolution(), traversable.origin())},
      {"polygons.geojson", PolygonsGeoJson(result.final_polygons)},
  };
  for (const auto& [name, text] : files) {
    const Result<Valid> written = WriteTextFile((root / name).string(), text);
    if (!written) return written;
  }
  return Valid{};
}

}  // namespace sceam::sim
