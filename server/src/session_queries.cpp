// Session's read side: copies of its maps taken under the lock.

#include <chrono>

#include "sceam/server/api_error.hpp"
#include "sceam/server/session.hpp"

namespace sceam::server {

StrategyOptions Session::StrategyOptionsFor(MapSource source) const {
  return source == MapSource::kScans ? ForScanPolygons(config_.Strategy()) : config_.Strategy();
}

MapSource Session::SourceLocked() const {
  if (floor_plan_) return MapSource::kFloorPlan;
  if (mapper_->scan_count() > 0) return MapSource::kScans;
  return MapSource::kNone;
}

SessionSummary Session::Summary() const {
  std::lock_guard lock(mutex_);
  SessionSummary summary;
  summary.info = info_;
  summary.revision = RevisionLocked();
  summary.scan_count = mapper_->scan_count();
  summary.rejected_matches = mapper_->rejected_matches();
  summary.trajectory_length_m = mapper_->trajectory().LengthM();
  summary.map_source = SourceLocked();
  summary.has_floor_plan = floor_plan_ != nullptr;
  if (summary.scan_count > 0) {
    summary.free_area_m2 = mapper_->grid().FreeAreaM2();
    summary.pose = mapper_->trajectory().poses().back().pose;
    summary.last_seq = last_seq_;
  } else if (floor_plan_) {
    summary.free_area_m2 = Area(*floor_plan_);
  }
  return summary;
}

std::uint64_t Session::Revision() const {
  std::lock_guard lock(mutex_);
  return RevisionLocked();
}

PolygonView Session::PolygonsLocked() {
  const MapSource source = SourceLocked();
  if (source == MapSource::kFloorPlan) return {RevisionLocked(), source, floor_plan_};
  if (source == MapSource::kScans) {
    if (!scan_polygons_ || scan_polygons_revision_ != mapper_->revision()) {
      const auto start = std::chrono::steady_clock::now();
      // On a copy: when keyframes are united changes the map that results, so only
      // decisions unite them (FlushPolygonsLocked), at the points InProcessExplorationService
      // does. A read of revision r equals what a decision at r unites.
      PolygonMap preview = mapper_->polygon_map();
      scan_polygons_ = std::make_shared<const MultiPolygon>(preview.Polygons());
      scan_polygons_revision_ = mapper_->revision();
      metrics_.ObserveStage(
          "polygon_update",
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    return {RevisionLocked(), source, scan_polygons_};
  }
  return {RevisionLocked(), source, std::make_shared<const MultiPolygon>()};
}

PolygonView Session::Polygons() {
  std::lock_guard lock(mutex_);
  return PolygonsLocked();
}

void Session::RequireGridLocked() const {
  if (mapper_->scan_count() == 0) {
    throw ApiError::Conflict("no-grid",
                             "the session has no occupancy grid yet: POST scans first (floor "
                             "plans are not rasterised into the grid)");
  }
}

OccupancyView Session::Occupancy() const {
  std::lock_guard lock(mutex_);
  RequireGridLocked();
  const OccupancyGrid& grid = mapper_->grid();
  return {RevisionLocked(),  grid.width(),   grid.height(),
          grid.resolution(), grid.OriginM(), grid.RosValues()};
}

MapServerView Session::MapServer() const {
  std::lock_guard lock(mutex_);
  RequireGridLocked();
  const OccupancyGrid& grid = mapper_->grid();
  return {RevisionLocked(),  ToMapServer(grid, "map.pgm"),
          grid.width(),      grid.height(),
          grid.resolution(), grid.OriginM()};
}

TrajectoryView Session::TrajectoryPoses() const {
  std::lock_guard lock(mutex_);
  TrajectoryView view;
  view.revision = RevisionLocked();
  view.seqs.reserve(mapper_->scan_count());
  view.poses.reserve(mapper_->scan_count());
  try {
    journal_.ForEachPose(info_.id, [&](const JournalPose& pose) {
      view.seqs.push_back(pose.seq);
      view.poses.push_back(pose.pose);
    });
  } catch (const std::exception& error) {
    throw ApiError::Unavailable(std::string("the trajectory could not be read: ") + error.what());
  }
  view.nodes = mapper_->trajectory().nodes();
  view.length_m = mapper_->trajectory().LengthM();
  return view;
}

ViewpointView Session::Viewpoints() {
  const PolygonView polygons = Polygons();
  if (polygons.polygons->empty()) {
    throw ApiError::Conflict("no-map",
                             "the session has no polygon map yet: PUT a floor plan or POST scans");
  }
  ViewpointCache::Result result = viewpoints_.Get(polygons.revision, [&] {
    const auto start = std::chrono::steady_clock::now();
    ViewpointCache::Computed computed{
        DetectViewpoints(*polygons.polygons, StrategyOptionsFor(polygons.source).viewpoints), 0.0};
    computed.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    metrics_.ObserveStage("viewpoints", computed.seconds);
    return computed;
  });
  return {polygons.revision, polygons.source,
          std::shared_ptr<const ViewpointResult>(result, &result->result), result->seconds * 1e3};
}

}  // namespace sceam::server
