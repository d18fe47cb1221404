#include "sceam/simulation/explorable_space.hpp"

#include <gtest/gtest.h>

#include <cstddef>

#include "sceam/simulation/house_generator.hpp"
#include "sceam/simulation/map_coverage.hpp"
#include "simulation_test_plans.hpp"

namespace sceam {
namespace {

struct Counts {
  std::size_t free = 0;
  std::size_t explorable = 0;
};

// Free and explorable cells of the truth, over the cells whose centre lies in [x0, x1).
Counts CountCells(const PlanningGrid& truth, const std::vector<std::uint8_t>& explorable,
                  double x0 = -1e9, double x1 = 1e9) {
  Counts counts;
  for (int y = 0; y < truth.height; ++y) {
    for (int x = 0; x < truth.width; ++x) {
      const std::size_t index = truth.Index({x, y});
      const double centre_x = truth.CellCenter({x, y}).x();
      if (truth.values[index] != kFreeCell || centre_x < x0 || centre_x >= x1) continue;
      ++counts.free;
      if (explorable[index]) ++counts.explorable;
    }
  }
  return counts;
}

TEST(ExplorableSpaceTest, EveryFreeCellOfTwoRoomsJoinedByADoorIsExplorable) {
  const MultiPolygon plan = testing::TwoRoomPlan(1.0);
  const World world(plan);
  const PlanningGrid truth = CoverageTruth(plan, 0.05);
  const std::vector<std::uint8_t> explorable = ExplorableCells(world, truth, {1.0, 2.0});
  ASSERT_EQ(explorable.size(), truth.values.size());
  const Counts counts = CountCells(truth, explorable);
  EXPECT_GT(counts.free, 10000u);
  EXPECT_EQ(counts.explorable, counts.free);
}

TEST(ExplorableSpaceTest, ARoomBehindADoorNarrowerThanTheRobotIsSeenOnlyThroughIt) {
  // The door is 0.3 m, the robot 0.5 m across: room B is seen from room A, never entered.
  const MultiPolygon plan = testing::TwoRoomPlan(0.3);
  const World world(plan);
  const PlanningGrid truth = CoverageTruth(plan, 0.05);
  const std::vector<std::uint8_t> explorable = ExplorableCells(world, truth, {1.0, 2.0});
  const Counts room_a = CountCells(truth, explorable, -1.0, 4.0);
  const Counts room_b = CountCells(truth, explorable, 4.2, 9.0);
  EXPECT_EQ(room_a.explorable, room_a.free);
  EXPECT_GT(room_b.explorable, room_b.free / 2);  // the fans through the door
  EXPECT_LT(room_b.explorable, room_b.free);
  // Beside the door, behind its wall: no ray from room A gets there.
  EXPECT_EQ(explorable[truth.Index(truth.CellAt({4.3, 0.2}))], 0);
  EXPECT_EQ(explorable[truth.Index(truth.CellAt({4.3, 3.8}))], 0);
  EXPECT_EQ(explorable[truth.Index(truth.CellAt({6.0, 2.0}))], 1);  // straight through the door
}

TEST(ExplorableSpaceTest, NothingIsExplorableFromAStartWithoutRoomForTheRobot) {
  const MultiPolygon plan = testing::TwoRoomPlan(1.0);
  const World world(plan);
  const PlanningGrid truth = CoverageTruth(plan, 0.05);
  // Outside the plan, farther than the snap radius from it.
  const Counts counts = CountCells(truth, ExplorableCells(world, truth, {-1.0, -1.0}));
  EXPECT_EQ(counts.explorable, 0u);
}

TEST(ExplorableSpaceTest, ViewsEveryQuarterMetreSeeAsMuchAsViewsEveryPlanningCell) {
  // The default spacing is a lower bound of the ceiling: views from every reachable cell
  // can only see more. In a house with pillars, at most 0.1 % more.
  HouseOptions house;
  house.rooms = 5;
  house.seed = 3;
  house.pillars = 3;
  const GeneratedHouse generated = GenerateHouse(house);
  const World world(generated.free_space);
  const PlanningGrid truth = CoverageTruth(generated.free_space, 0.05);
  const Point2 start = world.DefaultStart().Translation();
  ExplorableOptions every_cell;
  every_cell.view_spacing_m = 0.1;
  const Counts spaced = CountCells(truth, ExplorableCells(world, truth, start));
  const Counts dense = CountCells(truth, ExplorableCells(world, truth, start, every_cell));
  EXPECT_LE(spaced.explorable, dense.explorable);
  EXPECT_GT(static_cast<double>(spaced.explorable), 0.999 * static_cast<double>(dense.explorable));
  EXPECT_GT(static_cast<double>(spaced.explorable), 0.98 * static_cast<double>(spaced.free));
}

}  // namespace
}  // namespace sceam
