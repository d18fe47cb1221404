#include "http_exploration_service.hpp"

#include <utility>

#include "sceam/server/geometry_codec.hpp"
#include "sceam/server/httplib.hpp"
#include "sceam/server/json_reader.hpp"
#include "sceam/server/plan_codec.hpp"
#include "sceam/server/scan_codec.hpp"
#include "sceam/server/session_config.hpp"
#include "session_settings.hpp"

namespace sceam::sim {
namespace {

// A decision on a large map can take long; a scan or a map fetch is quick.
constexpr int kReadTimeoutS = 600;

MatchStatus ParseMatchStatus(const std::string& name) {
  const std::optional<MatchStatus> status = MatchStatusFromString(name);
  if (!status) throw std::runtime_error("unknown match status '" + name + "'");
  return *status;
}

nlohmann::json SessionBody(const ExperimentSettings& settings, const std::string& name) {
  return {{"name", name}, {"config", server::EncodeSessionConfig(SessionConfigOf(settings))}};
}

}  // namespace

struct HttpExplorationService::Reply {
  std::optional<InputError> error;
  nlohmann::json json;
};

HttpExplorationService::HttpExplorationService(const std::string& url, const std::string& token,
                                               const ExperimentSettings& settings,
                                               const std::string& name)
    : url_(url) {
  while (!url_.empty() && url_.back() == '/') url_.pop_back();
  client_ = std::make_unique<httplib::Client>(url_);
  if (!client_->is_valid()) {
    error_ = InputError{"--server", "'" + url + "' is not an http:// URL"};
    return;
  }
  client_->set_keep_alive(true);
  client_->set_tcp_nodelay(true);
  client_->set_connection_timeout(10, 0);
  client_->set_read_timeout(kReadTimeoutS, 0);
  client_->set_write_timeout(60, 0);
  if (!token.empty()) client_->set_bearer_token_auth(token.c_str());
  Reply reply = Send("POST", "/v1/sessions", SessionBody(settings, name).dump(), false);
  if (reply.error) {
    error_ = reply.error;
    return;
  }
  session_id_ = reply.json.at("id").get<std::string>();
}

HttpExplorationService::~HttpExplorationService() = default;

HttpExplorationService::Reply HttpExplorationService::Send(const char* method,
                                                           const std::string& path,
                                                           const std::string& body, bool retry) {
  Reply reply;
  for (int attempt = 0; attempt < (retry ? 2 : 1); ++attempt) {
    httplib::Result result = std::string(method) == "GET"
                                 ? client_->Get(path.c_str())
                                 : client_->Post(path.c_str(), body, "application/json");
    if (!result) {
      reply.error = InputError{"--server", std::string(method) + " " + url_ + path + ": " +
                                               httplib::to_string(result.error())};
      continue;  // a keep-alive connection the daemon closed: once more on a new one
    }
    if (result->status >= 300) {
      std::string detail = result->body;
      try {
        const nlohmann::json problem = nlohmann::json::parse(result->body);
        detail = problem.value("detail", detail);
        if (problem.contains("field")) detail = problem["field"].get<std::string>() + ": " + detail;
      } catch (const std::exception&) {
      }
      reply.error = InputError{"--server", std::string(method) + " " + path + " answered " +
                                               std::to_string(result->status) + ": " + detail};
      return reply;
    }
    try {
      reply.json = nlohmann::json::parse(result->body);
      reply.error.reset();
    } catch (const std::exception& error) {
      reply.error = InputError{"--server", path + ": not JSON: " + error.what()};
    }
    return reply;
  }
  return reply;
}

Result<ScanOutcome> HttpExplorationService::AddScan(const OdometryScan& scan) {
  if (error_) return *error_;
  // A scan carries its seq, so a retry is acknowledged, not applied twice.
  Reply reply =
      Send("POST", "/v1/sessions/" + session_id_ + "/scans", server::EncodeScan(scan).dump(), true);
  if (reply.error) return *reply.error;
  try {
    const nlohmann::json& ack = reply.json.at("scans").at(0);
    ScanOutcome outcome;
    outcome.applied = !ack.at("duplicate").get<bool>();
    outcome.pose = server::DecodePose(server::JsonReader(ack.at("pose"), "pose"));
    outcome.status = ParseMatchStatus(ack.at("match").get<std::string>());
    outcome.revision = ack.at("revision").get<std::uint64_t>();
    return outcome;
  } catch (const std::exception& error) {
    return InputError{"--server", std::string("scan acknowledgement: ") + error.what()};
  }
}

Result<PlanningGrid> HttpExplorationService::Occupancy() {
  if (error_) return *error_;
  Reply reply = Send("GET", "/v1/sessions/" + session_id_ + "/occupancy?format=json", {}, true);
  if (reply.error) return *reply.error;
  try {
    const nlohmann::json& info = reply.json.at("info");
    PlanningGrid grid;
    grid.resolution_m = info.at("resolution").get<double>();
    grid.width = info.at("width").get<int>();
    grid.height = info.at("height").get<int>();
    const nlohmann::json& origin = info.at("origin").at("position");
    grid.origin = {origin.at("x").get<double>(), origin.at("y").get<double>()};
    const nlohmann::json& data = reply.json.at("data");
    grid.values.reserve(data.size());
    for (const nlohmann::json& value : data) grid.values.push_back(value.get<std::int8_t>());
    if (grid.values.size() != static_cast<std::size_t>(grid.width) * grid.height) {
      return InputError{"--server", "occupancy: data does not match width x height"};
    }
    return grid;
  } catch (const std::exception& error) {
    return InputError{"--server", std::string("occupancy: ") + error.what()};
  }
}

Result<MultiPolygon> HttpExplorationService::Polygons() {
  if (error_) return *error_;
  Reply reply = Send("GET", "/v1/sessions/" + session_id_ + "/polygon", {}, true);
  if (reply.error) return *reply.error;
  try {
    return server::DecodeMultiPolygon(reply.json.at("geometry"));
  } catch (const std::exception& error) {
    return InputError{"--server", std::string("polygon: ") + error.what()};
  }
}

Result<Plan> HttpExplorationService::RequestPlan(const Pose2& robot) {
  if (error_) return *error_;
  // Not retried: a plan changes the strategy's memory.
  Reply reply = Send("POST", "/v1/sessions/" + session_id_ + "/plan",
                     server::EncodePlanRequest({std::nullopt, robot}).dump(), false);
  if (reply.error) return *reply.error;
  try {
    return server::DecodeIssuedPlan(reply.json).plan;
  } catch (const std::exception& error) {
    return InputError{"--server", std::string("plan: ") + error.what()};
  }
}

Result<Valid> HttpExplorationService::ReportGoal(const GoalReport& report) {
  if (error_) return *error_;
  server::GoalResult result;
  result.goal_id = report.goal_id;
  result.outcome = std::string(ToString(report.outcome));
  result.reached = report.outcome == GoalOutcome::kReached;
  result.reason = report.reason.empty() && !result.reached ? "unspecified" : report.reason;
  result.position = report.position;
  nlohmann::json body = server::EncodeGoalResult(result);
  body.erase("goal_id");
  Reply reply =
      Send("POST",
           "/v1/sessions/" + session_id_ + "/goals/" + std::to_string(report.goal_id) + "/result",
           body.dump(), false);
  if (reply.error) return *reply.error;
  return Valid{};
}

std::function<std::unique_ptr<ExplorationService>(const ExperimentSettings&)> HttpServiceFactory(
    std::string url, std::string token, std::string name) {
  return [url = std::move(url), token = std::move(token),
          name = std::move(name)](const ExperimentSettings& settings) {
    return std::make_unique<HttpExplorationService>(url, token, settings, name);
  };
}

}  // namespace sceam::sim
