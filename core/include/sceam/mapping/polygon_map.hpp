#pragma once

// The method's polygonMapping: the free space seen from each keyframe (the polygon of the
// scan's returns, closed through the sensor for fans short of a full turn) is simplified
// by Douglas-Peucker (gamma), shrunk by the negative buffer (beta) and united into the
// map, which is simplified again. Holes survive: an obstacle seen from all sides stays out.
//
// Cost: an update is one Clipper union of the map's V vertices with the new piece's v
// (an O((V + v) log(V + v)) sweep plus its intersections), then a Douglas-Peucker pass.
// On the shared logs (maps of 900-2400 vertices) one keyframe costs about 1.5 ms of CPU
// (bench/mapping_benchmark.cpp, BM_PolygonUnionSequential). Keyframes queue up and are
// united when the polygons are first asked for, pairwise as a balanced tree, so a scan
// stream pays nothing until someone plans (or the queue is full) and a whole log's catch-up
// costs 0.1-0.3 s.
// Revisits cannot grow V without bound: Douglas-Peucker after each union removes the
// sub-gamma teeth that re-observed walls add (tested over repeated laps).

#include <cstddef>
#include <limits>
#include <vector>

#include "sceam/geometry/polygon.hpp"
#include "sceam/geometry/pose2.hpp"
#include "sceam/scan/laser_scan.hpp"

namespace sceam {

struct PolygonMapOptions {
  double keyframe_translation_m = 0.5;
  double keyframe_rotation_rad = 0.5;
  double simplify_tolerance_m = 0.04;  // gamma
  double buffer_m = -0.25;             // beta
  // Returns farther than this are pulled in to it (their free space is still free).
  double max_range_m = std::numeric_limits<double>::infinity();
  // A stream nobody reads would queue keyframes (a 720-beam ring is 11.5 KB) without end;
  // at this many they are united on the spot. A decision every 60 s of driving stays below.
  std::size_t max_pending_keyframes = 128;
};

class PolygonMap {
 public:
  explicit PolygonMap(const PolygonMapOptions& options = {});

  // Queues the scan when the sensor moved or turned enough since the last keyframe, and
  // unites the queue when it is full. Returns whether the scan became a keyframe.
  bool AddScan(const LaserScan& scan, const Pose2& sensor_pose);
  // Unites every queued keyframe into the map, then returns it.
  const MultiPolygon& Polygons();
  // Replaces the map (a floor plan) and drops queued keyframes.
  void Reset(MultiPolygon polygons);

  std::size_t pending_keyframes() const { return pending_.size(); }
  std::size_t keyframe_count() const { return keyframe_count_; }

 private:
  PolygonMapOptions options_;
  MultiPolygon map_;
  std::vector<Ring> pending_;
  bool has_keyframe_ = false;
  Pose2 last_keyframe_pose_;
  std::size_t keyframe_count_ = 0;
};

// The free space a scan saw, as an open ring in the map frame (no-return beams skipped).
Ring ScanPolygon(const LaserScan& scan, const Pose2& sensor_pose, double max_range_m);

// One update step on its own: simplify, buffer and unite `pieces` into `map`, simplify.
MultiPolygon UniteScanPolygons(const MultiPolygon& map, const std::vector<Ring>& scans,
                               const PolygonMapOptions& options);

}  // namespace sceam
