#include "house_json.hpp"

#include <gtest/gtest.h>

#include "sceam/io/floor_plan_json.hpp"

namespace sceam::sim {
namespace {

TEST(HouseJsonTest, AGeneratedHouseReadsBackAsTheSamePlanWithItsRooms) {
  HouseOptions options;
  options.seed = 9;
  options.pillars = 2;
  const GeneratedHouse house = GenerateHouse(options);
  const std::string text = HouseToJson(house, options).dump();
  const Result<FloorPlan> plan = ParseFloorPlanJson(text);
  ASSERT_TRUE(plan.ok()) << plan.error().ToString();
  ASSERT_EQ(plan->regions.size(), 1u);
  EXPECT_EQ(plan->regions.front().outer.size(), house.free_space.front().outer.size());
  EXPECT_EQ(plan->regions.front().holes.size(), house.free_space.front().holes.size());
  EXPECT_NEAR(Area(plan->regions), Area(house.free_space), 1e-6);
  const std::optional<std::vector<BoundingBox>> rooms = MetaRoomBoxes(text);
  ASSERT_TRUE(rooms.has_value());
  ASSERT_EQ(rooms->size(), house.rooms.size());
  EXPECT_NEAR(rooms->front().max.x(), house.rooms.front().max.x(), 1e-3);
}

TEST(HouseJsonTest, PlansWithoutMetaRoomsHaveNone) {
  EXPECT_FALSE(MetaRoomBoxes(R"({"outer": [[0,0],[1,0],[1,1]]})").has_value());
  EXPECT_FALSE(MetaRoomBoxes("not json").has_value());
  EXPECT_FALSE(MetaRoomBoxes(R"({"meta": {"rooms": [[0, 0, 1]]}})").has_value());
}

}  // namespace
}  // namespace sceam::sim
