#include "sceam/grid/ray_casting.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace sceam {
namespace {

using Cells = std::vector<std::pair<int, int>>;

// The obvious oracle: the cells of many points along the segment, in order.
Cells NaiveCells(double x0, double y0, double x1, double y1) {
  Cells cells;
  constexpr int kSamples = 200'000;
  for (int i = 0; i <= kSamples; ++i) {
    const double t = static_cast<double>(i) / kSamples;
    const std::pair<int, int> cell{static_cast<int>(std::floor(x0 + t * (x1 - x0))),
                                   static_cast<int>(std::floor(y0 + t * (y1 - y0)))};
    if (cells.empty() || cells.back() != cell) cells.push_back(cell);
  }
  return cells;
}

Cells TracedCells(double x0, double y0, double x1, double y1) {
  Cells cells;
  TraceCells(x0, y0, x1, y1, [&](int x, int y) { cells.emplace_back(x, y); });
  return cells;
}

class RayCastingTest : public ::testing::Test {};

TEST_F(RayCastingTest, MatchesDenseSamplingOnRandomSegments) {
  std::mt19937_64 engine(7);
  std::uniform_real_distribution<double> coordinate(-40.0, 40.0);
  for (int trial = 0; trial < 300; ++trial) {
    const double x0 = coordinate(engine), y0 = coordinate(engine);
    const double x1 = coordinate(engine), y1 = coordinate(engine);
    const Cells traced = TracedCells(x0, y0, x1, y1);
    const Cells naive = NaiveCells(x0, y0, x1, y1);
    // Dense sampling can miss a corner clipped by less than a sample step: every sampled
    // cell must be traced, in order, and the traversal may only add 4-connected steps.
    std::set<std::pair<int, int>> traced_set(traced.begin(), traced.end());
    ASSERT_EQ(traced_set.size(), traced.size()) << "a cell was visited twice";
    for (const auto& cell : naive) ASSERT_TRUE(traced_set.count(cell)) << "trial " << trial;
    ASSERT_LE(traced.size(), naive.size() + naive.size() / 50 + 1);
    for (std::size_t i = 1; i < traced.size(); ++i) {
      ASSERT_EQ(std::abs(traced[i].first - traced[i - 1].first) +
                    std::abs(traced[i].second - traced[i - 1].second),
                1);
    }
    EXPECT_EQ(traced.front(), naive.front());
    EXPECT_EQ(traced.back(), naive.back());
  }
}

TEST_F(RayCastingTest, HandlesAxisAlignedAndDegenerateSegments) {
  EXPECT_EQ(TracedCells(0.5, 0.5, 0.7, 0.2), (Cells{{0, 0}}));
  EXPECT_EQ(TracedCells(0.5, 2.5, 3.5, 2.5), (Cells{{0, 2}, {1, 2}, {2, 2}, {3, 2}}));
  EXPECT_EQ(TracedCells(1.5, 0.5, 1.5, -1.5), (Cells{{1, 0}, {1, -1}, {1, -2}}));
}

TEST_F(RayCastingTest, ClipsSegmentsToTheGrid) {
  double x0 = -5, y0 = 2, x1 = 15, y1 = 2;
  bool end_clipped = false;
  ASSERT_TRUE(ClipSegment(10, 4, x0, y0, x1, y1, end_clipped));
  EXPECT_TRUE(end_clipped);
  EXPECT_NEAR(x0, 0.0, 1e-6);
  EXPECT_NEAR(x1, 10.0, 1e-6);
  EXPECT_LT(x1, 10.0);  // floor() stays inside

  x0 = 1, y0 = 1, x1 = 2, y1 = 3;
  ASSERT_TRUE(ClipSegment(10, 4, x0, y0, x1, y1, end_clipped));
  EXPECT_FALSE(end_clipped);
  EXPECT_EQ(x1, 2.0);

  x0 = -1, y0 = 5, x1 = 11, y1 = 6;
  EXPECT_FALSE(ClipSegment(10, 4, x0, y0, x1, y1, end_clipped));
}

}  // namespace
}  // namespace sceam
