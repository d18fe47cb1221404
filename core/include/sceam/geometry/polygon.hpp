#pragma once

// Conventions, written once: metres in a right-handed map frame (x right, y up).
// A Ring is open (its first vertex is not repeated at the end). A Polygon's outer ring
// runs counter-clockwise and its holes clockwise once normalised (OrientRings).
// A floor plan may have several disjoint parts, so most functions take a MultiPolygon.

#include <Eigen/Core>
#include <span>
#include <vector>

namespace sceam {

using Point2 = Eigen::Vector2d;
using Ring = std::vector<Point2>;

struct Polygon {
  Ring outer;
  std::vector<Ring> holes;
};

using MultiPolygon = std::vector<Polygon>;

// Whether any of `points` lies within radius_m of `point` (the boundary counts).
bool AnyWithin(std::span<const Point2> points, const Point2& point, double radius_m);

struct BoundingBox {
  Point2 min{0.0, 0.0};
  Point2 max{0.0, 0.0};

  double Width() const { return max.x() - min.x(); }
  double Height() const { return max.y() - min.y(); }
};

// Shoelace area: positive for counter-clockwise rings.
double SignedArea(const Ring& ring);
// Area of the outer rings minus their holes.
double Area(const Polygon& polygon);
double Area(const MultiPolygon& polygons);
BoundingBox Bounds(const MultiPolygon& polygons);
std::size_t VertexCount(const MultiPolygon& polygons);
// Makes outer rings counter-clockwise and holes clockwise.
void OrientRings(MultiPolygon& polygons);
// Drops consecutive duplicate vertices and a closing vertex equal to the first.
Ring WithoutRepeatedVertices(const Ring& ring);

// Visits every boundary edge (outer rings and holes) as a pair of end points.
template <typename Visitor>
void ForEachEdge(const MultiPolygon& polygons, Visitor&& visit) {
  auto visit_ring = [&](const Ring& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) visit(ring[i], ring[(i + 1) % ring.size()]);
  };
  for (const Polygon& polygon : polygons) {
    visit_ring(polygon.outer);
    for (const Ring& hole : polygon.holes) visit_ring(hole);
  }
}

}  // namespace sceam
