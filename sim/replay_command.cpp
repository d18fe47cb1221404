// sceam-sim replay: a CARMEN log through the mapping pipeline, in-process.
//   sceam-sim replay --carmen LOG --out DIR [--no-icp] [--drift-seed N]
// Writes DIR/map.pgm + map.yaml, polygon.geojson and trajectory.csv; prints one JSON line.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "sceam/grid/map_server_export.hpp"
#include "sceam/io/carmen_log.hpp"
#include "sceam/mapping/carmen_replay.hpp"

namespace sceam::sim {
namespace {

struct ReplayArguments {
  std::string carmen;
  std::string out;
  bool no_icp = false;
  std::optional<std::uint64_t> drift_seed;
};

[[noreturn]] void Fail(const std::string& message) {
  std::cerr << "sceam-sim replay: " << message << "\n";
  throw CLI::RuntimeError(2);
}

std::string ReadText(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) Fail("cannot read " + path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

void WriteText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream file(path, std::ios::binary);
  file << text;
  if (!file) Fail("cannot write " + path.string());
}

nlohmann::json GeoJson(const MultiPolygon& polygons) {
  auto ring_json = [](const Ring& ring) {
    nlohmann::json coordinates = nlohmann::json::array();
    for (const Point2& p : ring) coordinates.push_back({p.x(), p.y()});
    if (!ring.empty()) coordinates.push_back({ring.front().x(), ring.front().y()});
    return coordinates;
  };
  nlohmann::json coordinates = nlohmann::json::array();
  for (const Polygon& polygon : polygons) {
    nlohmann::json rings = nlohmann::json::array({ring_json(polygon.outer)});
    for (const Ring& hole : polygon.holes) rings.push_back(ring_json(hole));
    coordinates.push_back(std::move(rings));
  }
  return {{"type", "MultiPolygon"}, {"coordinates", std::move(coordinates)}};
}

std::string TrajectoryCsv(const Trajectory& trajectory) {
  std::ostringstream csv;
  csv.precision(10);
  csv << "stamp,x,y,theta,status\n";
  for (const TrajectoryPose& pose : trajectory.poses()) {
    csv << pose.stamp_s << "," << pose.pose.x << "," << pose.pose.y << "," << pose.pose.theta << ","
        << ToString(pose.status) << "\n";
  }
  return csv.str();
}

void Run(const ReplayArguments& arguments) {
  const CarmenLog log = ParseCarmenLog(ReadText(arguments.carmen));
  // Bad lines are reported and skipped; the rest of the log is still used.
  for (const CarmenLineError& error : log.errors) {
    std::cerr << arguments.carmen << ": " << error.ToString() << "\n";
  }
  if (log.scans.empty()) Fail(arguments.carmen + ": no laser scans in the log");
  std::error_code error;
  std::filesystem::create_directories(arguments.out, error);
  if (error) Fail("cannot create " + arguments.out + ": " + error.message());

  MapperOptions options;
  options.sensor_offset = CarmenSensorOffset(log);
  options.use_scan_matching = !arguments.no_icp;
  Mapper mapper(options);
  std::optional<OdometryDriftOptions> drift;
  if (arguments.drift_seed) drift = OdometryDriftOptions{.seed = *arguments.drift_seed};
  const auto start = std::chrono::steady_clock::now();
  const CarmenReplayResult result = ReplayCarmenLog(log, mapper, drift);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const CarmenLineError& refused : result.errors) {
    std::cerr << arguments.carmen << ": " << refused.ToString() << "\n";
  }
  const auto polygon_start = std::chrono::steady_clock::now();
  const MultiPolygon& polygons = mapper.Polygons();
  const double polygon_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - polygon_start)
          .count();

  const std::filesystem::path out(arguments.out);
  const MapServerFiles map = ToMapServer(mapper.grid(), "map.pgm");
  WriteText(out / "map.pgm", map.pgm);
  WriteText(out / "map.yaml", map.yaml);
  WriteText(out / "polygon.geojson", GeoJson(polygons).dump() + "\n");
  WriteText(out / "trajectory.csv", TrajectoryCsv(mapper.trajectory()));

  std::vector<Pose2> poses;
  for (const TrajectoryPose& pose : mapper.trajectory().poses()) poses.push_back(pose.pose);
  nlohmann::json summary = {
      {"scans", mapper.scan_count()},
      {"scans_per_second",
       seconds > 0.0 ? static_cast<double>(mapper.scan_count()) / seconds : 0.0},
      {"rejected_matches", mapper.rejected_matches()},
      {"bad_lines", log.errors.size()},
      {"refused_scans", result.errors.size()},
      {"trajectory_length_m", mapper.trajectory().LengthM()},
      {"free_area_m2", mapper.grid().FreeAreaM2()},
      {"polygon_vertices", VertexCount(polygons)},
      {"polygon_ms", polygon_ms},
      // Against the log's own poses: an error for SLAM-corrected logs, the distance from
      // raw odometry for raw ones.
      {"rms_vs_log_m", RmsPositionError(poses, result.reference)},
  };
  std::cout << summary.dump() << std::endl;
}

}  // namespace

void AddReplayCommand(CLI::App& app) {
  auto arguments = std::make_shared<ReplayArguments>();
  CLI::App* command =
      app.add_subcommand("replay", "Replay a CARMEN laser log through the mapping pipeline");
  command->add_option("--carmen", arguments->carmen, "CARMEN log (FLASER/RLASER/ROBOTLASER1)")
      ->required();
  command
      ->add_option("--out", arguments->out,
                   "Directory for map.pgm/yaml, polygon.geojson, "
                   "trajectory.csv")
      ->required();
  command->add_flag("--no-icp", arguments->no_icp, "Use the odometry poses as they are");
  command->add_option("--drift-seed", arguments->drift_seed,
                      "Perturb the odometry with the benchmark's seeded drift");
  command->callback([arguments] { Run(*arguments); });
}

}  // namespace sceam::sim
