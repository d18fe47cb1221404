#pragma once

// The walls of a simulated world (every boundary edge of its free space) bucketed in a
// uniform grid, for the two questions the simulator asks thousands of times per second:
// where does a beam first meet a wall (LIDAR), and is there a wall within a radius (the
// robot's body). A beam visits only the buckets it crosses, in order, and stops at the
// first bucket that ends beyond its nearest hit, so its cost follows the free range, not
// the number of walls.

#include <optional>
#include <vector>

#include "sceam/geometry/polygon.hpp"

namespace sceam {

struct WallSegment {
  Point2 a;
  Point2 b;
};

class WallIndex {
 public:
  explicit WallIndex(const MultiPolygon& walls, double bucket_size_m = 0.5);

  // Distance from `origin` along the unit direction of `angle_rad` to the first wall, if
  // one lies within max_range_m.
  std::optional<double> Cast(const Point2& origin, double angle_rad, double max_range_m) const;
  // The same along a unit `direction`, for callers that rotate many beams at once.
  std::optional<double> CastAlong(const Point2& origin, const Point2& direction,
                                  double max_range_m) const;
  // Distance from `point` to the nearest wall, or radius_m when none is closer.
  double Clearance(const Point2& point, double radius_m) const;

  const std::vector<WallSegment>& segments() const { return segments_; }

 private:
  std::optional<double> Hit(int bucket, const Point2& origin, const Point2& direction,
                            double max_range_m) const;
  int BucketIndex(int column, int row) const { return row * columns_ + column; }

  std::vector<WallSegment> segments_;
  Point2 origin_{0.0, 0.0};  // corner of bucket (0, 0)
  double bucket_size_m_ = 0.5;
  int columns_ = 1;
  int rows_ = 1;
  // Compressed rows: the segments of bucket k are ids_[offsets_[k] .. offsets_[k + 1]).
  std::vector<int> offsets_;
  std::vector<int> ids_;
};

// Exact distance from a point to a segment.
double DistanceToSegment(const Point2& point, const WallSegment& segment);

// Distance along the ray origin + t * direction (unit) to the segment, if it crosses it.
std::optional<double> RaySegmentDistance(const Point2& origin, const Point2& direction,
                                         const WallSegment& segment);

}  // namespace sceam
