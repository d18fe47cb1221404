#pragma once

#include <memory>
#include <vector>

#include "sceam/geometry/polygon.hpp"

namespace sceam {

// Distance from a point to the nearest wall of a plan (outer rings and holes): the
// "depth" the visibility GP learns. The boundary is densified to at most spacing_m
// between points, as the method does, and indexed in a kd-tree (nanoflann).
class BoundaryDistance {
 public:
  BoundaryDistance(const MultiPolygon& polygons, double spacing_m);
  ~BoundaryDistance();
  BoundaryDistance(BoundaryDistance&&) noexcept;
  BoundaryDistance& operator=(BoundaryDistance&&) noexcept;

  // The method's depth: distance to the nearest densified boundary point. At most
  // spacing_m / 2 above the exact distance.
  double ToNearestSample(const Point2& point) const;
  // Exact point-to-segment distance to the boundary.
  double Exact(const Point2& point) const;

  const std::vector<Point2>& samples() const;

 private:
  struct Index;
  std::unique_ptr<Index> index_;
};

// Points along every ring, spacing_m apart at most, each edge's start included and its
// end left to the next edge (the reference's densification).
std::vector<Point2> DensifyBoundary(const MultiPolygon& polygons, double spacing_m);

}  // namespace sceam
