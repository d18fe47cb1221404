#include "sceam/simulation/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace sceam {
namespace {

constexpr double kEnoughClearanceM = 1.5;

}  // namespace

World::World(MultiPolygon free_space, RoomMap rooms)
    : free_space_(std::move(free_space)),
      rooms_(std::move(rooms)),
      walls_(free_space_),
      containment_(free_space_) {}

bool World::Fits(const Point2& point, double radius_m) const {
  return IsFree(point) && walls_.Clearance(point, radius_m) >= radius_m;
}

Pose2 World::DefaultStart(double lattice_m) const {
  if (free_space_.empty()) return {};
  const auto largest =
      std::max_element(free_space_.begin(), free_space_.end(),
                       [](const Polygon& a, const Polygon& b) { return Area(a) < Area(b); });
  const MultiPolygon part{*largest};
  const PolygonContainment inside(part);
  const BoundingBox box = Bounds(part);
  const Point2 centre = (box.min + box.max) / 2.0;
  Point2 best = centre;
  double best_clearance = -1.0;
  double best_distance = std::numeric_limits<double>::infinity();
  // Clearance is rounded to the lattice so that near-ties go to the central point.
  for (double y = box.min.y() + lattice_m / 2; y < box.max.y(); y += lattice_m) {
    for (double x = box.min.x() + lattice_m / 2; x < box.max.x(); x += lattice_m) {
      const Point2 point(x, y);
      if (!inside.Contains(point)) continue;
      const double clearance =
          std::floor(walls_.Clearance(point, kEnoughClearanceM) / lattice_m) * lattice_m;
      const double distance = (point - centre).norm();
      if (clearance > best_clearance || (clearance == best_clearance && distance < best_distance)) {
        best = point;
        best_clearance = clearance;
        best_distance = distance;
      }
    }
  }
  return {best.x(), best.y(), 0.0};
}

}  // namespace sceam
