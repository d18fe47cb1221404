#pragma once

#include <vector>

#include "sceam/geometry/polygon.hpp"

namespace sceam {

// Answers "is this point inside the plan" (even–odd over all rings, so holes count as
// outside) in time proportional to the edges that cross the point's horizontal band,
// not to the whole boundary: sampling and mesh masks ask it hundreds of thousands of
// times on plans with thousands of vertices.
class PolygonContainment {
 public:
  explicit PolygonContainment(const MultiPolygon& polygons);

  bool Contains(const Point2& point) const;

 private:
  struct Edge {
    Point2 a;
    Point2 b;
  };
  int BandOf(double y) const;

  BoundingBox box_;
  double band_height_ = 1.0;
  std::vector<std::vector<Edge>> bands_;
};

}  // namespace sceam
