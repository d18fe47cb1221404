#include "sceam/server/session_transfer.hpp"

#include <utility>
#include <vector>

#include "sceam/io/floor_plan_json.hpp"
#include "sceam/server/api_error.hpp"
#include "sceam/server/floor_plan_decoder.hpp"
#include "sceam/server/json_reader.hpp"
#include "sceam/server/plan_codec.hpp"

namespace sceam::server {
namespace {

constexpr std::size_t kMaxLines = 1'000'000;

struct Line {
  nlohmann::json json;
  std::string path;  // "lines[k]", k counting from 0 over the non-empty lines
};

std::vector<Line> SplitLines(std::string_view text) {
  std::vector<Line> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    start = end + 1;
    if (line.find_first_not_of(" \t") == std::string_view::npos) continue;
    if (lines.size() == kMaxLines) {
      throw ApiError::Unprocessable("lines", "more than 1000000 lines");
    }
    std::string path = "lines[" + std::to_string(lines.size()) + "]";
    nlohmann::json json = ParseJsonBody(line, path);
    if (!json.is_object()) JsonReader(json, path).ExpectObject();
    lines.push_back({std::move(json), std::move(path)});
  }
  if (lines.empty()) throw ApiError::BadRequest("body", "no lines; a session export expected");
  return lines;
}

std::string Type(const Line& line) {
  return JsonReader(line.json, line.path).Required("type").String();
}

// Applies the lines after the header; consecutive scans go in one batch.
class Importer {
 public:
  Importer(Session& session, const std::vector<Line>& lines) : session_(session), lines_(lines) {}

  void Run() {
    for (std::size_t i = 1; i < lines_.size(); ++i) {
      const Line& line = lines_[i];
      const std::string type = Type(line);
      if (type != "scan") Flush();
      if (ended_) throw ApiError::Unprocessable(line.path, "a line after the end line");
      if (type == "scan") {
        Scan(line);
      } else if (type == "floor_plan") {
        FloorPlan(line);
      } else if (type == "plan") {
        PlanLine(line);
      } else if (type == "goal_result") {
        session_.ReportGoal(DecodeStoredGoalResult(JsonReader(line.json, line.path)));
      } else if (type == "end") {
        End(line);
      } else {
        throw ApiError::Unprocessable(line.path + ".type", "unknown line type '" + type + "'");
      }
    }
    Flush();
  }

 private:
  void Scan(const Line& line) {
    nlohmann::json fields = line.json;
    fields.erase("type");
    scans_.push_back(DecodeScan(JsonReader(fields, line.path), session_.config().mapping.limits));
    if (scans_.size() == kMaxScansPerRequest) Flush();
  }

  void Flush() {
    if (scans_.empty()) return;
    session_.AddScans(std::move(scans_));
    scans_.clear();
  }

  void FloorPlan(const Line& line) {
    const JsonReader reader(line.json, line.path);
    reader.OnlyKeys({"type", "format", "geometry"});
    const JsonReader geometry = reader.Required("geometry");
    Result<sceam::FloorPlan> plan = ParseFloorPlanJson(geometry.json().dump());
    if (!plan) throw ApiError::FromInputError(plan.error(), geometry.path());
    CheckFloorPlanRegions(plan->regions, geometry.path());
    session_.PutFloorPlan({std::move(plan->regions), reader.Required("format").String()});
  }

  void PlanLine(const Line& line) {
    const JsonReader reader(line.json, line.path);
    reader.OnlyKeys({"type", "plan_id", "revision", "request", "goals", "state"});
    const JsonReader request = reader.Required("request");
    DecodePlanRequest(request);  // checks it
    const std::uint64_t revision = reader.Required("revision").Unsigned();
    if (revision != session_.Revision()) {
      throw ApiError::Unprocessable(reader.ChildPath("revision"),
                                    "the plan was made at revision " + std::to_string(revision) +
                                        ", the import is at " +
                                        std::to_string(session_.Revision()));
    }
    const JsonReader goals = reader.Required("goals");
    for (std::size_t i = 0; i < goals.ArraySize(); ++i) goals.Element(i).Unsigned();
    session_.RestorePlan(request.json(), reader.Required("plan_id").Unsigned(), revision,
                         goals.json(), DecodeStrategyState(reader.Required("state")));
  }

  void End(const Line& line) {
    const JsonReader reader(line.json, line.path);
    const std::uint64_t revision = reader.Required("revision").Unsigned();
    if (revision != session_.Revision()) {
      throw ApiError::Unprocessable(reader.ChildPath("revision"),
                                    "the export ended at revision " + std::to_string(revision) +
                                        ", the import reached " +
                                        std::to_string(session_.Revision()));
    }
    ended_ = true;
  }

  Session& session_;
  const std::vector<Line>& lines_;
  std::vector<ScanRequest> scans_;
  bool ended_ = false;
};

}  // namespace

void Session::ForEachExportLine(const std::function<void(const nlohmann::json&)>& visit) {
  // Both locks: no change can be journaled while the lines are read.
  std::lock_guard decision(decision_mutex_);
  std::lock_guard lock(mutex_);
  RequireOpenLocked();
  journal_.ForEachEntry(info_.id, [&](const JournalEntry& entry) {
    nlohmann::json line = nlohmann::json::from_msgpack(entry.payload);
    switch (entry.kind) {
      case JournalEntry::Kind::kFloorPlan:
        line["type"] = "floor_plan";
        break;
      case JournalEntry::Kind::kScan:
        line["type"] = "scan";
        break;
      case JournalEntry::Kind::kPlan: {
        const nlohmann::json outcome = nlohmann::json::from_msgpack(entry.outcome);
        line["type"] = "plan";
        line["revision"] = outcome.at("revision");
        line["goals"] = outcome.at("goals");
        line["state"] = outcome.at("state");
        break;
      }
      case JournalEntry::Kind::kGoalResult:
        line["type"] = "goal_result";
        line["state"] = nlohmann::json::from_msgpack(entry.outcome).at("state");
        break;
    }
    visit(line);
  });
  visit({{"type", "end"}, {"revision", RevisionLocked()}});
}

std::string ExportSession(Session& session) {
  std::string out;
  const SessionInfo& info = session.info();
  out += nlohmann::json{{"type", "session"},
                        {"format", kExportFormat},
                        {"version", kExportVersion},
                        {"id", info.id},
                        {"name", info.name},
                        {"created_at", info.created_at},
                        {"config", EncodeSessionConfig(session.config())}}
             .dump();
  out += '\n';
  session.ForEachExportLine([&](const nlohmann::json& line) {
    out += line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    out += '\n';
  });
  return out;
}

std::shared_ptr<Session> ImportSession(SessionStore& store, std::string_view text,
                                       std::size_t max_grid_cells) {
  const std::vector<Line> lines = SplitLines(text);
  const Line& header = lines.front();
  const JsonReader reader(header.json, header.path);
  const nlohmann::json& fields = header.json;
  if (!fields.contains("type") || fields["type"] != "session" || !fields.contains("format") ||
      fields["format"] != kExportFormat) {
    throw ApiError::Unprocessable(header.path, "the first line must be a sceam-session header");
  }
  reader.OnlyKeys({"type", "format", "version", "id", "name", "created_at", "config"});
  if (reader.Required("version").Integer() != kExportVersion) {
    throw ApiError::Unprocessable(reader.ChildPath("version"),
                                  "only version " + std::to_string(kExportVersion) + " is known");
  }
  const JsonReader config = reader.Required("config");
  std::string name = reader.Has("name") ? reader.Required("name").String() : "";
  if (name.size() > 200)
    throw ApiError::Unprocessable(reader.ChildPath("name"), "longer than 200 bytes");
  const auto session = store.Create(std::move(name), DecodeSessionConfig(&config, max_grid_cells));
  try {
    Importer(*session, lines).Run();
  } catch (...) {
    store.Delete(session->info().id);
    throw;
  }
  return session;
}

}  // namespace sceam::server
