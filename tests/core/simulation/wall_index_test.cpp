#include "sceam/simulation/wall_index.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "sceam/simulation/seeded_uniform.hpp"

namespace sceam {
namespace {

// Random walls: the rings of many small random triangles over a 20 m square.
MultiPolygon RandomWalls(SeededUniform& random, int count) {
  MultiPolygon walls;
  for (int i = 0; i < count; ++i) {
    const Point2 centre(random.Between(0, 20), random.Between(0, 20));
    Ring ring;
    for (int k = 0; k < 3; ++k) {
      ring.push_back(centre + Point2(random.Between(-1.5, 1.5), random.Between(-1.5, 1.5)));
    }
    walls.push_back({ring, {}});
  }
  return walls;
}

std::optional<double> BruteForceCast(const WallIndex& index, const Point2& origin, double angle,
                                     double max_range) {
  const Point2 direction(std::cos(angle), std::sin(angle));
  std::optional<double> nearest;
  for (const WallSegment& segment : index.segments()) {
    const std::optional<double> t = RaySegmentDistance(origin, direction, segment);
    if (t && *t <= max_range && (!nearest || *t < *nearest)) nearest = t;
  }
  return nearest;
}

TEST(WallIndexTest, CastMatchesBruteForceOnSeededRandomWalls) {
  SeededUniform random(7);
  const WallIndex index(RandomWalls(random, 60), 0.5);
  for (int i = 0; i < 5000; ++i) {
    // Some origins lie outside the walls' box, so that clipping is exercised too.
    const Point2 origin(random.Between(-5, 25), random.Between(-5, 25));
    const double angle = random.Between(-std::numbers::pi, std::numbers::pi);
    const double range = random.Between(0.5, 30.0);
    const std::optional<double> expected = BruteForceCast(index, origin, angle, range);
    const std::optional<double> actual = index.Cast(origin, angle, range);
    ASSERT_EQ(expected.has_value(), actual.has_value()) << "ray " << i;
    if (expected) {
      EXPECT_NEAR(*expected, *actual, 1e-9) << "ray " << i;
    }
  }
}

TEST(WallIndexTest, ClearanceMatchesBruteForce) {
  SeededUniform random(11);
  const WallIndex index(RandomWalls(random, 40), 0.5);
  for (int i = 0; i < 2000; ++i) {
    const Point2 point(random.Between(-2, 22), random.Between(-2, 22));
    const double radius = random.Between(0.1, 3.0);
    double expected = radius;
    for (const WallSegment& segment : index.segments()) {
      expected = std::min(expected, DistanceToSegment(point, segment));
    }
    EXPECT_NEAR(index.Clearance(point, radius), expected, 1e-12) << "point " << i;
  }
}

TEST(WallIndexTest, BeamInsideASquareHitsTheOppositeWall) {
  const WallIndex index({{{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {}}});
  EXPECT_NEAR(*index.Cast({1, 2}, 0.0, 10.0), 3.0, 1e-12);
  EXPECT_NEAR(*index.Cast({1, 2}, std::numbers::pi, 10.0), 1.0, 1e-12);
  EXPECT_NEAR(*index.Cast({1, 1}, std::numbers::pi / 4, 10.0), 3.0 * std::sqrt(2.0), 1e-12);
  EXPECT_FALSE(index.Cast({1, 2}, 0.0, 2.5).has_value());
}

}  // namespace
}  // namespace sceam
