#include "sceam/peaks/plateau_centre.hpp"

#include <limits>
#include <vector>

namespace sceam {

MeshCell CentreOfPlateau(const MeshValues& depth, const MeshMask& inside, const MeshCell& peak,
                         double tolerance_m) {
  const int rows = static_cast<int>(depth.rows());
  const int cols = static_cast<int>(depth.cols());
  const float floor_value = depth(peak.row, peak.col) - static_cast<float>(tolerance_m);
  std::vector<bool> reached(static_cast<std::size_t>(rows) * cols, false);
  std::vector<MeshCell> plateau{peak};
  reached[static_cast<std::size_t>(peak.row) * cols + peak.col] = true;
  double row_sum = 0.0;
  double col_sum = 0.0;
  for (std::size_t next = 0; next < plateau.size(); ++next) {
    const MeshCell cell = plateau[next];
    row_sum += cell.row;
    col_sum += cell.col;
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        const int r = cell.row + dr;
        const int c = cell.col + dc;
        if (r < 0 || r >= rows || c < 0 || c >= cols) continue;
        const std::size_t index = static_cast<std::size_t>(r) * cols + c;
        if (reached[index] || !inside(r, c) || depth(r, c) < floor_value) continue;
        reached[index] = true;
        plateau.push_back({r, c});
      }
    }
  }
  const double centre_row = row_sum / plateau.size();
  const double centre_col = col_sum / plateau.size();
  MeshCell central = peak;
  double nearest = std::numeric_limits<double>::infinity();
  for (const MeshCell& cell : plateau) {  // breadth-first order: ties go to the nearer cell
    const double squared = (cell.row - centre_row) * (cell.row - centre_row) +
                           (cell.col - centre_col) * (cell.col - centre_col);
    if (squared < nearest) {
      nearest = squared;
      central = cell;
    }
  }
  return central;
}

}  // namespace sceam
