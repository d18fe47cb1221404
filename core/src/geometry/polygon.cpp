#include "sceam/geometry/polygon.hpp"

#include <algorithm>
#include <limits>

namespace sceam {

bool AnyWithin(std::span<const Point2> points, const Point2& point, double radius_m) {
  return std::any_of(points.begin(), points.end(), [&](const Point2& other) {
    return (other - point).squaredNorm() <= radius_m * radius_m;
  });
}

double SignedArea(const Ring& ring) {
  double twice_area = 0.0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point2& a = ring[i];
    const Point2& b = ring[(i + 1) % ring.size()];
    twice_area += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * twice_area;
}

double Area(const Polygon& polygon) {
  double area = std::abs(SignedArea(polygon.outer));
  for (const Ring& hole : polygon.holes) area -= std::abs(SignedArea(hole));
  return area;
}

double Area(const MultiPolygon& polygons) {
  double area = 0.0;
  for (const Polygon& polygon : polygons) area += Area(polygon);
  return area;
}

BoundingBox Bounds(const MultiPolygon& polygons) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  BoundingBox box{{kInf, kInf}, {-kInf, -kInf}};
  for (const Polygon& polygon : polygons) {
    for (const Point2& p : polygon.outer) {
      box.min = box.min.cwiseMin(p);
      box.max = box.max.cwiseMax(p);
    }
  }
  if (box.min.x() > box.max.x()) return BoundingBox{};
  return box;
}

std::size_t VertexCount(const MultiPolygon& polygons) {
  std::size_t count = 0;
  for (const Polygon& polygon : polygons) {
    count += polygon.outer.size();
    for (const Ring& hole : polygon.holes) count += hole.size();
  }
  return count;
}

void OrientRings(MultiPolygon& polygons) {
  for (Polygon& polygon : polygons) {
    if (SignedArea(polygon.outer) < 0.0) std::reverse(polygon.outer.begin(), polygon.outer.end());
    for (Ring& hole : polygon.holes) {
      if (SignedArea(hole) > 0.0) std::reverse(hole.begin(), hole.end());
    }
  }
}

Ring WithoutRepeatedVertices(const Ring& ring) {
  Ring out;
  out.reserve(ring.size());
  for (const Point2& p : ring) {
    if (out.empty() || p != out.back()) out.push_back(p);
  }
  while (out.size() > 1 && out.front() == out.back()) out.pop_back();
  return out;
}

}  // namespace sceam
