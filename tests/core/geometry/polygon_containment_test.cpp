#include "sceam/geometry/polygon_containment.hpp"

#include <gtest/gtest.h>

#include <random>

namespace sceam {
namespace {

bool CrossingNumberOracle(const MultiPolygon& polygons, const Point2& p) {
  bool inside = false;
  ForEachEdge(polygons, [&](const Point2& a, const Point2& b) {
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y())) {
      inside = !inside;
    }
  });
  return inside;
}

MultiPolygon StarWithHole() {
  Ring star;
  for (int i = 0; i < 40; ++i) {
    const double angle = 2.0 * 3.14159265358979 * i / 40.0;
    const double radius = i % 2 == 0 ? 10.0 : 4.0;
    star.emplace_back(radius * std::cos(angle), radius * std::sin(angle));
  }
  return {Polygon{star, {Ring{{-1, -1}, {-1, 1}, {1, 1}, {1, -1}}}}};
}

TEST(PolygonContainmentTest, AgreesWithCrossingNumberOnRandomPoints) {
  const MultiPolygon plan = StarWithHole();
  const PolygonContainment containment(plan);
  std::mt19937_64 generator(3);
  std::uniform_real_distribution<double> coordinate(-11.0, 11.0);
  int inside = 0;
  for (int i = 0; i < 20000; ++i) {
    const Point2 p(coordinate(generator), coordinate(generator));
    const bool expected = CrossingNumberOracle(plan, p);
    ASSERT_EQ(containment.Contains(p), expected) << p.transpose();
    inside += expected;
  }
  EXPECT_GT(inside, 1000);
}

TEST(PolygonContainmentTest, HolesAreOutside) {
  const PolygonContainment containment(StarWithHole());
  EXPECT_FALSE(containment.Contains({0.0, 0.0}));
  EXPECT_TRUE(containment.Contains({2.0, 0.5}));
  EXPECT_FALSE(containment.Contains({20.0, 0.0}));
}

TEST(PolygonContainmentTest, EmptyPlanContainsNothing) {
  const PolygonContainment containment(MultiPolygon{});
  EXPECT_FALSE(containment.Contains({0.0, 0.0}));
}

}  // namespace
}  // namespace sceam
