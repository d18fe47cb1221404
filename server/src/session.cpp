#include "sceam/server/session.hpp"
#include "session_support.hpp"

#include <algorithm>
#include <chrono>
#include <utility>

#include "sceam/server/api_error.hpp"
#include "sceam/server/geometry_codec.hpp"

namespace sceam::server {
namespace {

using session_support::Clock;
using session_support::Pack;
using session_support::SecondsSince;

JournalPose PoseOf(const OdometryScan& input, const ScanOutcome& outcome) {
  return {input.scan.seq, {input.scan.stamp_s, outcome.pose, outcome.status}, outcome.revision};
}

nlohmann::json EncodeOutcome(const ScanOutcome& outcome) {
  return {{"pose", EncodePose(outcome.pose)},
          {"status", ToString(outcome.status)},
          {"revision", outcome.revision}};
}

}  // namespace

const char* ToString(MapSource source) {
  switch (source) {
    case MapSource::kNone:
      return "none";
    case MapSource::kFloorPlan:
      return "floor_plan";
    case MapSource::kScans:
      return "scans";
  }
  return "none";
}

Session::Session(SessionInfo info, SessionConfig config, SessionJournal& journal, Metrics& metrics)
    : info_(std::move(info)),
      config_(std::move(config)),
      journal_(journal),
      metrics_(metrics),
      mapper_(std::make_unique<Mapper>(config_.mapping)) {}

void Session::ResetLocked() {
  mapper_ = std::make_unique<Mapper>(config_.mapping);
  last_seq_.reset();
  floor_plan_.reset();
  floor_plans_ = 0;
  scan_polygons_.reset();
  strategy_state_ = StrategyState{};
  ++state_version_;
  plans_ = 0;
  last_plan_.reset();
}

void Session::Close() {
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
  }
  events_.Close();
}

void Session::Delete() {
  {
    std::lock_guard lock(mutex_);
    RequireOpenLocked();
    try {
      journal_.DeleteSession(info_.id);
    } catch (const std::exception& error) {
      throw ApiError::Unavailable(std::string("the session could not be deleted: ") + error.what());
    }
    closed_ = true;
  }
  events_.Close();
}

void Session::JournalLocked(JournalEntry entry) {
  const auto start = Clock::now();
  try {
    journal_.Append(info_.id, {&entry, 1});
  } catch (const std::exception& error) {
    // A full disk or a failing device: nothing was applied yet, so the client may retry.
    throw ApiError::Unavailable(std::string("the change could not be stored: ") + error.what());
  }
  metrics_.ObserveStage("journal_commit", SecondsSince(start));
}

void Session::PublishRevisionLocked(const char* cause) {
  events_.Publish("revision", {{"revision", RevisionLocked()},
                               {"cause", cause},
                               {"scan_count", mapper_->scan_count()},
                               {"map_source", ToString(SourceLocked())}});
}

void Session::RequireOpenLocked() const {
  if (closed_) {
    throw ApiError(404, "not-found", "Not found", "session '" + info_.id + "' was deleted", "id");
  }
}

void Session::ApplyFloorPlanLocked(MultiPolygon regions) {
  floor_plan_ = std::make_shared<const MultiPolygon>(std::move(regions));
  ++floor_plans_;
}

Result<ScanOutcome> Session::ApplyScanLocked(const OdometryScan& input) {
  const auto start = Clock::now();
  const std::uint64_t floor_plans = floor_plans_;
  Result<ScanOutcome> outcome = mapper_->AddScan(input);
  if (outcome) {
    outcome->revision += floor_plans;
    last_seq_ = input.scan.seq;
    mapper_->KeepRecentPoses(kPosesInMemory);
  }
  metrics_.ObserveStage("scan_mapping", SecondsSince(start));
  return outcome;
}

std::size_t Session::Replay() {
  std::lock_guard lock(mutex_);
  // A database from before the poses table (schema 2) has none for its scans yet. Both
  // are written in one transaction since, so a session has all its poses or none.
  const bool fill_in_poses = journal_.PoseCount(info_.id) == 0;
  std::vector<JournalPose> poses;
  const std::size_t mismatches = ReplayLocked(fill_in_poses ? &poses : nullptr);
  if (!poses.empty()) journal_.ReplacePoses(info_.id, poses);
  return mismatches;
}

std::size_t Session::ReplayLocked(std::vector<JournalPose>* poses) {
  ResetLocked();
  std::size_t mismatches = 0;
  journal_.ForEachEntry(info_.id, [&](const JournalEntry& entry) {
    const nlohmann::json payload = nlohmann::json::from_msgpack(entry.payload);
    if (entry.kind == JournalEntry::Kind::kFloorPlan) {
      ApplyFloorPlanLocked(DecodeMultiPolygon(payload.at("geometry")));
      return;
    }
    if (entry.kind == JournalEntry::Kind::kPlan) {
      // The recorded memory, not a new decision: replaying is as fast as reading. The
      // decision united the queued keyframes; so does its replay.
      if (mapper_->scan_count() > 0) mapper_->Polygons();
      const nlohmann::json outcome = nlohmann::json::from_msgpack(entry.outcome);
      strategy_state_ = DecodeStrategyState(JsonReader(outcome.at("state"), "journal.state"));
      ++state_version_;
      plans_ = payload.at("plan_id").get<std::uint64_t>();
      return;
    }
    if (entry.kind == JournalEntry::Kind::kGoalResult) {
      const GoalResult result = DecodeStoredGoalResult(JsonReader(payload, "journal"));
      strategy_state_.Report(result.goal_id, result.position, result.reached);
      ++state_version_;
      const nlohmann::json outcome = nlohmann::json::from_msgpack(entry.outcome);
      if (EncodeStrategyState(strategy_state_) != outcome.at("state")) ++mismatches;
      return;
    }
    const ScanRequest request = DecodeScan(JsonReader(payload, "journal"), config_.mapping.limits);
    const Result<ScanOutcome> outcome = ApplyScanLocked(request.input);
    if (!outcome || EncodeOutcome(*outcome) != nlohmann::json::from_msgpack(entry.outcome)) {
      ++mismatches;
    }
    if (outcome && poses) poses->push_back(PoseOf(request.input, *outcome));
  });
  metrics_.AddReplayMismatches(mismatches);
  return mismatches;
}

FloorPlanResult Session::PutFloorPlan(FloorPlanUpload upload) {
  std::lock_guard lock(mutex_);
  RequireOpenLocked();
  JournalEntry entry;
  entry.kind = JournalEntry::Kind::kFloorPlan;
  entry.payload =
      Pack({{"format", upload.format}, {"geometry", EncodeMultiPolygon(upload.regions)}});
  entry.outcome = Pack({{"revision", RevisionLocked() + 1}});
  JournalLocked(std::move(entry));
  FloorPlanResult result{RevisionLocked() + 1,        upload.format,        upload.regions.size(),
                         VertexCount(upload.regions), Area(upload.regions), Bounds(upload.regions)};
  ApplyFloorPlanLocked(std::move(upload.regions));
  PublishRevisionLocked("floor_plan");
  return result;
}

std::vector<bool> Session::PlanBatchLocked(std::vector<ScanRequest>& scans,
                                           std::vector<ScanAck>& acks) const {
  std::vector<bool> is_new(scans.size(), false);
  std::optional<std::uint64_t> last = last_seq_;
  for (std::size_t i = 0; i < scans.size(); ++i) {
    LaserScan& scan = scans[i].input.scan;
    if (!scans[i].has_seq) scan.seq = last ? *last + 1 : 0;
    if (!last || scan.seq > *last) {
      is_new[i] = true;
      last = scan.seq;
      continue;
    }
    std::optional<JournalPose> applied;
    try {
      applied = journal_.FindPose(info_.id, scan.seq);
    } catch (const std::exception& error) {
      throw ApiError::Unavailable(std::string("the scan's acknowledgement could not be read: ") +
                                  error.what());
    }
    if (!applied) {
      throw ApiError::Conflict("seq-backwards",
                               std::to_string(scan.seq) + " is not above the last seq (" +
                                   std::to_string(*last) + ") and was never applied",
                               scans[i].path.empty() ? "seq" : scans[i].path + ".seq");
    }
    acks[i] = {scan.seq, applied->pose.pose, applied->pose.status, applied->revision, true};
  }
  return is_new;
}

ScanBatchResult Session::AddScans(std::vector<ScanRequest> scans) {
  std::lock_guard lock(mutex_);
  RequireOpenLocked();
  std::vector<ScanAck> acks(scans.size());
  const std::vector<bool> is_new = PlanBatchLocked(scans, acks);
  std::vector<JournalEntry> entries;
  for (std::size_t i = 0; i < scans.size(); ++i) {
    if (!is_new[i]) continue;
    const Result<ScanOutcome> outcome = ApplyScanLocked(scans[i].input);
    if (!outcome) {
      if (!entries.empty()) ReplayLocked();  // undo the batch's earlier scans
      throw ApiError::FromInputError(outcome.error(), scans[i].path);
    }
    acks[i] = {scans[i].input.scan.seq, outcome->pose, outcome->status, outcome->revision, false};
    entries.push_back({JournalEntry::Kind::kScan, scans[i].input.scan.seq,
                       Pack(EncodeScan(scans[i].input)), Pack(EncodeOutcome(*outcome)),
                       PoseOf(scans[i].input, *outcome)});
  }
  if (!entries.empty()) {
    const auto start = Clock::now();
    try {
      journal_.Append(info_.id, entries);
    } catch (const std::exception& error) {
      ReplayLocked();
      throw ApiError::Unavailable(std::string("the scans could not be stored: ") + error.what());
    }
    metrics_.ObserveStage("journal_commit", SecondsSince(start));
    metrics_.AddScansIngested(entries.size());
    PublishRevisionLocked("scans");
  }
  return {std::move(acks), entries.size(), RevisionLocked()};
}

}  // namespace sceam::server
