#include "sceam/simulation/oracle_tour.hpp"

#include <gtest/gtest.h>

#include "simulation_test_plans.hpp"

namespace sceam {
namespace {

TEST(OracleTourTest, VisitsTheNearerRoomFirstAlongThePlan) {
  const MultiPolygon plan = testing::TwoRoomPlan();
  // From room A's left side: A's centre then B's centre, through the door.
  const std::optional<OracleTour> tour =
      ComputeOracleTour(plan, {1.0, 2.0}, {{6.2, 2.0}, {2.0, 2.0}});
  ASSERT_TRUE(tour.has_value());
  ASSERT_EQ(tour->order.size(), 2u);
  EXPECT_EQ(tour->order[0], Point2(2.0, 2.0));
  EXPECT_NEAR(tour->length_m, 5.2, 0.15);  // a straight line through the door
  EXPECT_EQ(tour->unreachable, 0);
}

TEST(OracleTourTest, ViewpointsBehindADoorTooNarrowAreLeftOut) {
  const std::optional<OracleTour> tour =
      ComputeOracleTour(testing::TwoRoomPlan(0.3), {1.0, 2.0}, {{6.2, 2.0}, {2.0, 2.0}});
  ASSERT_TRUE(tour.has_value());
  EXPECT_EQ(tour->order.size(), 1u);
  EXPECT_EQ(tour->unreachable, 1);
}

TEST(OracleTourTest, AViewpointAtTheStartIsVisitedBeforeTheTour) {
  const MultiPolygon plan = testing::TwoRoomPlan();
  const std::optional<OracleTour> alone = ComputeOracleTour(plan, {2.3, 2.0}, {{2.0, 2.0}});
  ASSERT_TRUE(alone.has_value());
  EXPECT_TRUE(alone->order.empty());
  EXPECT_EQ(alone->visited_at_start, 1);

  const std::optional<OracleTour> tour =
      ComputeOracleTour(plan, {2.3, 2.0}, {{6.2, 2.0}, {2.0, 2.0}});
  ASSERT_TRUE(tour.has_value());
  ASSERT_EQ(tour->order.size(), 1u);
  EXPECT_EQ(tour->order[0], Point2(6.2, 2.0));
  EXPECT_NEAR(tour->length_m, 3.9, 0.15);
}

}  // namespace
}  // namespace sceam
