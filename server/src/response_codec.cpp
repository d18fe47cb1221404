#include "sceam/server/response_codec.hpp"

#include "sceam/server/api_error.hpp"
#include "sceam/server/geometry_codec.hpp"
#include "sceam/server/json_reader.hpp"

namespace sceam::server {

CreateSessionRequest DecodeCreateSession(const std::string& body, std::size_t max_grid_cells) {
  CreateSessionRequest request;
  if (body.empty()) {
    request.config = DecodeSessionConfig(nullptr, max_grid_cells);
    return request;
  }
  const nlohmann::json document = ParseJsonBody(body);
  JsonReader root(document, "");
  root.OnlyKeys({"name", "config"});
  if (auto name = root.Optional("name")) {
    request.name = name->String();
    if (request.name.size() > 200) throw ApiError::Unprocessable("name", "longer than 200 bytes");
  }
  const auto config = root.Optional("config");
  request.config = DecodeSessionConfig(config ? &*config : nullptr, max_grid_cells);
  return request;
}

nlohmann::json EncodeSummary(const SessionSummary& summary) {
  return {{"id", summary.info.id},
          {"name", summary.info.name},
          {"created_at", summary.info.created_at},
          {"revision", summary.revision},
          {"status", summary.scan_count > 0   ? "mapping"
                     : summary.has_floor_plan ? "floor_plan"
                                              : "empty"},
          {"map_source", ToString(summary.map_source)},
          {"scan_count", summary.scan_count},
          {"last_seq", summary.last_seq ? nlohmann::json(*summary.last_seq) : nlohmann::json()},
          {"rejected_matches", summary.rejected_matches},
          {"free_area_m2", summary.free_area_m2},
          {"trajectory_length_m", summary.trajectory_length_m},
          {"pose", summary.pose ? EncodePose(*summary.pose) : nlohmann::json()}};
}

nlohmann::json EncodeSessionDetail(const SessionSummary& summary, const SessionConfig& config) {
  nlohmann::json detail = EncodeSummary(summary);
  detail["config"] = EncodeSessionConfig(config);
  return detail;
}

nlohmann::json EncodeScanBatch(const ScanBatchResult& result) {
  nlohmann::json scans = nlohmann::json::array();
  for (const ScanAck& ack : result.scans) {
    scans.push_back({{"seq", ack.seq},
                     {"pose", EncodePose(ack.pose)},
                     {"match", ToString(ack.status)},
                     {"revision", ack.revision},
                     {"duplicate", ack.duplicate}});
  }
  return {{"revision", result.revision},
          {"applied", result.applied},
          {"duplicates", result.scans.size() - result.applied},
          {"scans", std::move(scans)}};
}

nlohmann::json EncodeFloorPlanResult(const FloorPlanResult& result) {
  return {{"revision", result.revision}, {"format", result.format},
          {"regions", result.regions},   {"vertices", result.vertices},
          {"area_m2", result.area_m2},   {"bounds", EncodeBounds(result.bounds)}};
}

nlohmann::json EncodePolygonFeature(const PolygonView& view) {
  return {{"type", "Feature"},
          {"geometry", EncodeMultiPolygon(*view.polygons)},
          {"properties",
           {{"revision", view.revision},
            {"source", ToString(view.source)},
            {"area_m2", Area(*view.polygons)},
            {"vertices", VertexCount(*view.polygons)}}}};
}

std::string EncodeOccupancyJson(const OccupancyView& view) {
  const nlohmann::json info = {
      {"resolution", view.resolution_m},
      {"width", view.width},
      {"height", view.height},
      {"origin",
       {{"position", {{"x", view.origin.x()}, {"y", view.origin.y()}, {"z", 0.0}}},
        {"orientation", {{"x", 0.0}, {"y", 0.0}, {"z", 0.0}, {"w", 1.0}}}}}};
  // The data array is written by hand: a million cells through nlohmann::json would cost
  // a million heap nodes.
  std::string out =
      "{\"revision\":" + std::to_string(view.revision) + ",\"info\":" + info.dump() + ",\"data\":[";
  out.reserve(out.size() + view.data.size() * 3 + 2);
  for (std::size_t i = 0; i < view.data.size(); ++i) {
    if (i > 0) out += ',';
    out += std::to_string(static_cast<int>(view.data[i]));
  }
  out += "]}";
  return out;
}

nlohmann::json EncodeTrajectory(const TrajectoryView& view) {
  nlohmann::json poses = nlohmann::json::array();
  for (std::size_t i = 0; i < view.poses.size(); ++i) {
    const TrajectoryPose& pose = view.poses[i];
    poses.push_back({{"seq", view.seqs[i]},
                     {"stamp", pose.stamp_s},
                     {"x", pose.pose.x},
                     {"y", pose.pose.y},
                     {"theta", pose.pose.theta},
                     {"match", ToString(pose.status)}});
  }
  nlohmann::json nodes = nlohmann::json::array();
  for (const Point2& node : view.nodes) nodes.push_back(EncodePoint(node));
  return {{"revision", view.revision},
          {"length_m", view.length_m},
          {"poses", std::move(poses)},
          {"nodes", std::move(nodes)}};
}

nlohmann::json EncodeViewpoints(const ViewpointView& view) {
  const ViewpointResult& result = *view.result;
  nlohmann::json viewpoints = nlohmann::json::array();
  for (std::size_t i = 0; i < result.viewpoints.size(); ++i) {
    viewpoints.push_back({{"x", result.viewpoints[i].x()},
                          {"y", result.viewpoints[i].y()},
                          {"value", i < result.peak_values.size() ? result.peak_values[i] : 0.0}});
  }
  return {{"revision", view.revision},
          {"source", ToString(view.source)},
          {"viewpoints", std::move(viewpoints)},
          {"training_samples", result.training.points.size()},
          {"mesh",
           {{"width", result.mesh.grid.width},
            {"height", result.mesh.grid.height},
            {"bounds", EncodeBounds(result.mesh.grid.box)}}},
          {"compute_ms", view.compute_ms}};
}

}  // namespace sceam::server
