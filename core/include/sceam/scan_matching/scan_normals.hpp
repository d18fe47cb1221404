#pragma once

#include <vector>

#include "sceam/geometry/polygon.hpp"

namespace sceam {

// Unit normals of points given in scan order, from the principal axis of each point's
// neighbours within `window` places that lie within max_gap_m of it: O(n), where a k-d
// tree's radius search would cost a query per point. (0, 0) where a point has no such
// neighbour: it cannot anchor a point-to-line residual.
std::vector<Point2> ScanOrderNormals(const std::vector<Point2>& points, int window = 2,
                                     double max_gap_m = 0.3);

}  // namespace sceam
