#pragma once

// A session as JSON lines, for bug reports and replays: a "session" line (name and the
// complete config), then every journaled change in order ("floor_plan", "scan", "plan",
// "goal_result"; a plan and a goal result carry the strategy's memory after them), then
// an "end" line with the revision reached. Importing applies the lines through the same
// code as the live routes, so the new session reaches the same revision, maps and
// memory, and hence makes the same next plan.

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

#include "sceam/server/session.hpp"
#include "sceam/server/session_store.hpp"

namespace sceam::server {

inline constexpr const char* kExportFormat = "sceam-session";
inline constexpr int kExportVersion = 1;

std::string ExportSession(Session& session);

// A new session from export lines; any bad line is a 4xx naming it ("lines[7].ranges")
// and leaves no session behind.
std::shared_ptr<Session> ImportSession(SessionStore& store, std::string_view lines,
                                       std::size_t max_grid_cells);

}  // namespace sceam::server
