#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "sceam/exploration/strategy_state.hpp"
#include "sceam/grid/planning_grid.hpp"
#include "sceam/mapping/mapper.hpp"
#include "sceam/server/floor_plan_decoder.hpp"
#include "sceam/server/metrics.hpp"
#include "sceam/server/plan_codec.hpp"
#include "sceam/server/scan_codec.hpp"
#include "sceam/server/session_config.hpp"
#include "sceam/server/session_events.hpp"
#include "sceam/server/session_journal.hpp"
#include "sceam/server/session_views.hpp"
#include "sceam/server/viewpoint_cache.hpp"

namespace sceam::server {

// One mapping session: core's Mapper fed by a scan stream, an optional floor plan, and
// the caches derived from them, guarded by one lock (independent sessions run in
// parallel). Every mutation is journaled before it is acknowledged; the journal's replay
// rebuilds exactly this state after a restart, and also undoes a batch that failed half
// way (a batch is applied whole or not at all).
//
// The polygon map is the floor plan when one was put (scans still update the grid and
// the trajectory), else the scans' polygon map. The revision counts every change of a map.
//
// Decisions run the session's strategy on a snapshot of its maps, outside the lock (scans
// keep flowing), and one at a time (decision_mutex_): the strategy's memory they update is
// journaled with each plan and goal result, so it is as durable as the scans. A decision
// makes exactly the core calls InProcessExplorationService makes, so a simulated run gives
// the same plans over REST as in process.
class Session {
 public:
  Session(SessionInfo info, SessionConfig config, SessionJournal& journal, Metrics& metrics);

  const SessionInfo& info() const { return info_; }
  const SessionConfig& config() const { return config_; }

  // After Close() (the session was deleted) every mutation is a 404; Close waits for the
  // mutation in progress, so that nothing is journaled for a deleted session.
  void Close();
  // Deletes the session's journal, then closes it, under the lock every mutation takes: no
  // write lands in between, and a delete the journal refuses (a full disk) is a 503 that
  // leaves the session open and whole. Throws the 404 when it was deleted already.
  void Delete();

  // Rebuilds the state from the journal; returns the entries whose replay disagreed with
  // the recorded outcome (expected: none).
  std::size_t Replay();

  FloorPlanResult PutFloorPlan(FloorPlanUpload upload);
  // Scans whose seq the session already applied are acknowledged again, unchanged; a seq
  // below the last applied one that was never applied is a 409. Any error rejects the
  // whole batch.
  ScanBatchResult AddScans(std::vector<ScanRequest> scans);

  SessionSummary Summary() const;
  std::uint64_t Revision() const;
  PolygonView Polygons();
  OccupancyView Occupancy() const;
  MapServerView MapServer() const;
  TrajectoryView TrajectoryPoses() const;
  // The visibility mesh and viewpoints of the current polygon map, cached per revision;
  // 409 when there is no map yet.
  ViewpointView Viewpoints();
  // iSCEAM's informative or combined mesh of the current revision (cached); 409 without
  // scans, or when the grid has no uncertain cell (informative).
  MeshLayerView MeshLayer(const std::string& layer);

  // The next decision, from the request's pose, else the last corrected one, else (a floor
  // plan without scans) the last plan's; 409 without a map or a pose.
  std::shared_ptr<const IssuedPlan> Decide(const PlanRequest& request);
  // Reached or failed: into the blacklist and the strategy's memory. A goal the last plan
  // did not issue needs its position (404 otherwise).
  GoalResultView ReportGoal(const GoalResult& result);
  // What `strategy` would still visit now (its memory left unchanged): the last plan's
  // remaining set when nothing changed since, else a decision on a copy of the memory.
  UnvisitedView Unvisited(std::optional<StrategyPreset> strategy);
  StrategyState State() const;
  // The plan Decide issued last since this process loaded the session; none before the
  // first. A replayed or imported journal has no last plan: it records a plan's goal ids
  // and memory, not where its goals were.
  std::shared_ptr<const IssuedPlan> LastPlan() const;

  // A plan line of an import: the plan's memory as it was recorded, journaled as a plan.
  void RestorePlan(const nlohmann::json& request, std::uint64_t plan_id, std::uint64_t revision,
                   const nlohmann::json& goals, StrategyState state);
  // The journal in order, as export lines: a plan's memory travels with it.
  void ForEachExportLine(const std::function<void(const nlohmann::json&)>& visit);

  SessionEvents& events() { return events_; }

 private:
  // The corrected poses kept in memory (the last one serves decisions and the summary);
  // the journal has every one.
  static constexpr std::size_t kPosesInMemory = 64;

  struct DecisionInputs {
    std::uint64_t revision = 0;
    MapSource source = MapSource::kNone;
    std::shared_ptr<const MultiPolygon> polygons;
    PlanningGrid grid;
    std::vector<Point2> nodes;
    Pose2 pose;
    StrategyState state;
    std::uint64_t state_version = 0;
  };

  void ResetLocked();
  // `flush`: a decision, which unites the queued keyframes into the mapper's polygon map.
  DecisionInputs DecisionInputsLocked(const std::optional<Pose2>& pose, bool flush);
  PlanningGrid GridLocked() const;
  void JournalLocked(JournalEntry entry);
  void PublishRevisionLocked(const char* cause);
  void RequireOpenLocked() const;
  void ApplyFloorPlanLocked(MultiPolygon regions);
  Result<ScanOutcome> ApplyScanLocked(const OdometryScan& input);
  std::uint64_t RevisionLocked() const { return mapper_->revision() + floor_plans_; }
  MapSource SourceLocked() const;
  // The config's strategy options for a polygon map from `source` (ForScanPolygons).
  StrategyOptions StrategyOptionsFor(MapSource source) const;
  PolygonView PolygonsLocked();
  void RequireGridLocked() const;
  // Plans which scans are new; fills `acks` for retries. Throws 409 for a seq that goes
  // backwards (in the request, or against the session).
  std::vector<bool> PlanBatchLocked(std::vector<ScanRequest>& scans,
                                    std::vector<ScanAck>& acks) const;
  // Fills `poses`, when given, with every scan's acknowledgement as replayed.
  std::size_t ReplayLocked(std::vector<JournalPose>* poses = nullptr);

  const SessionInfo info_;
  const SessionConfig config_;
  SessionJournal& journal_;
  Metrics& metrics_;

  mutable std::mutex mutex_;
  bool closed_ = false;
  std::unique_ptr<Mapper> mapper_;
  std::optional<std::uint64_t> last_seq_;
  std::shared_ptr<const MultiPolygon> floor_plan_;
  std::uint64_t floor_plans_ = 0;
  std::shared_ptr<const MultiPolygon> scan_polygons_;  // mapper's polygons at...
  std::uint64_t scan_polygons_revision_ = 0;           // ...this mapper revision
  ViewpointCache viewpoints_;

  std::mutex decision_mutex_;  // taken before mutex_, never after it
  StrategyState strategy_state_;
  std::uint64_t state_version_ = 0;  // counts changes of strategy_state_
  std::uint64_t plans_ = 0;
  std::shared_ptr<const IssuedPlan> last_plan_;
  std::uint64_t last_plan_state_version_ = 0;  // strategy_state_'s version right after it

  std::mutex layers_mutex_;
  std::shared_ptr<const MeshLayers> layers_;  // of the revision it names

  SessionEvents events_;
};

}  // namespace sceam::server
