#include "sceam/peaks/prominence_peaks.hpp"

#include <gtest/gtest.h>

#include <queue>
#include <random>

namespace sceam {
namespace {

// Prominence by definition: the highest bottleneck over all 8-connected paths from the
// summit to any cell flooded before it (higher, or equal and earlier in row-major order).
std::vector<ProminentPeak> BruteForce(const MeshValues& heights, const MeshMask& mask) {
  const int h = static_cast<int>(heights.rows());
  const int w = static_cast<int>(heights.cols());
  auto before = [&](int a, int b) {  // a is flooded before b
    const float ha = heights.data()[a];
    const float hb = heights.data()[b];
    return ha > hb || (ha == hb && a < b);
  };
  float lowest = 1e30f;
  for (int i = 0; i < h * w; ++i)
    if (mask.data()[i]) lowest = std::min(lowest, heights.data()[i]);
  std::vector<std::pair<double, int>> found;
  for (int start = 0; start < h * w; ++start) {
    if (!mask.data()[start]) continue;
    bool summit = true;
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        const int r = start / w + dr, c = start % w + dc;
        if ((dr || dc) && r >= 0 && c >= 0 && r < h && c < w && mask(r, c) &&
            before(r * w + c, start))
          summit = false;
      }
    if (!summit) continue;
    // Widest-path search: best[i] = max over paths of the path's minimum height.
    std::vector<float> best(h * w, -1e30f);
    std::priority_queue<std::pair<float, int>> queue;
    best[start] = heights.data()[start];
    queue.push({best[start], start});
    float saddle = -1e30f;
    bool reached_higher = false;
    while (!queue.empty()) {
      auto [bottleneck, cell] = queue.top();
      queue.pop();
      if (bottleneck < best[cell]) continue;
      if (before(cell, start)) {
        saddle = bottleneck;
        reached_higher = true;
        break;
      }
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) {
          const int r = cell / w + dr, c = cell % w + dc;
          if (!(dr || dc) || r < 0 || c < 0 || r >= h || c >= w || !mask(r, c)) continue;
          const float through = std::min(bottleneck, heights(r, c));
          if (through > best[r * w + c]) {
            best[r * w + c] = through;
            queue.push({through, r * w + c});
          }
        }
    }
    const double height = heights.data()[start];
    found.push_back({reached_higher ? height - saddle : height - lowest, start});
  }
  std::vector<ProminentPeak> peaks;
  for (auto [prominence, index] : found) {
    peaks.push_back({{index / w, index % w}, heights.data()[index], prominence});
  }
  std::stable_sort(peaks.begin(), peaks.end(), [&](const ProminentPeak& a, const ProminentPeak& b) {
    return before(a.cell.row * w + a.cell.col, b.cell.row * w + b.cell.col);
  });
  return peaks;
}

TEST(ProminentPeaksTest, MatchesWidestPathOracleOnRandomTerrain) {
  for (std::uint64_t seed = 0; seed < 25; ++seed) {
    std::mt19937_64 generator(seed);
    std::uniform_int_distribution<int> level(0, seed % 2 ? 6 : 1000);
    std::bernoulli_distribution masked(0.15);
    MeshValues heights(14, 17);
    MeshMask mask(14, 17);
    for (Eigen::Index i = 0; i < heights.size(); ++i) {
      heights.data()[i] = static_cast<float>(level(generator)) / 10.0f;
      mask.data()[i] = !masked(generator);
    }
    const std::vector<ProminentPeak> fast = ProminentPeaks(heights, mask, 0.0, -1.0);
    const std::vector<ProminentPeak> slow = BruteForce(heights, mask);
    ASSERT_EQ(fast.size(), slow.size()) << "seed " << seed;
    for (std::size_t i = 0; i < fast.size(); ++i) {
      EXPECT_EQ(fast[i].cell, slow[i].cell) << "seed " << seed << " peak " << i;
      EXPECT_NEAR(fast[i].prominence, slow[i].prominence, 1e-6) << "seed " << seed << " peak " << i;
    }
  }
}

TEST(ProminentPeaksTest, TwoHillsJoinedByASaddle) {
  // Heights along one row: hill of 3 at col 2, saddle 1 at col 5, hill of 2 at col 8.
  MeshValues heights(1, 11);
  heights << 0, 2, 3, 2, 1.5f, 1, 1.5f, 1.8f, 2, 1, 0;
  const MeshMask mask = MeshMask::Constant(1, 11, true);
  const std::vector<ProminentPeak> peaks = ProminentPeaks(heights, mask, 0.5, 0.0);
  ASSERT_EQ(peaks.size(), 2u);
  EXPECT_EQ(peaks[0].cell.col, 2);
  EXPECT_NEAR(peaks[0].prominence, 3.0, 1e-6);
  EXPECT_EQ(peaks[1].cell.col, 8);
  EXPECT_NEAR(peaks[1].prominence, 1.0, 1e-6);
  EXPECT_EQ(ProminentPeaks(heights, mask, 1.5, 0.0).size(), 1u);
  EXPECT_EQ(ProminentPeaks(heights, mask, 0.5, 2.5).size(), 1u);
}

TEST(ProminentPeaksTest, MaskedCellsSeparateRegions) {
  MeshValues heights(1, 5);
  heights << 1, 2, 9, 2, 1;
  MeshMask mask(1, 5);
  mask << true, true, false, true, true;
  // The wall at col 2 splits the row: each side's summit stands on its own.
  EXPECT_EQ(ProminentPeaks(heights, mask, 0.5, 0.0).size(), 2u);
}

}  // namespace
}  // namespace sceam
