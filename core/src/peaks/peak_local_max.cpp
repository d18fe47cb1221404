#include "sceam/peaks/peak_local_max.hpp"

#include <algorithm>
#include <cstdlib>
#include <numeric>

namespace sceam {
namespace {

// Separable running maximum over a (2d+1) window with constant 0 padding: rows first,
// then columns, O(cells · d).
MeshValues MaximumFilter(const MeshValues& image, int radius) {
  const int height = static_cast<int>(image.rows());
  const int width = static_cast<int>(image.cols());
  auto padded_max = [](float value, bool beyond_edge) {
    return beyond_edge ? std::max(value, 0.0f) : value;
  };
  MeshValues horizontal(height, width);
  for (int r = 0; r < height; ++r) {
    for (int c = 0; c < width; ++c) {
      const int first = c - radius;
      const int last = c + radius;
      float maximum =
          image.row(r)
              .segment(std::max(first, 0), std::min(last, width - 1) - std::max(first, 0) + 1)
              .maxCoeff();
      horizontal(r, c) = padded_max(maximum, first < 0 || last >= width);
    }
  }
  MeshValues filtered(height, width);
  for (int c = 0; c < width; ++c) {
    for (int r = 0; r < height; ++r) {
      const int first = r - radius;
      const int last = r + radius;
      float maximum =
          horizontal.col(c)
              .segment(std::max(first, 0), std::min(last, height - 1) - std::max(first, 0) + 1)
              .maxCoeff();
      filtered(r, c) = padded_max(maximum, first < 0 || last >= height);
    }
  }
  return filtered;
}

}  // namespace

std::vector<MeshCell> PeakLocalMax(const MeshValues& image, const LocalMaximumOptions& options) {
  std::vector<MeshCell> peaks;
  if (image.size() == 0) return peaks;
  const int height = static_cast<int>(image.rows());
  const int width = static_cast<int>(image.cols());
  const int distance = std::max(options.min_distance, 0);
  const double threshold = std::max(options.threshold_abs,
                                    options.threshold_rel * static_cast<double>(image.maxCoeff()));

  const MeshValues filtered = distance > 0 ? MaximumFilter(image, distance) : image;
  if ((image == filtered).all() && distance > 0) return peaks;
  const int border = options.exclude_border ? distance : 0;
  for (int r = border; r < height - border; ++r) {
    for (int c = border; c < width - border; ++c) {
      if (image(r, c) == filtered(r, c) && image(r, c) > threshold) peaks.push_back({r, c});
    }
  }
  std::stable_sort(peaks.begin(), peaks.end(), [&image](const MeshCell& a, const MeshCell& b) {
    return image(a.row, a.col) > image(b.row, b.col);
  });
  if (distance <= 1) return peaks;  // Chebyshev distance between distinct cells is ≥ 1

  // Greedy spacing: a spatial hash of accepted peaks with buckets of the spacing's size.
  std::vector<MeshCell> kept;
  const int bucket_rows = height / distance + 1;
  const int bucket_cols = width / distance + 1;
  std::vector<std::vector<int>> buckets(static_cast<std::size_t>(bucket_rows) * bucket_cols);
  for (const MeshCell& peak : peaks) {
    const int bucket_row = peak.row / distance;
    const int bucket_col = peak.col / distance;
    bool too_close = false;
    for (int br = std::max(bucket_row - 1, 0);
         br <= std::min(bucket_row + 1, bucket_rows - 1) && !too_close; ++br) {
      for (int bc = std::max(bucket_col - 1, 0);
           bc <= std::min(bucket_col + 1, bucket_cols - 1) && !too_close; ++bc) {
        for (int index : buckets[static_cast<std::size_t>(br) * bucket_cols + bc]) {
          const MeshCell& other = kept[index];
          if (std::max(std::abs(other.row - peak.row), std::abs(other.col - peak.col)) < distance) {
            too_close = true;
            break;
          }
        }
      }
    }
    if (too_close) continue;
    buckets[static_cast<std::size_t>(bucket_row) * bucket_cols + bucket_col].push_back(
        static_cast<int>(kept.size()));
    kept.push_back(peak);
  }
  return kept;
}

}  // namespace sceam
