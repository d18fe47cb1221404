#pragma once

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <string_view>

#include "sceam/server/event_streams.hpp"
#include "sceam/server/metrics.hpp"
#include "sceam/server/route_table.hpp"
#include "sceam/server/session_store.hpp"

namespace sceam::server {

// What the route handlers work with.
struct ApiServices {
  SessionStore& store;
  Metrics& metrics;
  std::size_t max_grid_cells;
  std::filesystem::path web_root;  // GET / serves its index.html when there is one
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
  EventStreams* streams = nullptr;  // GET .../events; set by the daemon
  std::chrono::milliseconds stream_heartbeat{15'000};
};

// The v1 routes, grouped by what they touch (each group in its own file).
void AddSessionRoutes(RouteTable& routes, ApiServices& services);
void AddMapRoutes(RouteTable& routes, ApiServices& services);
void AddSystemRoutes(RouteTable& routes, ApiServices& services);
void AddRenderRoutes(RouteTable& routes, ApiServices& services);
void AddDecisionRoutes(RouteTable& routes, ApiServices& services);
// Event streams, export and import.
void AddTransferRoutes(RouteTable& routes, ApiServices& services);

// api/openapi.yaml, built into the binary.
std::string_view OpenApiDocument();

}  // namespace sceam::server
