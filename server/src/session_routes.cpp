// Sessions and what mutates them: create, list, read, delete, floor plans, scans.

#include "sceam/server/api_routes.hpp"
#include "sceam/server/floor_plan_decoder.hpp"
#include "sceam/server/json_reader.hpp"
#include "sceam/server/response_codec.hpp"
#include "sceam/server/scan_codec.hpp"

namespace sceam::server {

void AddSessionRoutes(RouteTable& routes, ApiServices& services) {
  SessionStore& store = services.store;

  routes.Add("POST", "/v1/sessions", Access::kWrite, [&](RequestContext& context) {
    CreateSessionRequest request =
        DecodeCreateSession(context.JsonText(true), services.max_grid_cells);
    const auto session = store.Create(std::move(request.name), std::move(request.config));
    context.response().set_header("Location", "/v1/sessions/" + session->info().id);
    context.Json(201, EncodeSessionDetail(session->Summary(), session->config()));
  });

  routes.Add("GET", "/v1/sessions", Access::kRead, [&](RequestContext& context) {
    nlohmann::json sessions = nlohmann::json::array();
    for (const auto& session : store.List()) sessions.push_back(EncodeSummary(session->Summary()));
    context.Json(200, {{"sessions", std::move(sessions)}});
  });

  routes.Add("GET", "/v1/sessions/{id}", Access::kRead, [&](RequestContext& context) {
    const auto session = store.Find(context.PathParam(1));
    context.Json(200, EncodeSessionDetail(session->Summary(), session->config()));
  });

  routes.Add("DELETE", "/v1/sessions/{id}", Access::kWrite, [&](RequestContext& context) {
    store.Delete(context.PathParam(1));
    context.response().status = 204;
  });

  routes.Add("PUT", "/v1/sessions/{id}/floorplan", Access::kWrite, [&](RequestContext& context) {
    const auto session = store.Find(context.PathParam(1));
    FloorPlanUpload upload = DecodeFloorPlan(context.Body());
    context.Json(200, EncodeFloorPlanResult(session->PutFloorPlan(std::move(upload))));
  });

  routes.Add("POST", "/v1/sessions/{id}/scans", Access::kWrite, [&](RequestContext& context) {
    const auto session = store.Find(context.PathParam(1));
    const nlohmann::json body = ParseJsonBody(context.JsonText());
    std::vector<ScanRequest> scans =
        DecodeScanBatch(JsonReader(body, ""), session->config().mapping.limits);
    context.Json(200, EncodeScanBatch(session->AddScans(std::move(scans))));
  });
}

}  // namespace sceam::server
