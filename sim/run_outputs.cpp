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

MapServerFiles TraversabilityMapServer(const TraversabilityGrid& grid,
                                       std::string_view image_file_name) {
  MapServerImage image{.width = grid.width(),
                       .height = grid.height(),
                       .resolution_m = grid.resolution(),
                       .origin = grid.origin()};
  image.greys.reserve(static_cast<std::size_t>(grid.width()) * grid.height());
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      const GridCoord cell{x, y};
      image.greys.push_back(grid.IsTraversable(cell) ? 254 : grid.IsOccupied(cell) ? 0 : 205);
    }
  }
  return ToMapServer(image, image_file_name);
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
  const MapServerFiles map = ToMapServer(result.final_map, "map.pgm");
  const MapServerFiles traversable =
      TraversabilityMapServer(TraversabilityGrid(result.final_map, planning), "traversable.pgm");
  const std::pair<std::string, std::string> files[] = {
      {"metrics.json", ExperimentToJson(plan, result).dump(2) + "\n"},
      {"trajectory.csv", TrajectoryCsv(result.record)},
      {"map.pgm", map.pgm},
      {"map.yaml", map.yaml},
      {"traversable.pgm", traversable.pgm},
      {"traversable.yaml", traversable.yaml},
      {"polygons.geojson", PolygonsGeoJson(result.final_polygons)},
  };
  for (const auto& [name, text] : files) {
    const Result<Valid> written = WriteTextFile((root / name).string(), text);
    if (!written) return written;
  }
  return Valid{};
}

}  // namespace sceam::sim
