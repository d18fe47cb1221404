#include "sceam/scan_matching/point_map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "sceam/scan_matching/scan_normals.hpp"

namespace sceam {
namespace {

class PointMapTest : public ::testing::Test {};

TEST_F(PointMapTest, FirstPointKeepsItsCell) {
  PointMap map(0.1, 4.0);
  EXPECT_EQ(map.Insert({{0.01, 0.01}, {0.05, 0.05}, {0.15, 0.0}}, {{0, 1}, {1, 0}, {0, 1}}), 2u);
  ASSERT_EQ(map.size(), 2u);
  EXPECT_EQ(map.points()[0], Point2(0.01, 0.01));
  EXPECT_EQ(map.normals()[0], Point2(0, 1));
  EXPECT_EQ(map.Insert({{0.09, 0.09}}, {{1, 0}}), 0u);  // same cell as the first
}

TEST_F(PointMapTest, GatherMatchesBruteForceWithinTheRadius) {
  std::mt19937_64 engine(17);
  std::uniform_real_distribution<double> coordinate(-30.0, 30.0);
  std::vector<Point2> points, normals;
  for (int i = 0; i < 5000; ++i) {
    points.emplace_back(coordinate(engine), coordinate(engine));
    normals.emplace_back(1.0, 0.0);
  }
  PointMap map(0.05, 4.0);
  map.Insert(points, normals);
  const Point2 centre(3.0, -7.0);
  std::vector<Point2> gathered, gathered_normals;
  map.Gather(centre, 10.0, gathered, gathered_normals);
  EXPECT_EQ(gathered.size(), gathered_normals.size());
  std::size_t within = 0, gathered_within = 0;
  for (const Point2& p : map.points()) within += (p - centre).norm() <= 10.0;
  for (const Point2& p : gathered) gathered_within += (p - centre).norm() <= 10.0;
  // Whole tiles are gathered: every point within the radius, and some beyond it.
  EXPECT_EQ(gathered_within, within);
  EXPECT_LT(gathered.size(), map.size());
}

TEST_F(PointMapTest, ScanOrderNormalsAreWallNormals) {
  // A wall along y = 2 and one along x = 3, sampled in scan order, with a gap between.
  std::vector<Point2> points;
  for (int i = 0; i < 20; ++i) points.emplace_back(0.1 * i, 2.0);
  for (int i = 0; i < 20; ++i) points.emplace_back(3.0, 0.5 + 0.1 * i);
  points.emplace_back(10.0, 10.0);  // isolated
  const std::vector<Point2> normals = ScanOrderNormals(points);
  EXPECT_NEAR(std::abs(normals[5].y()), 1.0, 1e-9);
  EXPECT_NEAR(std::abs(normals[30].x()), 1.0, 1e-9);
  EXPECT_EQ(normals.back(), Point2::Zero());
}

}  // namespace
}  // namespace sceam
