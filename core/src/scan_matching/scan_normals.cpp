#include "sceam/scan_matching/scan_normals.hpp"

#include <algorithm>
#include <cmath>

namespace sceam {

std::vector<Point2> ScanOrderNormals(const std::vector<Point2>& points, int window,
                                     double max_gap_m) {
  const int n = static_cast<int>(points.size());
  std::vector<Point2> normals(points.size(), Point2::Zero());
  const double max_gap_squared = max_gap_m * max_gap_m;
  for (int i = 0; i < n; ++i) {
    const int first = std::max(0, i - window), last = std::min(n - 1, i + window);
    // Centred on points[i], so that far-away coordinates lose no precision.
    double xx = 0.0, xy = 0.0, yy = 0.0, sx = 0.0, sy = 0.0;
    int count = 0;
    for (int j = first; j <= last; ++j) {
      const Point2 d = points[j] - points[i];
      if (d.squaredNorm() > max_gap_squared) continue;
      sx += d.x(), sy += d.y();
      xx += d.x() * d.x(), xy += d.x() * d.y(), yy += d.y() * d.y();
      ++count;
    }
    if (count < 2) continue;
    const double mx = sx / count, my = sy / count;
    const double cxx = xx / count - mx * mx, cxy = xy / count - mx * my;
    const double cyy = yy / count - my * my;
    // The surface runs along the covariance's major axis; the normal is perpendicular.
    const double angle = 0.5 * std::atan2(2.0 * cxy, cxx - cyy);
    normals[i] = Point2(-std::sin(angle), std::cos(angle));
  }
  return normals;
}

}  // namespace sceam
