#include "sceam/peaks/prominence_peaks.hpp"

#include <algorithm>
#include <numeric>

namespace sceam {
namespace {

class DisjointSets {
 public:
  explicit DisjointSets(std::size_t size) : parent_(size) {
    std::iota(parent_.begin(), parent_.end(), 0);
  }
  int Find(int item) {
    while (parent_[item] != item) {
      parent_[item] = parent_[parent_[item]];
      item = parent_[item];
    }
    return item;
  }
  void Attach(int child_root, int parent_root) { parent_[child_root] = parent_root; }

 private:
  std::vector<int> parent_;
};

}  // namespace

std::vector<ProminentPeak> ProminentPeaks(const MeshValues& heights, const MeshMask& mask,
                                          double min_prominence, double min_height) {
  const int height = static_cast<int>(heights.rows());
  const int width = static_cast<int>(heights.cols());
  std::vector<int> order;
  for (int index = 0; index < height * width; ++index) {
    if (mask(index / width, index % width)) order.push_back(index);
  }
  auto value = [&](int index) {
    return static_cast<double>(heights(index / width, index % width));
  };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return value(a) > value(b); });

  DisjointSets regions(static_cast<std::size_t>(height) * width);
  std::vector<int> peak_of_root(static_cast<std::size_t>(height) * width, -1);
  std::vector<double> prominence(static_cast<std::size_t>(height) * width, -1.0);
  std::vector<bool> flooded(static_cast<std::size_t>(height) * width, false);
  // A peak is "higher" than another when it was flooded first: value, then scan order.
  std::vector<int> rank(static_cast<std::size_t>(height) * width, 0);
  for (std::size_t i = 0; i < order.size(); ++i) rank[order[i]] = static_cast<int>(i);

  std::vector<bool> summit(static_cast<std::size_t>(height) * width, false);
  std::vector<int> neighbour_roots;
  for (int index : order) {
    flooded[index] = true;
    neighbour_roots.clear();
    const int row = index / width;
    const int col = index % width;
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        const int r = row + dr;
        const int c = col + dc;
        if ((dr == 0 && dc == 0) || r < 0 || c < 0 || r >= height || c >= width) continue;
        if (!flooded[r * width + c]) continue;
        const int root = regions.Find(r * width + c);
        if (std::find(neighbour_roots.begin(), neighbour_roots.end(), root) ==
            neighbour_roots.end()) {
          neighbour_roots.push_back(root);
        }
      }
    }
    if (neighbour_roots.empty()) {
      summit[index] = true;
      peak_of_root[index] = index;
      continue;
    }
    // The cell joins the region with the highest peak; every other region it touches
    // ends here, so this cell is their saddle.
    const int survivor = *std::min_element(
        neighbour_roots.begin(), neighbour_roots.end(),
        [&](int a, int b) { return rank[peak_of_root[a]] < rank[peak_of_root[b]]; });
    regions.Attach(index, survivor);
    for (int root : neighbour_roots) {
      if (root == survivor) continue;
      prominence[peak_of_root[root]] = value(peak_of_root[root]) - value(index);
      regions.Attach(root, survivor);
    }
  }
  // Region summits never met a higher peak.
  double lowest = order.empty() ? 0.0 : value(order.back());
  std::vector<ProminentPeak> peaks;
  for (int index : order) {
    if (!summit[index]) continue;
    double peak_prominence = prominence[index];
    if (peak_prominence < 0.0) peak_prominence = value(index) - lowest;
    if (peak_prominence >= min_prominence && value(index) >= min_height) {
      peaks.push_back({{index / width, index % width}, value(index), peak_prominence});
    }
  }
  return peaks;
}

}  // namespace sceam
