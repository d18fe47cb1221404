#include "sceam/grid/frontier_cells.hpp"

#include <cmath>

namespace sceam {

std::vector<CellIndex> FrontierCells(const OccupancyGrid& grid) {
  const auto free_below = static_cast<float>(LogOddsFromProbability(grid.options().free_threshold));
  const std::vector<float> log_odds = grid.LogOddsValues();
  const int width = grid.width(), height = grid.height();
  auto unknown = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= width || y >= height) return true;
    return std::isnan(log_odds[static_cast<std::size_t>(y) * width + x]);
  };
  std::vector<CellIndex> frontier;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      if (!(log_odds[static_cast<std::size_t>(y) * width + x] < free_below)) continue;
      if (unknown(x - 1, y) || unknown(x + 1, y) || unknown(x, y - 1) || unknown(x, y + 1)) {
        frontier.push_back({grid.origin().x + x, grid.origin().y + y});
      }
    }
  }
  return frontier;
}

}  // namespace sceam
