// The daemon's own routes: health, metrics, the API contract, the web page.

#include <fstream>
#include <sstream>

#include "sceam/server/api_routes.hpp"

namespace sceam::server {
namespace {

constexpr const char* kPlaceholderPage = R"html(<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>sceamd</title></head>
<body><h1>sceamd</h1><p>The web page is not installed. The API is described at
<a href="/v1/openapi.yaml">/v1/openapi.yaml</a>.</p></body></html>
)html";

}  // namespace

void AddSystemRoutes(RouteTable& routes, ApiServices& services) {
  routes.Add("GET", "/healthz", Access::kRead, [&](RequestContext& context) {
    const double uptime_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - services.started).count();
    context.Json(200,
                 {{"status", "ok"}, {"sessions", services.store.size()}, {"uptime_s", uptime_s}});
  });

  routes.Add("GET", "/metrics", Access::kRead, [&](RequestContext& context) {
    context.Send(200, services.metrics.RenderPrometheus(), "text/plain; version=0.0.4");
  });

  routes.Add("GET", "/v1/openapi.yaml", Access::kRead, [](RequestContext& context) {
    context.Send(200, std::string(OpenApiDocument()), "application/yaml");
  });

  // Reached only when the web root has no index.html (httplib serves files first).
  routes.Add("GET", "/", Access::kRead, [&](RequestContext& context) {
    std::ifstream index(services.web_root / "index.html", std::ios::binary);
    if (!index) {
      context.Send(200, kPlaceholderPage, "text/html");
      return;
    }
    std::ostringstream page;
    page << index.rdbuf();
    context.Send(200, page.str(), "text/html");
  });
}

}  // namespace sceam::server
