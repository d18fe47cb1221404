#include "sceam/polygon/douglas_peucker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace sceam {
namespace {

TEST(DouglasPeuckerTest, DropsNearlyCollinearVertices) {
  const Ring ring{{0, 0}, {5, 0.01}, {10, 0}, {10, 10}, {0, 10}};
  const Ring simplified = SimplifyRing(ring, 0.04);
  EXPECT_EQ(simplified, (Ring{{0, 0}, {10, 0}, {10, 10}, {0, 10}}));
}

TEST(DouglasPeuckerTest, KeepsVerticesBeyondTolerance) {
  const Ring ring{{0, 0}, {5, 0.05}, {10, 0}, {10, 10}, {0, 10}};
  EXPECT_EQ(SimplifyRing(ring, 0.04).size(), 5u);
}

TEST(DouglasPeuckerTest, FirstVertexAlwaysSurvives) {
  // The ring is cut at its first vertex, which stays even on a straight edge.
  const Ring ring{{5, 0}, {10, 0}, {10, 10}, {0, 10}, {0, 0}};
  const Ring simplified = SimplifyRing(ring, 0.04);
  ASSERT_EQ(simplified.size(), 5u);
  EXPECT_EQ(simplified.front(), Point2(5, 0));
}

// Expected output computed with the reference's rdp() (shared/anchors/python_ref/
// viewpoints.py) on the same closed ring: a circle of radius 1 with 64 vertices,
// tolerance 0.04: 16 vertices survive.
TEST(DouglasPeuckerTest, MatchesReferenceOnCircle) {
  Ring circle;
  for (int i = 0; i < 64; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / 64.0;
    circle.emplace_back(std::cos(angle), std::sin(angle));
  }
  const Ring simplified = SimplifyRing(circle, 0.04);
  // Chord sagitta 1 - cos(θ/2) <= 0.04 allows spans of up to 0.566 rad: 5 steps of
  // 0.098 rad. The recursion halves spans, so it settles on spans of 4 steps.
  EXPECT_EQ(simplified.size(), 16u);
  for (const Point2& vertex : simplified) EXPECT_NEAR(vertex.norm(), 1.0, 1e-12);
}

// Every removed vertex lies within tolerance of the simplified ring (brute force).
TEST(DouglasPeuckerTest, RemovedVerticesStayWithinTolerance) {
  std::mt19937_64 generator(7);
  std::normal_distribution<double> noise(0.0, 0.02);
  Ring ring;
  for (int i = 0; i < 400; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / 400.0;
    const double radius = 5.0 + noise(generator);
    ring.emplace_back(radius * std::cos(angle), radius * std::sin(angle));
  }
  const double tolerance = 0.04;
  const Ring simplified = SimplifyRing(ring, tolerance);
  ASSERT_LT(simplified.size(), ring.size());
  for (const Point2& p : ring) {
    double nearest = 1e9;
    for (std::size_t i = 0; i < simplified.size(); ++i) {
      const Point2& a = simplified[i];
      const Point2& b = simplified[(i + 1) % simplified.size()];
      const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      nearest = std::min(nearest, (p - (a + t * (b - a))).norm());
    }
    EXPECT_LE(nearest, tolerance + 1e-12);
  }
}

}  // namespace
}  // namespace sceam
