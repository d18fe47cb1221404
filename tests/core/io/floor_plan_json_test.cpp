#include "sceam/io/floor_plan_json.hpp"

#include <gtest/gtest.h>

#include "../test_data.hpp"

namespace sceam {
namespace {

TEST(FloorPlanJsonTest, ReadsOuterAndHoles) {
  const Result<FloorPlan> plan = ParseFloorPlanJson(
      R"({"outer": [[0,0],[0,10],[10,10],[10,0]], "holes": [[[4,4],[6,4],[6,6],[4,6]]]})");
  ASSERT_TRUE(plan.ok()) << plan.error().ToString();
  ASSERT_EQ(plan->regions.size(), 1u);
  EXPECT_DOUBLE_EQ(Area(plan->regions), 96.0);
  EXPECT_GT(SignedArea(plan->regions[0].outer), 0.0) << "outer ring is made counter-clockwise";
  EXPECT_LT(SignedArea(plan->regions[0].holes[0]), 0.0) << "holes are made clockwise";
}

TEST(FloorPlanJsonTest, ReadsGeoJsonPolygonMultiPolygonAndFeature) {
  const std::string square = "[[0,0],[4,0],[4,4],[0,4],[0,0]]";
  const std::string other = "[[10,0],[12,0],[12,2],[10,2],[10,0]]";
  const Result<FloorPlan> polygon =
      ParseFloorPlanJson(R"({"type": "Polygon", "coordinates": [)" + square + "]}");
  ASSERT_TRUE(polygon.ok()) << polygon.error().ToString();
  EXPECT_DOUBLE_EQ(Area(polygon->regions), 16.0);
  EXPECT_EQ(polygon->regions[0].outer.size(), 4u) << "the closing vertex is dropped";
  const Result<FloorPlan> multi = ParseFloorPlanJson(
      R"({"type": "MultiPolygon", "coordinates": [[)" + square + "], [" + other + "]]}");
  ASSERT_TRUE(multi.ok()) << multi.error().ToString();
  EXPECT_EQ(multi->regions.size(), 2u);
  EXPECT_DOUBLE_EQ(Area(multi->regions), 20.0);
  const Result<FloorPlan> feature = ParseFloorPlanJson(
      R"({"type": "Feature", "properties": {}, "geometry": {"type": "Polygon", "coordinates": [)" +
      square + "]}}");
  ASSERT_TRUE(feature.ok()) << feature.error().ToString();
  EXPECT_DOUBLE_EQ(Area(feature->regions), 16.0);
}

TEST(FloorPlanJsonTest, ReadsHouseExpoWithRoomBoxes) {
  const Result<FloorPlan> plan = ParseFloorPlanJson(
      testing::ReadSharedFile("data/houseexpo/0004d52d1aeeb8ae6de39d6bd993e992.json"));
  ASSERT_TRUE(plan.ok()) << plan.error().ToString();
  ASSERT_EQ(plan->regions.size(), 1u);
  EXPECT_EQ(plan->regions[0].outer.size(), 147u);
  EXPECT_NEAR(Area(plan->regions), 57.3, 0.05);  // the README's signed area, made positive
  EXPECT_FALSE(plan->rooms.empty());
  bool has_bedroom = false;
  for (const RoomAnnotation& room : plan->rooms) has_bedroom |= room.category == "Bedroom";
  EXPECT_TRUE(has_bedroom);
}

struct BadPlan {
  std::string json;
  std::string field;
  std::string message_part;
};

class FloorPlanJsonErrorTest : public ::testing::TestWithParam<BadPlan> {};

TEST_P(FloorPlanJsonErrorTest, RejectsNamingTheField) {
  const Result<FloorPlan> plan = ParseFloorPlanJson(GetParam().json);
  ASSERT_FALSE(plan.ok());
  EXPECT_EQ(plan.error().field, GetParam().field) << plan.error().ToString();
  EXPECT_NE(plan.error().message.find(GetParam().message_part), std::string::npos)
      << plan.error().ToString();
}

INSTANTIATE_TEST_SUITE_P(
    Cases, FloorPlanJsonErrorTest,
    ::testing::Values(
        BadPlan{"{", "", "not valid JSON"}, BadPlan{"[1,2]", "", "object"},
        BadPlan{R"({"rooms": []})", "", "expected"},
        BadPlan{R"({"outer": [[0,0],[1,1]]})", "outer", "at least 3 distinct"},
        BadPlan{R"({"outer": [[0,0],[1,1],[0,0],[1,1]]})", "outer", "at least 3 distinct"},
        BadPlan{R"({"outer": [[0,0],[1,0],[2,0]]})", "outer", "zero area"},
        BadPlan{R"({"outer": [[0,0],[2,2],[2,0],[0,2]]})", "outer", "intersects itself"},
        BadPlan{R"({"outer": [[0,0],[1,0],["a",1]]})", "outer[2]", "two numbers"},
        // JSON has no Inf: an overflowing number is not JSON at all.
        BadPlan{R"({"outer": [[0,0],[1,0],[1e999,1]]})", "", "not valid JSON"},
        BadPlan{R"({"outer": [[0,0],[4,0],[4,4]], "holes": {}})", "holes", "array"},
        BadPlan{R"({"outer": [[0,0],[4,0],[4,4]], "holes": [[[1,1],[2,2],[2,1],[1,2]]]})",
                "holes[0]", "intersects itself"},
        BadPlan{R"({"type": "Point", "coordinates": [1, 2]})", "type", "not a Polygon"},
        BadPlan{R"({"type": "Polygon"})", "coordinates", "missing"},
        BadPlan{R"({"type": "Feature"})", "geometry", "needs a geometry"},
        BadPlan{R"({"verts": [[0,0],[4,0],[4,4]], "room_category": {"Bedroom": [[0,0,1]]}})",
                "room_category.Bedroom[0]", "x_min"}));

TEST(FloorPlanJsonTest, RejectsTooManyVertices) {
  std::string ring = "[";
  for (int i = 0; i < 100'001; ++i)
    ring += (i ? ",[" : "[") + std::to_string(i) + "," + std::to_string(i % 7) + "]";
  ring += "]";
  const Result<FloorPlan> plan = ParseFloorPlanJson(R"({"outer": )" + ring + "}");
  ASSERT_FALSE(plan.ok());
  EXPECT_EQ(plan.error().field, "outer");
  EXPECT_NE(plan.error().message.find("100001 vertices"), std::string::npos)
      << plan.error().message;
}

}  // namespace
}  // namespace sceam
