#include "sceam/exploration/strategy_factory.hpp"

#include <gtest/gtest.h>

#include "decision_fixtures.hpp"

namespace sceam {
namespace {

constexpr StrategyPreset kAllPresets[] = {
    StrategyPreset::kSceam,           StrategyPreset::kIsceam,
    StrategyPreset::kNearestFrontier, StrategyPreset::kInformationGreedy,
    StrategyPreset::kHybrid25,        StrategyPreset::kHybrid50,
    StrategyPreset::kHybrid75};

TEST(StrategyFactoryTest, NamesRoundTrip) {
  for (StrategyPreset preset : kAllPresets) {
    const Result<StrategyPreset> parsed = ParseStrategyPreset(ToString(preset));
    ASSERT_TRUE(parsed.ok()) << ToString(preset);
    EXPECT_EQ(*parsed, preset);
  }
  const Result<StrategyPreset> unknown = ParseStrategyPreset("random_walk");
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().field, "strategy");
  EXPECT_NE(unknown.error().message.find("hybrid75"), std::string::npos);
}

TEST(StrategyFactoryTest, EveryStrategyReturnsTheSamePlanForTheSameSeed) {
  // Room A known and walked through, room B half seen (its far half unknown, the rest
  // uncertain), so that every strategy has something to do.
  const MultiPolygon plan = testing::TwoRooms();
  PlanningGrid grid = RasterizeFloorPlan(plan, 0.05);
  FillOutside(grid, testing::Box(-1, -1, 12, 9), kUnknownCell);
  for (std::size_t i = 0; i < grid.values.size(); ++i) {
    const Point2 c =
        grid.CellCenter({static_cast<int>(i % grid.width), static_cast<int>(i / grid.width)});
    if (grid.values[i] == kFreeCell && c.x() > 8.2) grid.values[i] = 35;
  }
  const std::vector<Point2> nodes = testing::NodesAlong({1, 4}, {6, 4});
  StrategyOptions options;
  options.viewpoints.sampling.seed = 3;
  options.isceam.informative.seed = 5;
  options.goals.order.ant_colony.seed = 7;
  for (StrategyPreset preset : kAllPresets) {
    const std::unique_ptr<ExplorationStrategy> strategy = MakeStrategy(preset, options);
    ASSERT_NE(strategy, nullptr);
    StrategyState first_state, second_state;
    const Plan first = strategy->Decide(MapView{plan, grid, nodes}, Pose2{6, 4, 0}, first_state);
    const Plan second = MakeStrategy(preset, options)
                            ->Decide(MapView{plan, grid, nodes}, Pose2{6, 4, 0}, second_state);
    EXPECT_FALSE(first.goals.empty()) << ToString(preset);
    ASSERT_EQ(first.goals.size(), second.goals.size()) << ToString(preset);
    for (std::size_t i = 0; i < first.goals.size(); ++i) {
      EXPECT_EQ(first.goals[i].id, second.goals[i].id);
      EXPECT_EQ(first.goals[i].position, second.goals[i].position);
      EXPECT_EQ(first.goals[i].score, second.goals[i].score);
    }
    EXPECT_EQ(first.path, second.path) << ToString(preset);
    EXPECT_EQ(first.candidates, second.candidates) << ToString(preset);
    EXPECT_EQ(first.status, second.status);
    EXPECT_EQ(first.order_length_m, second.order_length_m);
  }
}

TEST(StrategyFactoryTest, ScanPolygonsAreNotBufferedTwice) {
  StrategyOptions options;
  options.viewpoints = ViewpointOptions::Defaults();  // a floor plan's: 0.25 m inwards
  ASSERT_LT(options.viewpoints.prep.buffer_m, 0.0);
  const StrategyOptions scans = ForScanPolygons(options);
  EXPECT_EQ(scans.viewpoints.prep.buffer_m, 0.0);
  EXPECT_EQ(scans.viewpoints.prep.simplify_tolerance_m,
            options.viewpoints.prep.simplify_tolerance_m);
  EXPECT_EQ(scans.memory.search_radius_m, options.memory.search_radius_m);
}

}  // namespace
}  // namespace sceam
