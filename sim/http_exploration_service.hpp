#pragma once

// The service contract over REST: every call of ExplorationService is one request to a
// live sceamd (scans, occupancy, polygon, plan, goal result), in one session that the
// constructor creates with the experiment's complete config. The daemon's session makes
// the same core calls as InProcessExplorationService, and every value crosses the wire in
// its exact form, so that a seed gives the same maps, goals and metrics either way.

#include <memory>
#include <optional>
#include <string>

#include "experiment.hpp"
#include "sceam/simulation/exploration_service.hpp"

namespace httplib {
class Client;
}

namespace sceam::sim {

class HttpExplorationService : public ExplorationService {
 public:
  // `url` is the daemon's base ("http://127.0.0.1:8080"); `token` its bearer token, if
  // any. A failure to create the session is reported by every later call.
  HttpExplorationService(const std::string& url, const std::string& token,
                         const ExperimentSettings& settings, const std::string& name);
  ~HttpExplorationService() override;

  Result<ScanOutcome> AddScan(const OdometryScan& scan) override;
  Result<PlanningGrid> Occupancy() override;
  Result<MultiPolygon> Polygons() override;
  Result<Plan> RequestPlan(const Pose2& robot) override;
  Result<Valid> ReportGoal(const GoalReport& report) override;

  // The session's id on the daemon; empty when it could not be created.
  const std::string& session_id() const { return session_id_; }

 private:
  struct Reply;
  Reply Send(const char* method, const std::string& path, const std::string& body, bool retry);

  std::string url_;
  std::unique_ptr<httplib::Client> client_;
  std::string session_id_;
  std::optional<InputError> error_;  // the session could not be created
};

// make_service for ExperimentSettings: every run in its own session on the daemon.
std::function<std::unique_ptr<ExplorationService>(const ExperimentSettings&)> HttpServiceFactory(
    std::string url, std::string token, std::string name);

}  // namespace sceam::sim
