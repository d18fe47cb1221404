#include "sceam/sampling/uniform_sampler.hpp"

#include <random>

#include "sceam/geometry/polygon_containment.hpp"

namespace sceam {

std::vector<Point2> SampleUniformInside(const MultiPolygon& polygons, int count,
                                        std::uint64_t seed) {
  std::vector<Point2> points;
  if (count <= 0 || Area(polygons) <= 0.0) return points;
  points.reserve(count);
  const PolygonContainment containment(polygons);
  const BoundingBox box = Bounds(polygons);
  std::mt19937_64 generator(seed);
  auto unit = [&generator] { return static_cast<double>(generator() >> 11) * 0x1.0p-53; };
  while (static_cast<int>(points.size()) < count) {
    const Point2 candidate(box.min.x() + unit() * box.Width(), box.min.y() + unit() * box.Height());
    if (containment.Contains(candidate)) points.push_back(candidate);
  }
  return points;
}

}  // namespace sceam
