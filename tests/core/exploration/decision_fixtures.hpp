#pragma once

#include <vector>

#include "sceam/geometry/polygon.hpp"
#include "sceam/grid/grid_raster.hpp"

namespace sceam::testing {

// Two 8 m x 8 m rooms side by side: room A is x in [0, 8], room B x in [8.2, 16.2]; the
// 0.2 m wall between them has a 1 m door at y in [3.5, 4.5].
inline MultiPolygon TwoRooms() {
  return {Polygon{Ring{{0, 0},
                       {8, 0},
                       {8, 3.5},
                       {8.2, 3.5},
                       {8.2, 0},
                       {16.2, 0},
                       {16.2, 8},
                       {8.2, 8},
                       {8.2, 4.5},
                       {8, 4.5},
                       {8, 8},
                       {0, 8}},
                  {}}};
}

inline MultiPolygon Box(double x0, double y0, double x1, double y1) {
  return {Polygon{Ring{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {}}};
}

// Trajectory nodes every 0.1 m along the straight line from a to b.
inline std::vector<Point2> NodesAlong(const Point2& a, const Point2& b) {
  std::vector<Point2> nodes;
  const int steps = static_cast<int>((b - a).norm() / 0.1);
  for (int i = 0; i <= steps; ++i) nodes.push_back(a + (b - a) * (static_cast<double>(i) / steps));
  return nodes;
}

}  // namespace sceam::testing
