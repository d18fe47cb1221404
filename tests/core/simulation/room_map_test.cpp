#include "sceam/simulation/room_map.hpp"

#include <gtest/gtest.h>

namespace sceam {
namespace {

TEST(RoomMapTest, APointBelongsToTheSmallestBoxHoldingIt) {
  const RoomMap rooms = RoomMap::FromBoxes({{{0, 0}, {10, 10}},
                                            {{2, 2}, {5, 5}},
                                            {{2, 2}, {5, 5}},        // duplicate, kept once
                                            {{20, 20}, {21, 21}}});  // 1 m^2: not scored
  EXPECT_EQ(rooms.size(), 2);
  EXPECT_EQ(rooms.RoomAt({3, 3}), 1);
  EXPECT_EQ(rooms.RoomAt({8, 8}), 0);
  EXPECT_FALSE(rooms.RoomAt({20.5, 20.5}).has_value());
  EXPECT_DOUBLE_EQ(rooms.AreaM2(1), 9.0);
  EXPECT_EQ(rooms.Bounds(1).min, Point2(2, 2));
  EXPECT_EQ(rooms.Bounds(1).max, Point2(5, 5));
}

TEST(RoomMapTest, LabelImageRoomsAreWhiteComponentsCountedFromTheBottom) {
  // 100 x 60 pixels at 0.1 m: two white rectangles split by a black column, and a small
  // white speck (below the scored area). Row 0 of the image is its top.
  GreyImage image{100, 60, std::vector<std::uint8_t>(6000, 0)};
  auto paint = [&](int x0, int x1, int y0, int y1) {
    for (int row = y0; row < y1; ++row) {
      for (int column = x0; column < x1; ++column) image.pixels[row * 100 + column] = 255;
    }
  };
  paint(0, 49, 0, 60);
  paint(50, 100, 30, 60);  // the lower half of the right side, as seen in the world
  paint(60, 62, 5, 7);
  const RoomMap rooms = RoomMap::FromLabelImage(image, 0.1, {0.0, 0.0});
  ASSERT_EQ(rooms.size(), 2);
  EXPECT_NEAR(rooms.AreaM2(0) + rooms.AreaM2(1), 49 * 60 * 0.01 + 50 * 30 * 0.01, 1e-9);
  const std::optional<int> left = rooms.RoomAt({1.0, 1.0});
  const std::optional<int> right = rooms.RoomAt({7.0, 1.0});
  ASSERT_TRUE(left && right);
  EXPECT_NE(*left, *right);
  // Bounds run along the pixels' outer edges, in the world frame.
  EXPECT_NEAR(rooms.Bounds(*left).min.x(), 0.0, 1e-9);
  EXPECT_NEAR(rooms.Bounds(*left).max.x(), 4.9, 1e-9);
  EXPECT_NEAR(rooms.Bounds(*left).max.y(), 6.0, 1e-9);
  EXPECT_NEAR(rooms.Bounds(*right).min.x(), 5.0, 1e-9);
  EXPECT_NEAR(rooms.Bounds(*right).min.y(), 0.0, 1e-9);
  EXPECT_NEAR(rooms.Bounds(*right).max.y(), 3.0, 1e-9);
  EXPECT_FALSE(rooms.RoomAt({7.0, 5.0}).has_value());  // black, upper right
  EXPECT_FALSE(rooms.RoomAt({-1.0, 1.0}).has_value());
}

}  // namespace
}  // namespace sceam
