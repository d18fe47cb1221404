// PNG renders of a session: the mesh as a lit height field and the map from above, each
// cached per revision and parameters and served with an ETag.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>

#include "sceam/exploration/plan.hpp"
#include "sceam/render/map_view.hpp"
#include "sceam/render/mesh_view.hpp"
#include "sceam/render/png_encoder.hpp"
#include "sceam/server/api_error.hpp"
#include "sceam/server/api_routes.hpp"
#include "sceam/server/render_cache.hpp"

namespace sceam::server {
namespace {

// Flat colours compress well at zlib's fastest level, which is several times quicker.
constexpr int kPngCompression = 1;
constexpr std::size_t kCacheBytes = 64u << 20;

// The renderer is created on first use (so that a daemon without OSMesa still serves
// everything else) and shared: it serialises renders itself.
class RenderStation {
 public:
  OffscreenRenderer& Renderer() {
    std::lock_guard lock(mutex_);
    if (!renderer_) renderer_ = std::make_unique<OffscreenRenderer>();
    return *renderer_;
  }
  RenderCache& cache() { return cache_; }

 private:
  std::mutex mutex_;
  std::unique_ptr<OffscreenRenderer> renderer_;
  RenderCache cache_{kCacheBytes};
};

// Query fields as the API names them, for core's option names.
std::string QueryField(const std::string& option_field) {
  if (option_field == "width_px") return "width";
  if (option_field == "height_px") return "height";
  if (option_field == "azimuth_deg") return "azimuth";
  if (option_field == "elevation_deg") return "elevation";
  return option_field;
}

int QueryInt(const httplib::Request& request, const std::string& name, int fallback) {
  if (!request.has_param(name)) return fallback;
  const std::string text = request.get_param_value(name);
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) {
    throw ApiError::BadRequest(
        name, "query parameter " + name + " must be an integer, got '" + text + "'");
  }
  return value;
}

double QueryNumber(const httplib::Request& request, const std::string& name, double fallback) {
  if (!request.has_param(name)) return fallback;
  const std::string text = request.get_param_value(name);
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value)) {
    throw ApiError::BadRequest(name,
                               "query parameter " + name + " must be a number, got '" + text + "'");
  }
  return value;
}

template <typename Options>
Options Checked(const Result<Options>& options) {
  if (!options) {
    throw ApiError::Unprocessable(
        QueryField(options.error().field),
        QueryField(options.error().field) + " " + options.error().message);
  }
  return *options;
}

std::string Number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

PlanningGrid ToPlanningGrid(OccupancyView view) {
  return {view.resolution_m, view.origin, view.width, view.height, std::move(view.data)};
}

// The layer's mesh: visibility from the viewpoint cache, iSCEAM's informative and
// combined meshes from the session's own cache (409 when they cannot exist yet).
std::shared_ptr<const Mesh> LayerMesh(Session& session, const ViewpointView& view,
                                      const std::string& layer) {
  if (layer == "visibility") return {view.result, &view.result->mesh};
  return session.MeshLayer(layer).mesh;
}

// The goals are the last plan's, in the order it issued them, so that the picture shows
// what the robot was sent to do rather than a decision nobody asked for.
MapScene SessionMapScene(Session& session, const IssuedPlan* last_plan) {
  MapScene scene;
  const SessionSummary summary = session.Summary();
  scene.robot = summary.pose;
  const PolygonView polygons = session.Polygons();
  scene.outline = *polygons.polygons;
  const TrajectoryView trajectory = session.TrajectoryPoses();
  for (const TrajectoryPose& pose : trajectory.poses) {
    scene.trajectory.push_back(pose.pose.Translation());
  }
  scene.trajectory_nodes = trajectory.nodes;
  if (summary.scan_count > 0) scene.grid = ToPlanningGrid(session.Occupancy());
  if (!scene.outline.empty()) scene.viewpoints = session.Viewpoints().result->viewpoints;
  if (last_plan) {
    for (const PlannedGoal& goal : last_plan->plan.goals) scene.goals.push_back(goal.position);
  }
  return scene;
}

void SendPng(RequestContext& context, const RenderCache::Bytes& png, std::uint64_t revision) {
  context.response().set_header("X-Revision", std::to_string(revision));
  context.response().set_header("Cache-Control", "no-cache");
  context.Send(200, *png, "image/png");
}

void SendMesh(RequestContext& context, Session& session, RenderStation& station) {
  const httplib::Request& request = context.request();
  const std::string layer =
      context.QueryChoice("layer", {"visibility", "informative", "combined"}, "visibility");
  const MeshViewOptions defaults;
  const MeshViewOptions options = Checked(Validated(
      MeshViewOptions{.width_px = QueryInt(request, "width", defaults.width_px),
                      .height_px = QueryInt(request, "height", defaults.height_px),
                      .azimuth_deg = QueryNumber(request, "azimuth", defaults.azimuth_deg),
                      .elevation_deg = QueryNumber(request, "elevation", defaults.elevation_deg)}));
  auto tag = [&](std::uint64_t revision) {
    return "render-mesh-" + session.info().id + "-r" + std::to_string(revision) + "-" + layer +
           "-" + std::to_string(options.width_px) + "x" + std::to_string(options.height_px) + "-a" +
           Number(options.azimuth_deg) + "-e" + Number(options.elevation_deg);
  };
  // Cheap first: a client that has the current revision's picture gets its 304 at once.
  if (context.NotModified(tag(session.Revision()))) return;
  const ViewpointView view = session.Viewpoints();
  if (context.NotModified(tag(view.revision))) return;
  const std::string key = session.info().created_at + tag(view.revision);
  RenderCache::Bytes png = station.cache().Find(key);
  if (!png) {
    const std::shared_ptr<const Mesh> mesh = LayerMesh(session, view, layer);
    const RgbImage image = *RenderMeshView(station.Renderer(), *mesh, view.result->prepared,
                                           view.result->viewpoints, options);
    png = std::make_shared<const std::string>(EncodePng(image, kPngCompression));
    station.cache().Put(key, png);
  }
  SendPng(context, png, view.revision);
}

void SendMap(RequestContext& context, Session& session, RenderStation& station) {
  const httplib::Request& request = context.request();
  const MapViewOptions defaults;
  const int width = QueryInt(request, "width", defaults.width_px);
  const int height = QueryInt(request, "height", defaults.height_px);
  // Small pictures keep a margin in proportion.
  const int margin = std::clamp(std::min(width, height) / 8, 0, defaults.margin_px);
  const MapViewOptions options = Checked(
      Validated(MapViewOptions{.width_px = width, .height_px = height, .margin_px = margin}));
  const std::uint64_t revision = session.Revision();
  // A new plan at the same revision moves the goals: the plan is part of the picture's name.
  const std::shared_ptr<const IssuedPlan> last_plan = session.LastPlan();
  const std::string tag = "render-map-" + session.info().id + "-r" + std::to_string(revision) +
                          "-p" + std::to_string(last_plan ? last_plan->plan_id : 0) + "-" +
                          std::to_string(options.width_px) + "x" +
                          std::to_string(options.height_px);
  if (context.NotModified(tag)) return;
  const std::string key = session.info().created_at + tag;
  RenderCache::Bytes png = station.cache().Find(key);
  if (!png) {
    const RgbImage image =
        *RenderMapView(station.Renderer(), SessionMapScene(session, last_plan.get()), options);
    png = std::make_shared<const std::string>(EncodePng(image, kPngCompression));
    station.cache().Put(key, png);
  }
  SendPng(context, png, revision);
}

}  // namespace

void AddRenderRoutes(RouteTable& routes, ApiServices& services) {
  SessionStore& store = services.store;
  auto station = std::make_shared<RenderStation>();
  routes.Add("GET", "/v1/sessions/{id}/render/mesh.png", Access::kRead,
             [&store, station](RequestContext& context) {
               SendMesh(context, *store.Find(context.PathParam(1)), *station);
             });
  routes.Add("GET", "/v1/sessions/{id}/render/map.png", Access::kRead,
             [&store, station](RequestContext& context) {
               SendMap(context, *store.Find(context.PathParam(1)), *station);
             });
}

}  // namespace sceam::server
