#include "sceam/depth/boundary_distance.hpp"

#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace sceam {
namespace {

struct PointCloud {
  std::vector<Point2> points;

  std::size_t kdtree_get_point_count() const { return points.size(); }
  double kdtree_get_pt(std::size_t index, std::size_t dim) const { return points[index][dim]; }
  template <class BoundingBoxType>
  bool kdtree_get_bbox(BoundingBoxType&) const {
    return false;
  }
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointCloud>,
                                                   PointCloud, 2>;

// The edges are cut into pieces no longer than this for the midpoint index. Exact's
// candidates are the pieces whose midpoint lies within the nearest piece's distance plus
// half a piece: pieces of the sample spacing (5 cm) made a cell 2 m from the walls test
// a hundred of them; 1 m pieces test a few (viewpoint_benchmark BM_DefaultsOfficeFloor:
// its gp_predict stage, mostly this prior, 243 -> 164 ms).
constexpr double kPieceM = 1.0;

double SegmentDistance(const Point2& p, const Point2& a, const Point2& b) {
  const Point2 ab = b - a;
  const double length_squared = ab.squaredNorm();
  const double t =
      length_squared > 0.0 ? std::clamp((p - a).dot(ab) / length_squared, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

}  // namespace

struct BoundaryDistance::Index {
  PointCloud samples;
  KdTree sample_tree{2, samples, nanoflann::KDTreeSingleIndexAdaptorParams(16)};
  // The edges in pieces of at most kPieceM, indexed by their midpoints: a piece within
  // distance d of a point has its midpoint within d + max_half_length.
  std::vector<std::pair<Point2, Point2>> pieces;
  PointCloud midpoints;
  KdTree midpoint_tree{2, midpoints, nanoflann::KDTreeSingleIndexAdaptorParams(16)};
  double max_half_length = 0.0;
};

std::vector<Point2> DensifyBoundary(const MultiPolygon& polygons, double spacing_m) {
  std::vector<Point2> points;
  ForEachEdge(polygons, [&](const Point2& a, const Point2& b) {
    const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing_m)));
    for (int i = 0; i < steps; ++i)
      points.push_back(a + (b - a) * (static_cast<double>(i) / steps));
  });
  return points;
}

BoundaryDistance::BoundaryDistance(const MultiPolygon& polygons, double spacing_m)
    : index_(std::make_unique<Index>()) {
  index_->samples.points = DensifyBoundary(polygons, spacing_m);
  ForEachEdge(polygons, [&](const Point2& a, const Point2& b) {
    const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / kPieceM)));
    for (int i = 0; i < steps; ++i) {
      const Point2 start = a + (b - a) * (static_cast<double>(i) / steps);
      const Point2 end = a + (b - a) * (static_cast<double>(i + 1) / steps);
      index_->pieces.emplace_back(start, end);
      index_->midpoints.points.push_back(0.5 * (start + end));
      index_->max_half_length = std::max(index_->max_half_length, 0.5 * (end - start).norm());
    }
  });
  index_->sample_tree.buildIndex();
  index_->midpoint_tree.buildIndex();
}

BoundaryDistance::~BoundaryDistance() = default;
BoundaryDistance::BoundaryDistance(BoundaryDistance&&) noexcept = default;
BoundaryDistance& BoundaryDistance::operator=(BoundaryDistance&&) noexcept = default;

const std::vector<Point2>& BoundaryDistance::samples() const { return index_->samples.points; }

double BoundaryDistance::ToNearestSample(const Point2& point) const {
  if (index_->samples.points.empty()) return std::numeric_limits<double>::infinity();
  std::uint32_t nearest = 0;
  double distance_squared = 0.0;
  index_->sample_tree.knnSearch(point.data(), 1, &nearest, &distance_squared);
  return std::sqrt(distance_squared);
}

double BoundaryDistance::Exact(const Point2& point) const {
  if (index_->pieces.empty()) return std::numeric_limits<double>::infinity();
  std::uint32_t nearest = 0;
  double distance_squared = 0.0;
  index_->midpoint_tree.knnSearch(point.data(), 1, &nearest, &distance_squared);
  double best =
      SegmentDistance(point, index_->pieces[nearest].first, index_->pieces[nearest].second);
  const double radius = best + index_->max_half_length;
  std::vector<std::pair<std::uint32_t, double>> candidates;
  index_->midpoint_tree.radiusSearch(point.data(), radius * radius, candidates,
                                     nanoflann::SearchParams(32, 0.0, false));
  for (const auto& [piece, unused] : candidates) {
    best = std::min(
        best, SegmentDistance(point, index_->pieces[piece].first, index_->pieces[piece].second));
  }
  return best;
}

}  // namespace sceam
