#include "sceam/polygon/douglas_peucker.hpp"

#include <algorithm>
#include <utility>

namespace sceam {
namespace {

double DistanceToChord(const Point2& p, const Point2& a, const Point2& b) {
  const Point2 ab = b - a;
  const double length_squared = ab.squaredNorm();
  if (length_squared == 0.0) return (p - a).norm();
  const double t = std::clamp((p - a).dot(ab) / length_squared, 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

}  // namespace

Ring SimplifyRing(const Ring& ring, double tolerance_m) {
  if (ring.size() < 3 || tolerance_m <= 0.0) return ring;
  // The reference simplifies the closed coordinate list (first vertex repeated at the end).
  Ring closed = ring;
  closed.push_back(ring.front());
  const std::size_t n = closed.size();
  std::vector<bool> keep(n, false);
  keep.front() = keep.back() = true;
  std::vector<std::pair<std::size_t, std::size_t>> spans{{0, n - 1}};
  while (!spans.empty()) {
    const auto [first, last] = spans.back();
    spans.pop_back();
    if (last <= first + 1) continue;
    double farthest = -1.0;
    std::size_t farthest_index = first;
    for (std::size_t i = first + 1; i < last; ++i) {
      const double distance = DistanceToChord(closed[i], closed[first], closed[last]);
      if (distance > farthest) {
        farthest = distance;
        farthest_index = i;
      }
    }
    if (farthest > tolerance_m) {
      keep[farthest_index] = true;
      spans.emplace_back(first, farthest_index);
      spans.emplace_back(farthest_index, last);
    }
  }
  Ring simplified;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    if (keep[i]) simplified.push_back(closed[i]);
  }
  return simplified;
}

MultiPolygon SimplifyPolygons(const MultiPolygon& polygons, double tolerance_m) {
  MultiPolygon out;
  for (const Polygon& polygon : polygons) {
    Polygon simplified{SimplifyRing(polygon.outer, tolerance_m), {}};
    if (simplified.outer.size() < 3) continue;
    for (const Ring& hole : polygon.holes) {
      Ring ring = SimplifyRing(hole, tolerance_m);
      if (ring.size() >= 3) simplified.holes.push_back(std::move(ring));
    }
    out.push_back(std::move(simplified));
  }
  return out;
}

}  // namespace sceam
