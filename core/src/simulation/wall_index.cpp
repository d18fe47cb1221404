#include "sceam/simulation/wall_index.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "sceam/grid/ray_casting.hpp"

namespace sceam {
namespace {

// Enough buckets for any building without letting a stray huge plan claim gigabytes.
constexpr double kMaxBuckets = 4e6;

double Cross(const Point2& a, const Point2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

double DistanceToSegment(const Point2& point, const WallSegment& segment) {
  const Point2 edge = segment.b - segment.a;
  const double length_squared = edge.squaredNorm();
  double t = length_squared > 0.0 ? (point - segment.a).dot(edge) / length_squared : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (segment.a + t * edge - point).norm();
}

std::optional<double> RaySegmentDistance(const Point2& origin, const Point2& direction,
                                         const WallSegment& segment) {
  const Point2 edge = segment.b - segment.a;
  const double denominator = Cross(direction, edge);
  if (denominator == 0.0) return std::nullopt;  // parallel: a grazing beam sees nothing
  const Point2 to_start = segment.a - origin;
  const double t = Cross(to_start, edge) / denominator;
  const double s = Cross(to_start, direction) / denominator;
  if (t < 0.0 || s < 0.0 || s > 1.0) return std::nullopt;
  return t;
}

WallIndex::WallIndex(const MultiPolygon& walls, double bucket_size_m) {
  assert(bucket_size_m > 0.0);
  ForEachEdge(walls, [&](const Point2& a, const Point2& b) { segments_.push_back({a, b}); });
  const BoundingBox box = Bounds(walls);
  const double area = std::max(box.Width(), 1.0) * std::max(box.Height(), 1.0);
  bucket_size_m_ = std::max(bucket_size_m, std::sqrt(area / kMaxBuckets));
  origin_ = box.min - Point2(bucket_size_m_, bucket_size_m_);
  columns_ = static_cast<int>(std::ceil(box.Width() / bucket_size_m_)) + 2;
  rows_ = static_cast<int>(std::ceil(box.Height() / bucket_size_m_)) + 2;

  // Two passes over the buckets each segment crosses: count, then fill.
  std::vector<int> counts(static_cast<std::size_t>(columns_) * rows_ + 1, 0);
  auto for_each_bucket = [&](const WallSegment& segment, auto&& visit) {
    const Point2 a = (segment.a - origin_) / bucket_size_m_;
    const Point2 b = (segment.b - origin_) / bucket_size_m_;
    TraceCells(a.x(), a.y(), b.x(), b.y(), [&](int column, int row) {
      if (column >= 0 && row >= 0 && column < columns_ && row < rows_) {
        visit(BucketIndex(column, row));
      }
    });
  };
  for (const WallSegment& segment : segments_) {
    for_each_bucket(segment, [&](int bucket) { ++counts[bucket + 1]; });
  }
  offsets_.assign(counts.size(), 0);
  for (std::size_t k = 1; k < counts.size(); ++k) offsets_[k] = offsets_[k - 1] + counts[k];
  ids_.assign(offsets_.back(), 0);
  std::vector<int> fill(offsets_.begin(), offsets_.end() - 1);
  for (std::size_t id = 0; id < segments_.size(); ++id) {
    for_each_bucket(segments_[id],
                    [&](int bucket) { ids_[fill[bucket]++] = static_cast<int>(id); });
  }
}

std::optional<double> WallIndex::Hit(int bucket, const Point2& origin, const Point2& direction,
                                     double max_range_m) const {
  std::optional<double> nearest;
  for (int k = offsets_[bucket]; k < offsets_[bucket + 1]; ++k) {
    const std::optional<double> t = RaySegmentDistance(origin, direction, segments_[ids_[k]]);
    if (t && *t <= max_range_m && (!nearest || *t < *nearest)) nearest = t;
  }
  return nearest;
}

std::optional<double> WallIndex::Cast(const Point2& origin, double angle_rad,
                                      double max_range_m) const {
  return CastAlong(origin, Point2(std::cos(angle_rad), std::sin(angle_rad)), max_range_m);
}

std::optional<double> WallIndex::CastAlong(const Point2& origin, const Point2& direction,
                                           double max_range_m) const {
  // The beam in bucket units, clipped to the grid; t_m measures metres from `origin`.
  Point2 start = (origin - origin_) / bucket_size_m_;
  const Point2 unclipped_start = start;
  Point2 end = start + direction * (max_range_m / bucket_size_m_);
  bool end_clipped = false;
  double sx = start.x(), sy = start.y(), ex = end.x(), ey = end.y();
  if (!ClipSegment(columns_, rows_, sx, sy, ex, ey, end_clipped)) return std::nullopt;
  start = {sx, sy};
  const double start_m = (start - unclipped_start).norm() * bucket_size_m_;

  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  int column = static_cast<int>(std::floor(start.x()));
  int row = static_cast<int>(std::floor(start.y()));
  const int step_column = direction.x() > 0.0 ? 1 : -1;
  const int step_row = direction.y() > 0.0 ? 1 : -1;
  const double delta_x =
      direction.x() != 0.0 ? bucket_size_m_ / std::abs(direction.x()) : kInfinity;
  const double delta_y =
      direction.y() != 0.0 ? bucket_size_m_ / std::abs(direction.y()) : kInfinity;
  const double offset_x = direction.x() > 0.0 ? column + 1 - start.x() : start.x() - column;
  const double offset_y = direction.y() > 0.0 ? row + 1 - start.y() : start.y() - row;
  double next_x = direction.x() != 0.0 ? start_m + offset_x * delta_x : kInfinity;
  double next_y = direction.y() != 0.0 ? start_m + offset_y * delta_y : kInfinity;
  std::optional<double> nearest;
  while (column >= 0 && row >= 0 && column < columns_ && row < rows_) {
    const std::optional<double> hit = Hit(BucketIndex(column, row), origin, direction, max_range_m);
    if (hit && (!nearest || *hit < *nearest)) nearest = hit;
    const double exit_m = std::min(next_x, next_y);
    // Every wall crossed before exit_m lies in a bucket already visited.
    if ((nearest && *nearest <= exit_m) || exit_m >= max_range_m) break;
    if (next_x < next_y) {
      column += step_column;
      next_x += delta_x;
    } else {
      row += step_row;
      next_y += delta_y;
    }
  }
  return nearest;
}

double WallIndex::Clearance(const Point2& point, double radius_m) const {
  const Point2 low =
      (point - origin_) / bucket_size_m_ - Point2::Constant(radius_m / bucket_size_m_);
  const Point2 high =
      (point - origin_) / bucket_size_m_ + Point2::Constant(radius_m / bucket_size_m_);
  const int min_column = std::max(0, static_cast<int>(std::floor(low.x())));
  const int min_row = std::max(0, static_cast<int>(std::floor(low.y())));
  const int max_column = std::min(columns_ - 1, static_cast<int>(std::floor(high.x())));
  const int max_row = std::min(rows_ - 1, static_cast<int>(std::floor(high.y())));
  double nearest = radius_m;
  for (int row = min_row; row <= max_row; ++row) {
    for (int column = min_column; column <= max_column; ++column) {
      const int bucket = BucketIndex(column, row);
      for (int k = offsets_[bucket]; k < offsets_[bucket + 1]; ++k) {
        nearest = std::min(nearest, DistanceToSegment(point, segments_[ids_[k]]));
      }
    }
  }
  return nearest;
}

}  // namespace sceam
