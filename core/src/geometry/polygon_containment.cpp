#include "sceam/geometry/polygon_containment.hpp"

#include <algorithm>
#include <cmath>

namespace sceam {

PolygonContainment::PolygonContainment(const MultiPolygon& polygons) : box_(Bounds(polygons)) {
  const std::size_t edges = VertexCount(polygons);
  // About four edges per band on average keeps queries short without wasting memory.
  const int band_count = static_cast<int>(std::clamp<std::size_t>(edges / 4, 1, 1 << 16));
  band_height_ = std::max(box_.Height() / band_count, 1e-12);
  bands_.resize(band_count);
  ForEachEdge(polygons, [&](const Point2& a, const Point2& b) {
    if (a.y() == b.y()) return;  // horizontal edges never cross a horizontal ray
    const int first = BandOf(std::min(a.y(), b.y()));
    const int last = BandOf(std::max(a.y(), b.y()));
    for (int band = first; band <= last; ++band) bands_[band].push_back({a, b});
  });
}

int PolygonContainment::BandOf(double y) const {
  const int band = static_cast<int>(std::floor((y - box_.min.y()) / band_height_));
  return std::clamp(band, 0, static_cast<int>(bands_.size()) - 1);
}

bool PolygonContainment::Contains(const Point2& point) const {
  if (bands_.empty() || point.x() < box_.min.x() || point.x() > box_.max.x() ||
      point.y() < box_.min.y() || point.y() > box_.max.y()) {
    return false;
  }
  // Crossing number with the half-open rule (a.y > y) != (b.y > y), as matplotlib and
  // Shapely's vectorised contains use for interior points.
  bool inside = false;
  for (const Edge& edge : bands_[BandOf(point.y())]) {
    if ((edge.a.y() > point.y()) != (edge.b.y() > point.y())) {
      const double x_cross = edge.a.x() + (point.y() - edge.a.y()) * (edge.b.x() - edge.a.x()) /
                                              (edge.b.y() - edge.a.y());
      if (point.x() < x_cross) inside = !inside;
    }
  }
  return inside;
}

}  // namespace sceam
