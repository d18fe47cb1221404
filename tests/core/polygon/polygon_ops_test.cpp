#include "sceam/polygon/polygon_ops.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace sceam {
namespace {

Ring Square(double x, double y, double side) {
  return {{x, y}, {x + side, y}, {x + side, y + side}, {x, y + side}};
}

TEST(PolygonOpsTest, OneOuterRingWithManyHolesComesBackAsOnePolygonWithEveryHole) {
  // A clutter-speckled floor, as a SLAM image traces: one outer ring, 400 islands.
  Polygon floor{Square(0, 0, 21), {}};
  for (int i = 0; i < 20; ++i) {
    for (int j = 0; j < 20; ++j) {
      Ring island = Square(1.0 + i, 1.0 + j, 0.5);
      std::reverse(island.begin(), island.end());
      floor.holes.push_back(island);
    }
  }
  const MultiPolygon normalized = Normalize({floor});
  ASSERT_EQ(normalized.size(), 1u);
  EXPECT_EQ(normalized.front().holes.size(), 400u);
  EXPECT_GT(SignedArea(normalized.front().outer), 0.0);
  for (const Ring& hole : normalized.front().holes) EXPECT_LT(SignedArea(hole), 0.0);
  EXPECT_NEAR(Area(normalized), 21.0 * 21.0 - 400 * 0.25, 1e-6);
}

TEST(PolygonOpsTest, AnOuterRingTouchingItselfAtACornerBecomesTwoPolygons) {
  // Two unit squares meeting at (1, 1), walked as one ring through that corner twice.
  const Ring figure_eight{{0, 0}, {1, 0}, {1, 1}, {2, 1}, {2, 2}, {1, 2}, {1, 1}, {0, 1}};
  const MultiPolygon normalized = Normalize({Polygon{figure_eight, {}}});
  ASSERT_EQ(normalized.size(), 2u);
  for (const Polygon& polygon : normalized) {
    EXPECT_NEAR(SignedArea(polygon.outer), 1.0, 1e-9);
    EXPECT_TRUE(polygon.holes.empty());
  }
}

TEST(PolygonOpsTest, TwoOverlappingOutersUniteAroundTheirHoles) {
  Polygon left{Square(0, 0, 4), {}};
  Ring hole = Square(1, 1, 1);
  std::reverse(hole.begin(), hole.end());
  left.holes.push_back(hole);
  const MultiPolygon normalized = Normalize({left, Polygon{Square(3, 0, 4), {}}});
  ASSERT_EQ(normalized.size(), 1u);
  EXPECT_EQ(normalized.front().holes.size(), 1u);
  EXPECT_NEAR(Area(normalized), 7.0 * 4.0 - 1.0, 1e-6);
}

}  // namespace
}  // namespace sceam
