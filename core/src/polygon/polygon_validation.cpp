// The only file that includes CGAL: its sweep-line simplicity test is exact and
// O(n log n), which matters for traced raster plans with tens of thousands of vertices.
#include "sceam/polygon/polygon_validation.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace sceam {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

std::optional<InputError> ValidateRing(const Ring& raw_ring, const std::string& field) {
  for (std::size_t i = 0; i < raw_ring.size(); ++i) {
    if (!raw_ring[i].allFinite()) {
      return InputError{field + "[" + std::to_string(i) + "]", "coordinates must be finite"};
    }
  }
  const Ring ring = WithoutRepeatedVertices(raw_ring);
  std::set<std::pair<double, double>> distinct;
  for (const Point2& p : ring) distinct.emplace(p.x(), p.y());
  if (distinct.size() < 3) {
    return InputError{field,
                      "needs at least 3 distinct vertices, has " + std::to_string(distinct.size())};
  }
  const bool collinear = std::all_of(ring.begin(), ring.end(), [&](const Point2& p) {
    const Point2 a = ring[1] - ring[0];
    const Point2 b = p - ring[0];
    return a.x() * b.y() - a.y() * b.x() == 0.0;
  });
  if (collinear) return InputError{field, "has zero area (all vertices on one line)"};
  std::vector<Kernel::Point_2> points;
  points.reserve(ring.size());
  for (const Point2& p : ring) points.emplace_back(p.x(), p.y());
  if (!CGAL::is_simple_2(points.begin(), points.end(), Kernel())) {
    return InputError{field, "intersects itself"};
  }
  if (std::abs(SignedArea(ring)) <= 0.0) return InputError{field, "has zero area"};
  return std::nullopt;
}

}  // namespace

std::optional<InputError> ValidatePolygons(const MultiPolygon& polygons, const std::string& field) {
  if (polygons.empty()) return InputError{field, "has no polygon"};
  const std::size_t vertices = VertexCount(polygons);
  if (vertices > kMaxPlanVertices) {
    return InputError{field, "has " + std::to_string(vertices) + " vertices, more than " +
                                 std::to_string(kMaxPlanVertices)};
  }
  const std::string prefix = field.empty() ? "" : field + ".";
  for (std::size_t k = 0; k < polygons.size(); ++k) {
    const std::string part =
        polygons.size() == 1 ? prefix : prefix + "polygons[" + std::to_string(k) + "].";
    if (auto error = ValidateRing(polygons[k].outer, part + "outer")) return error;
    for (std::size_t h = 0; h < polygons[k].holes.size(); ++h) {
      if (auto error =
              ValidateRing(polygons[k].holes[h], part + "holes[" + std::to_string(h) + "]")) {
        return error;
      }
    }
    if (Area(polygons[k]) <= 0.0) return InputError{part + "outer", "holes cover the whole area"};
  }
  return std::nullopt;
}

}  // namespace sceam
