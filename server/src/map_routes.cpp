// Read routes of a session's maps: polygon, occupancy grid, trajectory, viewpoints, mesh.

#include <sstream>

#include "sceam/io/grey_image.hpp"
#include "sceam/server/api_error.hpp"
#include "sceam/server/api_routes.hpp"
#include "sceam/server/image_encoding.hpp"
#include "sceam/server/mesh_codec.hpp"
#include "sceam/server/plan_codec.hpp"
#include "sceam/server/response_codec.hpp"

namespace sceam::server {
namespace {

std::string Number(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

// The map_server YAML's values, for clients that take the image alone.
void SetMapHeaders(RequestContext& context, const MapServerView& view, const Session& session) {
  const OccupancyGridOptions& grid = session.config().mapping.grid;
  httplib::Response& response = context.response();
  response.set_header("X-Revision", std::to_string(view.revision));
  response.set_header("X-Map-Resolution", Number(view.resolution_m));
  response.set_header("X-Map-Origin",
                      Number(view.origin.x()) + "," + Number(view.origin.y()) + ",0");
  response.set_header("X-Map-Width", std::to_string(view.width));
  response.set_header("X-Map-Height", std::to_string(view.height));
  response.set_header("X-Map-Occupied-Thresh", Number(grid.occupied_threshold));
  response.set_header("X-Map-Free-Thresh", Number(grid.free_threshold));
  response.set_header("X-Map-Negate", "0");
}

void SendOccupancy(RequestContext& context, Session& session, const std::string& format) {
  if (format == "json") {
    const OccupancyView view = session.Occupancy();
    context.response().set_header("X-Revision", std::to_string(view.revision));
    context.Send(200, EncodeOccupancyJson(view), "application/json");
    return;
  }
  const MapServerView view = session.MapServer();
  SetMapHeaders(context, view, session);
  if (format == "pgm") {
    context.Send(200, view.files.pgm, "image/x-portable-graymap");
  } else if (format == "png") {
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(view.files.pgm.data());
    Result<GreyImage> image = DecodeGreyImage({bytes, view.files.pgm.size()});
    if (!image) throw std::runtime_error("own PGM did not decode: " + image.error().ToString());
    context.Send(200, EncodePng(*image), "image/png");
  } else {
    context.response().set_header("Content-Disposition",
                                  "attachment; filename=\"" + session.info().id + "-map.zip\"");
    context.Send(200, EncodeZip({{"map.pgm", view.files.pgm}, {"map.yaml", view.files.yaml}}),
                 "application/zip");
  }
}

// ?strategy= names one of the presets; empty takes the session's.
std::optional<StrategyPreset> StrategyParam(const RequestContext& context) {
  const std::string name = context.request().get_param_value("strategy");
  if (name.empty()) return std::nullopt;
  const std::optional<StrategyPreset> preset = ParseStrategyName(name);
  if (!preset) {
    throw ApiError::BadRequest("strategy", "'" + name +
                                               "' is not one of: sceam, isceam, nearest_frontier, "
                                               "information_greedy, hybrid25, hybrid50, hybrid75");
  }
  return preset;
}

nlohmann::json EncodeUnvisited(const UnvisitedView& view) {
  nlohmann::json viewpoints = nlohmann::json::array();
  for (const Point2& point : view.remaining)
    viewpoints.push_back({{"x", point.x()}, {"y", point.y()}});
  nlohmann::json candidates = nlohmann::json::array();
  for (const Point2& point : view.candidates) candidates.push_back({point.x(), point.y()});
  return {{"revision", view.revision},
          {"strategy", view.strategy},
          {"viewpoints", std::move(viewpoints)},
          {"candidates", std::move(candidates)},
          {"search_radius_m", view.search_radius_m},
          {"done", view.done},
          {"status", view.status},
          {"plan_id", view.plan_id ? nlohmann::json(*view.plan_id) : nlohmann::json()}};
}

}  // namespace

void AddMapRoutes(RouteTable& routes, ApiServices& services) {
  SessionStore& store = services.store;

  routes.Add("GET", "/v1/sessions/{id}/polygon", Access::kRead, [&](RequestContext& context) {
    const auto session = store.Find(context.PathParam(1));
    context.Send(200, EncodePolygonFeature(session->Polygons()).dump(), "application/geo+json");
  });

  routes.Add("GET", "/v1/sessions/{id}/occupancy", Access::kRead, [&](RequestContext& context) {
    const auto session = store.Find(context.PathParam(1));
    SendOccupancy(context, *session,
                  context.QueryChoice("format", {"json", "pgm", "png", "zip"}, "json"));
  });

  routes.Add("GET", "/v1/sessions/{id}/trajectory", Access::kRead, [&](RequestContext& context) {
    const auto session = store.Find(context.PathParam(1));
    context.Json(200, EncodeTrajectory(session->TrajectoryPoses()));
  });

  routes.Add("GET", "/v1/sessions/{id}/viewpoints", Access::kRead, [&](RequestContext& context) {
    const auto session = store.Find(context.PathParam(1));
    if (context.request().has_param("strategy")) {
      // The unvisited set depends on the strategy's memory too: no ETag.
      context.Json(200, EncodeUnvisited(session->Unvisited(StrategyParam(context))));
      return;
    }
    if (context.NotModified("viewpoints-r" + std::to_string(session->Revision()))) return;
    const ViewpointView view = session->Viewpoints();
    context.NotModified("viewpoints-r" + std::to_string(view.revision));
    context.Json(200, EncodeViewpoints(view));
  });

  routes.Add("GET", "/v1/sessions/{id}/mesh", Access::kRead, [&](RequestContext& context) {
    const auto session = store.Find(context.PathParam(1));
    const std::string layer =
        context.QueryChoice("layer", {"visibility", "informative", "combined"}, "visibility");
    const std::string format = context.QueryChoice("format", {"json", "bin", "ply"}, "json");
    const std::string tag = "mesh-" + layer + "-" + format + "-r";
    if (context.NotModified(tag + std::to_string(session->Revision()))) return;
    const MeshLayerView view = session->MeshLayer(layer);
    context.NotModified(tag + std::to_string(view.revision));
    const Mesh& mesh = *view.mesh;
    EncodedMesh encoded = format == "json"  ? EncodeMeshJson(mesh, layer, view.revision)
                          : format == "bin" ? EncodeMeshBinary(mesh, layer, view.revision)
                                            : EncodeMeshPly(mesh, layer, view.revision);
    for (const auto& [name, value] : encoded.headers) context.response().set_header(name, value);
    context.Send(200, std::move(encoded.body), encoded.content_type);
  });
}

}  // namespace sceam::server
