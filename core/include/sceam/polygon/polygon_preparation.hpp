#pragma once

#include "sceam/geometry/polygon.hpp"

namespace sceam {

// The method's map preparation (its Algorithm 1): a negative buffer keeps viewpoints and
// training points off the walls, then Douglas–Peucker removes the buffer's arc vertices.
struct PrepOptions {
  double buffer_m = -0.25;             // beta; 0 disables
  double simplify_tolerance_m = 0.04;  // gamma; 0 disables
};

// Empty when nothing is left (a plan narrower than twice the buffer).
MultiPolygon PreparePolygon(const MultiPolygon& polygons, const PrepOptions& options);

}  // namespace sceam
