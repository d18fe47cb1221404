#include "sceam/simulation/room_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sceam {
namespace {

double BoxArea(const BoundingBox& box) { return box.Width() * box.Height(); }

bool SameBox(const BoundingBox& a, const BoundingBox& b) {
  return a.min == b.min && a.max == b.max;
}

bool InBox(const Point2& point, const BoundingBox& box) {
  return point.x() >= box.min.x() && point.x() <= box.max.x() && point.y() >= box.min.y() &&
         point.y() <= box.max.y();
}

}  // namespace

RoomMap RoomMap::FromBoxes(const std::vector<BoundingBox>& boxes, double min_area_m2) {
  RoomMap rooms;
  for (const BoundingBox& box : boxes) {
    if (BoxArea(box) < min_area_m2) continue;
    const bool seen = std::any_of(rooms.bounds_.begin(), rooms.bounds_.end(),
                                  [&](const BoundingBox& kept) { return SameBox(kept, box); });
    if (seen) continue;
    rooms.bounds_.push_back(box);
    rooms.areas_m2_.push_back(BoxArea(box));
  }
  return rooms;
}

RoomMap RoomMap::FromLabelImage(const GreyImage& image, double resolution_m, const Point2& origin,
                                double min_area_m2) {
  RoomMap rooms;
  rooms.width_ = image.width;
  rooms.height_ = image.height;
  rooms.resolution_m_ = resolution_m;
  rooms.origin_ = origin;
  const int width = image.width, height = image.height;
  // Component of every white pixel, row 0 at the bottom; -2 = not yet visited.
  std::vector<int> component(static_cast<std::size_t>(width) * height, -1);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      if (image.At(x, height - 1 - y) >= 250)
        component[static_cast<std::size_t>(y) * width + x] = -2;
    }
  }
  std::vector<int> sizes;
  std::vector<int> queue;
  for (std::size_t seed = 0; seed < component.size(); ++seed) {
    if (component[seed] != -2) continue;
    const int label = static_cast<int>(sizes.size());
    sizes.push_back(0);
    queue.assign(1, static_cast<int>(seed));
    component[seed] = label;
    while (!queue.empty()) {
      const int index = queue.back();
      queue.pop_back();
      ++sizes[label];
      const int x = index % width, y = index / width;
      const int neighbours[4][2] = {{x - 1, y}, {x + 1, y}, {x, y - 1}, {x, y + 1}};
      for (const auto& [nx, ny] : neighbours) {
        if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
        const std::size_t next = static_cast<std::size_t>(ny) * width + nx;
        if (component[next] != -2) continue;
        component[next] = label;
        queue.push_back(static_cast<int>(next));
      }
    }
  }
  // Renumber the components large enough to score, in order of first appearance.
  const double pixel_area = resolution_m * resolution_m;
  std::vector<int> room_of(sizes.size(), -1);
  for (std::size_t label = 0; label < sizes.size(); ++label) {
    if (sizes[label] * pixel_area < min_area_m2) continue;
    room_of[label] = static_cast<int>(rooms.areas_m2_.size());
    rooms.areas_m2_.push_back(sizes[label] * pixel_area);
  }
  rooms.labels_.resize(component.size());
  const double infinity = std::numeric_limits<double>::infinity();
  rooms.bounds_.assign(rooms.areas_m2_.size(),
                       BoundingBox{{infinity, infinity}, {-infinity, -infinity}});
  for (std::size_t i = 0; i < component.size(); ++i) {
    const int room = component[i] >= 0 ? room_of[component[i]] : -1;
    rooms.labels_[i] = room;
    if (room < 0) continue;
    const Point2 corner = origin + resolution_m * Point2(static_cast<double>(i % width),
                                                         static_cast<double>(i / width));
    BoundingBox& bounds = rooms.bounds_[room];
    bounds.min = bounds.min.cwiseMin(corner);
    bounds.max = bounds.max.cwiseMax(corner + Point2(resolution_m, resolution_m));
  }
  return rooms;
}

std::optional<int> RoomMap::RoomAt(const Point2& point) const {
  if (!labels_.empty()) {
    const int x = static_cast<int>(std::floor((point.x() - origin_.x()) / resolution_m_));
    const int y = static_cast<int>(std::floor((point.y() - origin_.y()) / resolution_m_));
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return std::nullopt;
    const int room = labels_[static_cast<std::size_t>(y) * width_ + x];
    return room >= 0 ? std::optional<int>(room) : std::nullopt;
  }
  std::optional<int> best;
  for (int room = 0; room < size(); ++room) {
    if (InBox(point, bounds_[room]) && (!best || areas_m2_[room] < areas_m2_[*best])) best = room;
  }
  return best;
}

}  // namespace sceam
