#include "sceam/polygon/polygon_preparation.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "sceam/polygon/polygon_ops.hpp"

namespace sceam {
namespace {

const MultiPolygon kLShape{Polygon{Ring{{0, 0}, {12, 0}, {12, 4}, {6, 4}, {6, 8}, {0, 8}}, {}}};

TEST(PolygonPreparationTest, LShapeMatchesTheReference) {
  // The reference (Shapely buffer(-0.25) + RDP 0.04) gives 8 vertices and 62.2972 m².
  const MultiPolygon prepared = PreparePolygon(kLShape, PrepOptions{});
  ASSERT_EQ(prepared.size(), 1u);
  EXPECT_EQ(VertexCount(prepared), 8u);
  EXPECT_NEAR(Area(prepared), 62.2972, 0.05);
  const BoundingBox box = Bounds(prepared);
  EXPECT_NEAR(box.min.x(), 0.25, 1e-5);
  EXPECT_NEAR(box.max.x(), 11.75, 1e-5);
  EXPECT_NEAR(box.max.y(), 7.75, 1e-5);
}

TEST(PolygonPreparationTest, ShrinkingGrowsHolesWithRoundCorners) {
  const MultiPolygon room{
      Polygon{Ring{{0, 0}, {10, 0}, {10, 10}, {0, 10}}, {Ring{{4, 4}, {4, 6}, {6, 6}, {6, 4}}}}};
  const MultiPolygon buffered = Buffer(room, -0.25);
  ASSERT_EQ(buffered.size(), 1u);
  ASSERT_EQ(buffered[0].holes.size(), 1u);
  // Outer: 9.5²; hole: 2² + 4 · 2 · 0.25 + π · 0.25² (rounded corners).
  const double expected = 9.5 * 9.5 - (4.0 + 2.0 + std::numbers::pi * 0.0625);
  EXPECT_NEAR(Area(buffered), expected, 0.01);
  EXPECT_LT(SignedArea(buffered[0].holes[0]), 0.0);
}

TEST(PolygonPreparationTest, NarrowCorridorsVanish) {
  const MultiPolygon corridor{Polygon{Ring{{0, 0}, {10, 0}, {10, 0.4}, {0, 0.4}}, {}}};
  EXPECT_TRUE(PreparePolygon(corridor, PrepOptions{}).empty());
}

TEST(PolygonPreparationTest, ZeroBufferAndToleranceKeepThePlan) {
  const MultiPolygon prepared = PreparePolygon(kLShape, PrepOptions{0.0, 0.0});
  EXPECT_NEAR(Area(prepared), 72.0, 1e-9);
  EXPECT_EQ(VertexCount(prepared), 6u);
}

TEST(PolygonOpsTest, UnionMergesOverlapsAndKeepsHoles) {
  const MultiPolygon a{Polygon{Ring{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {}}};
  const MultiPolygon b{Polygon{Ring{{2, 0}, {6, 0}, {6, 4}, {2, 4}},
                               {Ring{{4.5, 1}, {4.5, 2}, {5.5, 2}, {5.5, 1}}}}};
  const MultiPolygon merged = Union(a, b);
  ASSERT_EQ(merged.size(), 1u);
  EXPECT_NEAR(Area(merged), 24.0 - 1.0, 1e-9);
  EXPECT_EQ(merged[0].holes.size(), 1u);
}

}  // namespace
}  // namespace sceam
