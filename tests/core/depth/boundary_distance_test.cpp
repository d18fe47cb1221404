#include "sceam/depth/boundary_distance.hpp"

#include <gtest/gtest.h>

#include <random>

#include "sceam/sampling/uniform_sampler.hpp"

namespace sceam {
namespace {

double SegmentDistance(const Point2& p, const Point2& a, const Point2& b) {
  const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
  return (p - (a + t * (b - a))).norm();
}

MultiPolygon RoomWithPillar() {
  return {Polygon{Ring{{0, 0}, {12, 0}, {12, 3}, {7.3, 8.1}, {0, 8}},
                  {Ring{{4, 3}, {4, 5}, {6, 5}, {6, 3}}}}};
}

class BoundaryDistanceTest : public ::testing::Test {
 protected:
  MultiPolygon plan_ = RoomWithPillar();
  BoundaryDistance boundary_{plan_, 0.05};
  std::vector<Point2> queries_ = SampleUniformInside(plan_, 500, 11);
};

TEST_F(BoundaryDistanceTest, KdTreeMatchesBruteForceOverSamples) {
  const std::vector<Point2> samples = DensifyBoundary(plan_, 0.05);
  for (const Point2& q : queries_) {
    double nearest = 1e9;
    for (const Point2& s : samples) nearest = std::min(nearest, (q - s).norm());
    EXPECT_NEAR(boundary_.ToNearestSample(q), nearest, 1e-12);
  }
}

TEST_F(BoundaryDistanceTest, ExactMatchesBruteForceOverEdges) {
  for (const Point2& q : queries_) {
    double nearest = 1e9;
    ForEachEdge(plan_, [&](const Point2& a, const Point2& b) {
      nearest = std::min(nearest, SegmentDistance(q, a, b));
    });
    EXPECT_NEAR(boundary_.Exact(q), nearest, 1e-9);
  }
}

TEST_F(BoundaryDistanceTest, KdTreeOverestimatesByAtMostHalfTheSpacing) {
  for (const Point2& q : queries_) {
    const double error = boundary_.ToNearestSample(q) - boundary_.Exact(q);
    EXPECT_GE(error, -1e-12);
    EXPECT_LE(error, 0.025 + 1e-12);
  }
}

TEST_F(BoundaryDistanceTest, DensifiesEveryEdgeToTheSpacing) {
  const std::vector<Point2> samples = DensifyBoundary(plan_, 0.05);
  // Outer perimeter 12 + 3 + 6.9 + 7.3 + 8 ≈ 37.2 m, pillar 8 m: about 905 points.
  EXPECT_GT(samples.size(), 890u);
  EXPECT_LT(samples.size(), 920u);
}

}  // namespace
}  // namespace sceam
