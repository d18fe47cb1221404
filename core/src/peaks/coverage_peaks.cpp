#include "sceam/peaks/coverage_peaks.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sceam {
namespace {

// The cells on straight lines from a cell's centre up to radius_m, as offsets in cells,
// ray by ray: steps of half a cell along rays spaced so that neighbouring rays are at
// most half a cell apart at the far end. The same for every cell of a grid, so computed
// once for all the peaks.
std::vector<std::vector<MeshCell>> RayFan(const MeshGrid& grid, double radius_m) {
  const double cell_width = grid.CellWidth();
  const double cell_height = grid.CellHeight();
  const double step = 0.5 * std::min(cell_width, cell_height);
  const int rays =
      std::max(8, static_cast<int>(std::ceil(2.0 * std::numbers::pi * radius_m / step)));
  const int steps = static_cast<int>(std::ceil(radius_m / step));
  std::vector<std::vector<MeshCell>> fan(rays);
  for (int ray = 0; ray < rays; ++ray) {
    const double angle = 2.0 * std::numbers::pi * ray / rays;
    for (int k = 1; k <= steps; ++k) {
      const MeshCell offset{static_cast<int>(std::lround(k * step * std::sin(angle) / cell_height)),
                            static_cast<int>(std::lround(k * step * std::cos(angle) / cell_width))};
      if (fan[ray].empty() || fan[ray].back() != offset) fan[ray].push_back(offset);
    }
  }
  return fan;
}

// Marks the interior cells the fan reaches from `origin`, each ray up to the first cell
// outside.
void MarkSeen(const MeshMask& inside, const std::vector<std::vector<MeshCell>>& fan,
              const MeshCell& origin, MeshMask& seen) {
  seen(origin.row, origin.col) = true;
  for (const std::vector<MeshCell>& ray : fan) {
    for (const MeshCell& offset : ray) {
      const int row = origin.row + offset.row;
      const int col = origin.col + offset.col;
      if (col < 0 || row < 0 || col >= inside.cols() || row >= inside.rows() || !inside(row, col))
        break;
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
  const std::vector<std::vector<MeshCell>> fan = RayFan(grid, radius_m);
  for (const MeshCell& peak : peaks) MarkSeen(inside, fan, peak, seen);
  // Cells only ever become seen, so the deepest unseen cell is the next unseen one in
  // order of depth (row-major first among equals: the sort is stable).
  std::vector<MeshCell> candidates;
  for (int r = 0; r < grid.height; ++r) {
    for (int c = 0; c < grid.width; ++c) {
      if (inside(r, c) && depth(r, c) >= static_cast<float>(min_depth_m))
        candidates.push_back({r, c});
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(), [&](const MeshCell& a, const MeshCell& b) {
    return depth(a.row, a.col) > depth(b.row, b.col);
  });
  for (const MeshCell& deepest : candidates) {
    if (seen(deepest.row, deepest.col)) continue;
    // The climb may end on a seen ridge (an L-shape's arm rises into the big room only
    // after a level stretch); that is where the arm's viewpoint belongs.
    const MeshCell peak = ClimbToRidge(depth, inside, grid, deepest);
    if (std::find(peaks.begin(), peaks.end(), peak) == peaks.end()) {
      peaks.push_back(peak);
      MarkSeen(inside, fan, peak, seen);
    }
  }
  return peaks;
}

}  // namespace sceam
