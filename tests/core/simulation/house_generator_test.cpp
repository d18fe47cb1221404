#include "sceam/simulation/house_generator.hpp"

#include <gtest/gtest.h>

#include "sceam/grid/grid_raster.hpp"
#include "sceam/planning/grid_search.hpp"
#include "sceam/planning/traversability_grid.hpp"
#include "sceam/simulation/world.hpp"

namespace sceam {
namespace {

class HouseGeneratorTest : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(HouseGeneratorTest, TenRoomsOneConnectedPolygonWithDoorsOfTheRightWidth) {
  HouseOptions options;
  options.seed = GetParam();
  options.pillars = 2;
  const GeneratedHouse house = GenerateHouse(options);
  ASSERT_EQ(house.free_space.size(), 1u);
  const int corridor = house.corridor_room >= 0 ? 1 : 0;
  EXPECT_EQ(static_cast<int>(house.rooms.size()), options.rooms + corridor);
  const int rooms = static_cast<int>(house.rooms.size());
  EXPECT_GE(static_cast<int>(house.doors.size()), rooms - 1);
  EXPECT_LE(static_cast<int>(house.doors.size()), rooms - 1 + options.extra_doors_max);
  for (const HouseDoor& door : house.doors) {
    EXPECT_GE(door.width_m, options.door_min_m - 1e-9);
    EXPECT_LE(door.width_m, options.door_max_m + 1e-9);
  }
  EXPECT_GE(house.free_space.front().holes.size(), house.pillars.size());

  // Every room's centre is reachable from every other for a 0.25 m robot.
  const PlanningGrid plan = RasterizeFloorPlan(house.free_space, 0.05);
  const TraversabilityGrid grid(plan, PathPlanningOptions{});
  GridSearch search(grid);
  const World world(house.free_space);
  std::optional<int> first;
  for (const BoundingBox& room : house.rooms) {
    // A point of the room away from any pillar.
    Point2 point = (room.min + room.max) / 2.0;
    for (double dx = 0.0; !world.Fits(point, 0.3) && dx < 2.0; dx += 0.1) point.x() += 0.1;
    const std::optional<int> cell = grid.NearestTraversable(point, 0.5);
    ASSERT_TRUE(cell.has_value());
    if (!first) {
      first = cell;
      search.Dijkstra(*first);
      continue;
    }
    EXPECT_TRUE(std::isfinite(search.Distance(*cell)));
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, HouseGeneratorTest, ::testing::Values(0, 1, 2, 3, 4, 5, 6, 7));

TEST(HouseGeneratorSeedTest, SameSeedSameHouse) {
  HouseOptions options;
  options.seed = 42;
  const GeneratedHouse a = GenerateHouse(options), b = GenerateHouse(options);
  ASSERT_EQ(a.free_space.front().outer.size(), b.free_space.front().outer.size());
  for (std::size_t i = 0; i < a.free_space.front().outer.size(); ++i) {
    EXPECT_EQ(a.free_space.front().outer[i], b.free_space.front().outer[i]);
  }
  options.seed = 43;
  const GeneratedHouse c = GenerateHouse(options);
  EXPECT_NE(a.footprint, c.footprint);
}

TEST(HouseGeneratorSeedTest, SmallHousesHaveNoCorridor) {
  HouseOptions options;
  options.rooms = 3;
  const GeneratedHouse house = GenerateHouse(options);
  EXPECT_EQ(house.corridor_room, -1);
  EXPECT_EQ(house.rooms.size(), 3u);
  EXPECT_EQ(house.free_space.size(), 1u);
}

}  // namespace
}  // namespace sceam
