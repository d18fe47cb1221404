#pragma once

#include <vector>

#include "sceam/gp/mesh.hpp"

namespace sceam {

struct MeshCell {
  int row = 0;
  int col = 0;
  friend bool operator==(const MeshCell&, const MeshCell&) = default;
};

struct LocalMaximumOptions {
  int min_distance = 1;
  double threshold_abs = 0.0;
  double threshold_rel = 0.0;
  bool exclude_border = false;
};

// scikit-image 0.19's peak_local_max for a 2-d image, rule for rule: a cell is a peak
// when it equals the maximum of its (2d+1)² window (cells beyond the image count as 0)
// and exceeds max(threshold_abs, threshold_rel · max); an image whose every cell passes
// the window test has none; with exclude_border, peaks closer than d to an edge go;
// then, highest first (ties in row-major order), each kept peak removes the later ones
// closer than d in Chebyshev distance.
std::vector<MeshCell> PeakLocalMax(const MeshValues& image, const LocalMaximumOptions& options);

}  // namespace sceam
