#pragma once

// Exact grid traversal of a segment (Amanatides & Woo, "A fast voxel traversal algorithm
// for ray tracing", Eurographics 1987), in cell units: cell (i, j) is the square
// [i, i + 1) x [j, j + 1). Visits every cell whose interior the segment crosses, from the
// start's cell to the end's cell, each once, in order. Templated so that the visitor is
// inlined into the grid's update loop.

#include <cmath>
#include <cstdlib>
#include <limits>

namespace sceam {

template <typename Visit>
void TraceCells(double x0, double y0, double x1, double y1, Visit&& visit) {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  int ix = static_cast<int>(std::floor(x0));
  int iy = static_cast<int>(std::floor(y0));
  const int end_x = static_cast<int>(std::floor(x1));
  const int end_y = static_cast<int>(std::floor(y1));
  const double dx = x1 - x0;
  const double dy = y1 - y0;
  const int step_x = dx > 0.0 ? 1 : -1;
  const int step_y = dy > 0.0 ? 1 : -1;
  const double delta_x = dx != 0.0 ? std::abs(1.0 / dx) : kInfinity;
  const double delta_y = dy != 0.0 ? std::abs(1.0 / dy) : kInfinity;
  // Parameter t in [0, 1] along the segment at which the next vertical/horizontal cell
  // border is crossed.
  double next_x = dx > 0.0 ? (ix + 1 - x0) * delta_x : dx < 0.0 ? (x0 - ix) * delta_x : kInfinity;
  double next_y = dy > 0.0 ? (iy + 1 - y0) * delta_y : dy < 0.0 ? (y0 - iy) * delta_y : kInfinity;
  // A fixed number of steps ends exactly in the end cell even when rounding makes the
  // border parameters disagree with floor(x1) by an ulp.
  int steps = std::abs(end_x - ix) + std::abs(end_y - iy);
  visit(ix, iy);
  while (steps-- > 0) {
    if (next_x < next_y ? ix != end_x : iy == end_y) {
      ix += step_x;
      next_x += delta_x;
    } else {
      iy += step_y;
      next_y += delta_y;
    }
    visit(ix, iy);
  }
}

// Clips the segment to the box [0, width] x [0, height] (Liang-Barsky). Returns false when
// nothing is left; sets end_clipped when the end point was moved.
bool ClipSegment(double width, double height, double& x0, double& y0, double& x1, double& y1,
                 bool& end_clipped);

}  // namespace sceam
