#include "sceam/mapping/polygon_map.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sceam/polygon/douglas_peucker.hpp"
#include "sceam/polygon/polygon_ops.hpp"

namespace sceam {

Ring ScanPolygon(const LaserScan& scan, const Pose2& sensor_pose, double max_range_m) {
  Ring ring;
  ring.reserve(scan.ranges.size() + 1);
  const double span = scan.angle_increment_rad * static_cast<double>(scan.ranges.size());
  // A fan short of a full turn is closed through the sensor, which saw all of it.
  if (span < 2.0 * std::numbers::pi - 1e-6) ring.push_back(sensor_pose.Translation());
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    if (!scan.IsReturn(scan.ranges[i])) continue;
    const double range = std::min<double>(scan.ranges[i], max_range_m);
    const double angle = scan.BeamAngle(i);
    ring.push_back(sensor_pose * Point2(range * std::cos(angle), range * std::sin(angle)));
  }
  return WithoutRepeatedVertices(ring);
}

MultiPolygon UniteScanPolygons(const MultiPolygon& map, const std::vector<Ring>& scans,
                               const PolygonMapOptions& options) {
  std::vector<MultiPolygon> pieces;
  for (const Ring& ring : scans) {
    if (ring.size() < 3) continue;
    // Buffer normalises first, which repairs rings that simplification made touch.
    MultiPolygon piece = SimplifyPolygons({Polygon{ring, {}}}, options.simplify_tolerance_m);
    piece = Buffer(piece, options.buffer_m);
    if (!piece.empty()) pieces.push_back(std::move(piece));
  }
  if (pieces.empty()) return map;
  pieces.push_back(map);
  // A batch is united pairwise, as a balanced tree: each level's results are simplified,
  // so the sweep never sees hundreds of overlapping rings at once.
  while (pieces.size() > 1) {
    std::vector<MultiPolygon> next;
    for (std::size_t i = 0; i + 1 < pieces.size(); i += 2) {
      next.push_back(Normalize(
          SimplifyPolygons(Union(pieces[i], pieces[i + 1]), options.simplify_tolerance_m)));
    }
    if (pieces.size() % 2 == 1) next.push_back(std::move(pieces.back()));
    pieces = std::move(next);
  }
  MultiPolygon united = std::move(pieces.front());
  std::erase_if(united, [](const Polygon& polygon) { return Area(polygon) <= 0.0; });
  return united;
}

PolygonMap::PolygonMap(const PolygonMapOptions& options) : options_(options) {}

bool PolygonMap::AddScan(const LaserScan& scan, const Pose2& sensor_pose) {
  if (has_keyframe_) {
    const Pose2 motion = Between(last_keyframe_pose_, sensor_pose);
    if (std::hypot(motion.x, motion.y) < options_.keyframe_translation_m &&
        std::abs(motion.theta) < options_.keyframe_rotation_rad) {
      return false;
    }
  }
  Ring ring = ScanPolygon(scan, sensor_pose, options_.max_range_m);
  if (ring.size() < 3) return false;
  pending_.push_back(std::move(ring));
  has_keyframe_ = true;
  last_keyframe_pose_ = sensor_pose;
  ++keyframe_count_;
  if (pending_.size() >= options_.max_pending_keyframes) Polygons();
  return true;
}

const MultiPolygon& PolygonMap::Polygons() {
  if (!pending_.empty()) {
    map_ = UniteScanPolygons(map_, pending_, options_);
    pending_.clear();
  }
  return map_;
}

void PolygonMap::Reset(MultiPolygon polygons) {
  map_ = std::move(polygons);
  pending_.clear();
}

}  // namespace sceam
