#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "sceam/mapping/mapper.hpp"
#include "sceam/server/floor_plan_decoder.hpp"
#include "sceam/server/metrics.hpp"
#include "sceam/server/scan_codec.hpp"
#include "sceam/server/session_config.hpp"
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
class Session {
 public:
  Session(SessionInfo info, SessionConfig config, SessionJournal& journal, Metrics& metrics);

  const SessionInfo& info() const { return info_; }
  const SessionConfig& config() const { return config_; }

  // After Close() (the session was deleted) every mutation is a 404; Close waits for the
  // mutation in progress, so that nothing is journaled for a deleted session.
  void Close();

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

 private:
  struct ScanRecord {
    std::uint64_t seq;
    std::uint64_t revision;
  };

  void ResetLocked();
  void RequireOpenLocked() const;
  void ApplyFloorPlanLocked(MultiPolygon regions);
  Result<ScanOutcome> ApplyScanLocked(const OdometryScan& input);
  std::uint64_t RevisionLocked() const { return mapper_->revision() + floor_plans_; }
  MapSource SourceLocked() const;
  PolygonView PolygonsLocked();
  void RequireGridLocked() const;
  // Plans which scans are new; fills `acks` for retries. Throws 409 for a seq that goes
  // backwards (in the request, or against the session).
  std::vector<bool> PlanBatchLocked(std::vector<ScanRequest>& scans,
                                    std::vector<ScanAck>& acks) const;
  std::size_t ReplayLocked();

  const SessionInfo info_;
  const SessionConfig config_;
  SessionJournal& journal_;
  Metrics& metrics_;

  mutable std::mutex mutex_;
  bool closed_ = false;
  std::unique_ptr<Mapper> mapper_;
  std::vector<ScanRecord> scans_;  // seq strictly increasing; index = trajectory index
  std::shared_ptr<const MultiPolygon> floor_plan_;
  std::uint64_t floor_plans_ = 0;
  std::shared_ptr<const MultiPolygon> scan_polygons_;  // mapper's polygons at...
  std::uint64_t scan_polygons_revision_ = 0;           // ...this mapper revision
  ViewpointCache viewpoints_;
};

}  // namespace sceam::server
