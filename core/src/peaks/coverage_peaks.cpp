#include "sceam/peaks/coverage_peaks.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sceam {
namespace {

// Marks the interior cells on straight lines from `origin` up to radius_m, stepping half
// a cell along rays spaced so that neighbouring rays are at most half a cell apart at
// the far end.
void MarkSeen(const MeshMask& inside, const MeshGrid& grid, const MeshCell& origin, double radius_m,
              MeshMask& seen) {
  const double cell_width = grid.CellWidth();
  const double cell_height = grid.CellHeight();
  const double step = 0.5 * std::min(cell_width, cell_height);
  const int rays =
      std::max(8, static_cast<int>(std::ceil(2.0 * std::numbers::pi * radius_m / step)));
  const int steps = static_cast<int>(std::ceil(radius_m / step));
  const Point2 start = grid.CellCenter(origin.col, origin.row);
  seen(origin.row, origin.col) = true;
  for (int ray = 0; ray < rays; ++ray) {
    const double angle = 2.0 * std::numbers::pi * ray / rays;
    const Point2 direction(std::cos(angle), std::sin(angle));
    for (int k = 1; k <= steps; ++k) {
      const Point2 p = start + direction * (k * step);
      const int col = static_cast<int>(std::lround((p.x() - grid.box.min.x()) / cell_width));
      const int row = static_cast<int>(std::lround((p.y() - grid.box.min.y()) / cell_height));
      if (col < 0 || row < 0 || col >= grid.width || row >= grid.height || !inside(row, col)) break;
      seen(row, col) = true;
    }
  }
}

// Steepest ascent that stops where the ground levels out: a distance field rises at
// slope 1 away from a wall and at 0.71 along a corner's bisector, but barely along a
// ridge, so a slope below kRidgeSlope means the cell is on the room's medial ridge.
MeshCell ClimbToRidge(const MeshValues& depth, const MeshMask& inside, const MeshGrid& grid,
                      MeshCell cell) {
  constexpr double kRidgeSlope = 0.6;
  for (;;) {
    MeshCell best = cell;
    double best_slope = kRidgeSlope;
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        const int r = cell.row + dr;
        const int c = cell.col + dc;
        if ((dr == 0 && dc == 0) || r < 0 || c < 0 || r >= depth.rows() || c >= depth.cols() ||
            !inside(r, c)) {
          continue;
        }
        const double run = std::hypot(dc * grid.CellWidth(), dr * grid.CellHeight());
        const double slope = (depth(r, c) - depth(cell.row, cell.col)) / run;
        if (slope > best_slope) {
          best_slope = slope;
          best = {r, c};
        }
      }
    }
    if (best == cell) return cell;
    cell = best;
  }
}

}  // namespace

std::vector<MeshCell> AddCoveragePeaks(const MeshValues& depth, const MeshMask& inside,
                                       const MeshGrid& grid, std::vector<MeshCell> peaks,
                                       double radius_m, double min_depth_m) {
  if (radius_m <= 0.0 || grid.width < 2 || grid.height < 2) return peaks;
  MeshMask seen = MeshMask::Constant(grid.height, grid.width, false);
  for (const MeshCell& peak : peaks) MarkSeen(inside, grid, peak, radius_m, seen);
  for (;;) {
    // The deepest unseen cell (row-major first among equals).
    MeshCell deepest{-1, -1};
    float deepest_value = static_cast<float>(min_depth_m);
    for (int r = 0; r < grid.height; ++r) {
      for (int c = 0; c < grid.width; ++c) {
        if (inside(r, c) && !seen(r, c) && depth(r, c) >= deepest_value &&
            (deepest.row < 0 || depth(r, c) > deepest_value)) {
          deepest = {r, c};
          deepest_value = depth(r, c);
        }
      }
    }
    if (deepest.row < 0) return peaks;
    // The climb may end on a seen ridge (an L-shape's arm rises into the big room only
    // after a level stretch); that is where the arm's viewpoint belongs.
    const MeshCell peak = ClimbToRidge(depth, inside, grid, deepest);
    if (std::find(peaks.begin(), peaks.end(), peak) == peaks.end()) {
      peaks.push_back(peak);
      MarkSeen(inside, grid, peak, radius_m, seen);
    }
    seen(deepest.row, deepest.col) = true;  // progress even when nothing new was added
  }
}

}  // namespace sceam
