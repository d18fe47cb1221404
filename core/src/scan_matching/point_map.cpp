#include "sceam/scan_matching/point_map.hpp"

#include <cmath>

namespace sceam {

PointMap::PointMap(double spacing_m, double tile_m) : spacing_m_(spacing_m), tile_m_(tile_m) {}

std::size_t PointMap::Insert(const std::vector<Point2>& points,
                             const std::vector<Point2>& normals) {
  std::size_t added = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Point2& p = points[i];
    const auto cell = Key(static_cast<std::int64_t>(std::floor(p.x() / spacing_m_)),
                          static_cast<std::int64_t>(std::floor(p.y() / spacing_m_)));
    const auto index = static_cast<std::uint32_t>(points_.size());
    if (!cells_.emplace(cell, index).second) continue;
    points_.push_back(p);
    normals_.push_back(normals[i]);
    tiles_[Key(static_cast<std::int64_t>(std::floor(p.x() / tile_m_)),
               static_cast<std::int64_t>(std::floor(p.y() / tile_m_)))]
        .push_back(index);
    ++added;
  }
  return added;
}

void PointMap::Gather(const Point2& centre, double radius_m, std::vector<Point2>& points,
                      std::vector<Point2>& normals) const {
  const auto min_x = static_cast<std::int64_t>(std::floor((centre.x() - radius_m) / tile_m_));
  const auto max_x = static_cast<std::int64_t>(std::floor((centre.x() + radius_m) / tile_m_));
  const auto min_y = static_cast<std::int64_t>(std::floor((centre.y() - radius_m) / tile_m_));
  const auto max_y = static_cast<std::int64_t>(std::floor((centre.y() + radius_m) / tile_m_));
  for (std::int64_t x = min_x; x <= max_x; ++x) {
    for (std::int64_t y = min_y; y <= max_y; ++y) {
      const auto tile = tiles_.find(Key(x, y));
      if (tile == tiles_.end()) continue;
      for (const std::uint32_t index : tile->second) {
        points.push_back(points_[index]);
        normals.push_back(normals_[index]);
      }
    }
  }
}

}  // namespace sceam
