#include "sceam/peaks/peak_local_max.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace sceam {
namespace {

// peak_local_max by the letter: full window scan per cell, then quadratic spacing.
std::vector<MeshCell> BruteForce(const MeshValues& image, const LocalMaximumOptions& options) {
  const int h = static_cast<int>(image.rows());
  const int w = static_cast<int>(image.cols());
  const int d = options.min_distance;
  const double threshold =
      std::max(options.threshold_abs, options.threshold_rel * image.maxCoeff());
  std::vector<MeshCell> candidates;
  bool every_cell_is_window_max = true;
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      float window_max = -1e30f;
      for (int rr = r - d; rr <= r + d; ++rr) {
        for (int cc = c - d; cc <= c + d; ++cc) {
          const bool beyond = rr < 0 || cc < 0 || rr >= h || cc >= w;
          window_max = std::max(window_max, beyond ? 0.0f : image(rr, cc));
        }
      }
      const bool is_max = image(r, c) == window_max;
      every_cell_is_window_max &= is_max;
      const int border = options.exclude_border ? d : 0;
      const bool in_border = r < border || c < border || r >= h - border || c >= w - border;
      if (is_max && image(r, c) > threshold && !in_border) candidates.push_back({r, c});
    }
  }
  if (every_cell_is_window_max && d > 0) return {};
  std::stable_sort(candidates.begin(), candidates.end(), [&](const MeshCell& a, const MeshCell& b) {
    return image(a.row, a.col) > image(b.row, b.col);
  });
  std::vector<MeshCell> kept;
  for (const MeshCell& p : candidates) {
    bool close = false;
    for (const MeshCell& q : kept)
      close |= std::max(std::abs(p.row - q.row), std::abs(p.col - q.col)) < d;
    if (!close) kept.push_back(p);
  }
  return kept;
}

struct Case {
  int height;
  int width;
  int levels;  // few levels make plateaus and ties
  LocalMaximumOptions options;
};

class PeakLocalMaxTest : public ::testing::TestWithParam<Case> {};

TEST_P(PeakLocalMaxTest, MatchesFullScanOnSeededRandomImages) {
  const Case& c = GetParam();
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    std::mt19937_64 generator(seed);
    std::uniform_int_distribution<int> level(0, c.levels);
    MeshValues image(c.height, c.width);
    for (Eigen::Index i = 0; i < image.size(); ++i)
      image.data()[i] = static_cast<float>(level(generator)) / c.levels;
    EXPECT_EQ(PeakLocalMax(image, c.options), BruteForce(image, c.options)) << "seed " << seed;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Settings, PeakLocalMaxTest,
    ::testing::Values(
        Case{20, 20, 1000, {.min_distance = 2, .threshold_abs = 0.3}},
        Case{31, 17, 5, {.min_distance = 3, .threshold_abs = 0.1}},
        Case{25, 25, 1000, {.min_distance = 4, .threshold_rel = 0.5, .exclude_border = true}},
        Case{16, 40, 3, {.min_distance = 1, .threshold_abs = 0.0}},
        Case{12, 12, 1000, {.min_distance = 0, .threshold_abs = 0.9}},
        Case{50, 50, 100, {.min_distance = 10, .threshold_abs = 0.3}}));

TEST(PeakLocalMaxEdgeTest, FlatImageHasNoPeaks) {
  EXPECT_TRUE(PeakLocalMax(MeshValues::Constant(10, 10, 0.5f), {.min_distance = 2}).empty());
}

TEST(PeakLocalMaxEdgeTest, CornerPeakSurvivesWithoutBorderExclusion) {
  MeshValues image = MeshValues::Zero(10, 10);
  image(0, 0) = 1.0f;
  EXPECT_EQ(PeakLocalMax(image, {.min_distance = 3}), (std::vector<MeshCell>{{0, 0}}));
  EXPECT_TRUE(PeakLocalMax(image, {.min_distance = 3, .exclude_border = true}).empty());
}

}  // namespace
}  // namespace sceam
