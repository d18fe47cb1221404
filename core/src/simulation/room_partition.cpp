#include "sceam/simulation/room_partition.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace sceam {
namespace {

constexpr double kLayoutGridM = 0.1;
constexpr double kTouch = 1e-6;

double BoxArea(const BoundingBox& box) { return box.Width() * box.Height(); }

}  // namespace

double QuantizeLayout(double value) {
  return std::round(std::round(value / kLayoutGridM) * kLayoutGridM * 1e6) / 1e6;
}

std::vector<BoundingBox> PartitionRooms(const BoundingBox& area, int rooms, double min_side_m,
                                        SeededUniform& random) {
  std::vector<BoundingBox> boxes{area};
  while (static_cast<int>(boxes.size()) < rooms) {
    std::vector<std::size_t> order(boxes.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return BoxArea(boxes[a]) > BoxArea(boxes[b]);
    });
    bool split = false;
    for (std::size_t i : order) {
      const BoundingBox box = boxes[i];
      const bool along_x = box.Width() >= box.Height();
      const double length = along_x ? box.Width() : box.Height();
      if (length < 2.0 * min_side_m) continue;
      const double low = std::max(0.35 * length, min_side_m);
      const double high = std::min(0.65 * length, length - min_side_m);
      if (high < low) continue;
      double cut = QuantizeLayout(random.Between(low, high));
      cut = std::clamp(cut, QuantizeLayout(min_side_m + 0.05),
                       QuantizeLayout(length - min_side_m - 0.05));
      BoundingBox first = box, second = box;
      if (along_x) {
        first.max.x() = second.min.x() = QuantizeLayout(box.min.x() + cut);
      } else {
        first.max.y() = second.min.y() = QuantizeLayout(box.min.y() + cut);
      }
      boxes[i] = first;
      boxes.insert(boxes.begin() + static_cast<std::ptrdiff_t>(i) + 1, second);
      split = true;
      break;
    }
    if (!split) break;
  }
  return boxes;
}

std::vector<SharedWall> SharedWalls(const std::vector<BoundingBox>& rooms, double min_span_m) {
  std::vector<SharedWall> walls;
  for (int i = 0; i < static_cast<int>(rooms.size()); ++i) {
    for (int j = i + 1; j < static_cast<int>(rooms.size()); ++j) {
      for (const auto& [p, q] : {std::pair(rooms[i], rooms[j]), std::pair(rooms[j], rooms[i])}) {
        if (std::abs(p.max.x() - q.min.x()) < kTouch) {
          const double low = std::max(p.min.y(), q.min.y()), high = std::min(p.max.y(), q.max.y());
          if (high - low >= min_span_m - kTouch)
            walls.push_back({i, j, true, p.max.x(), low, high});
        }
        if (std::abs(p.max.y() - q.min.y()) < kTouch) {
          const double low = std::max(p.min.x(), q.min.x()), high = std::min(p.max.x(), q.max.x());
          if (high - low >= min_span_m - kTouch)
            walls.push_back({i, j, false, p.max.y(), low, high});
        }
      }
    }
  }
  return walls;
}

}  // namespace sceam
