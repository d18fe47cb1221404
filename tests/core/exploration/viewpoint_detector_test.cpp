#include "sceam/exploration/viewpoint_detector.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include <nlohmann/json.hpp>

#include "../test_data.hpp"
#include "decision_fixtures.hpp"
#include "sceam/geometry/polygon_containment.hpp"
#include "sceam/io/floor_plan_json.hpp"

namespace sceam {
namespace {

MultiPolygon Rectangle(double x0, double y0, double x1, double y1) {
  return {Polygon{Ring{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {}}};
}

std::vector<ViewpointOptions> BothPresets() {
  return {ViewpointOptions::Defaults(), ViewpointOptions::Method()};
}

TEST(ViewpointDetectorTest, SquareRoomHasOneViewpointAtItsCentre) {
  for (const ViewpointOptions& options : BothPresets()) {
    const ViewpointResult result = DetectViewpoints(Rectangle(0, 0, 10, 10), options);
    ASSERT_EQ(result.viewpoints.size(), 1u);
    EXPECT_LT((result.viewpoints[0] - Point2(5, 5)).norm(), 0.5);
  }
}

TEST(ViewpointDetectorTest, ALongRoomsViewpointIsItsMiddle) {
  // The ridge of a 12 x 3 m room is flat over 9 m: the viewpoint is its middle whatever the
  // training points, not wherever the GP's residuals peak.
  ViewpointOptions options = ViewpointOptions::Defaults();
  std::vector<double> offsets;
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    options.sampling.seed = seed;
    const ViewpointResult result = DetectViewpoints(Rectangle(0, 0, 12, 3), options);
    ASSERT_EQ(result.viewpoints.size(), 1u);
    offsets.push_back((result.viewpoints[0] - Point2(6, 1.5)).norm());
    EXPECT_LT(offsets.back(), 0.3) << "seed " << seed;
  }
  options.peaks.plateau_tolerance_m = 0.0;  // the highest cell: anywhere along the ridge
  double farthest = 0.0;
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    options.sampling.seed = seed;
    const ViewpointResult result = DetectViewpoints(Rectangle(0, 0, 12, 3), options);
    ASSERT_FALSE(result.viewpoints.empty());
    farthest = std::max(farthest, (result.viewpoints[0] - Point2(6, 1.5)).norm());
  }
  EXPECT_GT(farthest, 1.0);
}

TEST(ViewpointDetectorTest, TwoRoomsJoinedByADoorHaveOneViewpointEach) {
  for (const ViewpointOptions& options : BothPresets()) {
    const ViewpointResult result = DetectViewpoints(testing::TwoRooms(), options);
    ASSERT_EQ(result.viewpoints.size(), 2u);
    const bool first_left = result.viewpoints[0].x() < 8.0;
    const bool second_left = result.viewpoints[1].x() < 8.0;
    EXPECT_NE(first_left, second_left);
  }
}

TEST(ViewpointDetectorTest, LShapeHasOneViewpointPerArm) {
  // The method preset puts one or two GP bumps on each arm's ridge depending on its
  // random training points; the parity test checks it on the reference's own points.
  const MultiPolygon lshape{Polygon{Ring{{0, 0}, {12, 0}, {12, 4}, {6, 4}, {6, 8}, {0, 8}}, {}}};
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    ViewpointOptions options = ViewpointOptions::Defaults();
    options.sampling.seed = seed;
    const ViewpointResult result = DetectViewpoints(lshape, options);
    ASSERT_EQ(result.viewpoints.size(), 2u);
    // The arms are the tall square (x < 6) and the low extension (x > 6, y < 4).
    int tall_arm = 0;
    int low_arm = 0;
    for (const Point2& v : result.viewpoints) {
      tall_arm += v.x() < 6.0;
      low_arm += v.x() > 6.0 && v.y() < 4.0;
    }
    EXPECT_EQ(tall_arm, 1);
    EXPECT_EQ(low_arm, 1);
  }
}

TEST(ViewpointDetectorTest, TheDepthPriorStaysInsideTheMap) {
  // The L's missing quadrant is 6 x 4 m of mesh outside the map, its far corner 4.25 m
  // from the prepared boundary; inside, nothing is deeper than the 6 m wide arm's 3 m less
  // the 0.25 m buffer.
  const MultiPolygon lshape{Polygon{Ring{{0, 0}, {12, 0}, {12, 4}, {6, 4}, {6, 8}, {0, 8}}, {}}};
  const ViewpointResult result = DetectViewpoints(lshape, ViewpointOptions::Defaults());
  ASSERT_TRUE(result.mesh.inside.any());
  ASSERT_FALSE(result.mesh.inside.all());
  const float deepest_inside = result.mesh.inside.select(result.mesh.mean, 0.0f).maxCoeff();
  EXPECT_NEAR(deepest_inside, 2.75f, 0.1f);
  const float deepest_outside = result.mesh.inside.select(0.0f, result.mesh.mean).abs().maxCoeff();
  EXPECT_LT(deepest_outside, 0.01f);
}

TEST(ViewpointDetectorTest, NoViewpointOnAPillar) {
  const MultiPolygon room{
      Polygon{Ring{{0, 0}, {12, 0}, {12, 12}, {0, 12}}, {Ring{{5, 5}, {5, 7}, {7, 7}, {7, 5}}}}};
  for (const ViewpointOptions& options : BothPresets()) {
    const ViewpointResult result = DetectViewpoints(room, options);
    ASSERT_FALSE(result.viewpoints.empty());
    const PolygonContainment room_free_space(room);
    for (const Point2& v : result.viewpoints) {
      EXPECT_TRUE(room_free_space.Contains(v)) << v.transpose();
      // Not on the pillar, nor within the buffer around it.
      EXPECT_FALSE(v.x() > 4.75 && v.x() < 7.25 && v.y() > 4.75 && v.y() < 7.25) << v.transpose();
    }
  }
}

TEST(ViewpointDetectorTest, SameSeedSameViewpoints) {
  ViewpointOptions options = ViewpointOptions::Defaults();
  options.sampling.seed = 42;
  const ViewpointResult first = DetectViewpoints(testing::TwoRooms(), options);
  const ViewpointResult second = DetectViewpoints(testing::TwoRooms(), options);
  EXPECT_EQ(first.viewpoints, second.viewpoints);
  EXPECT_EQ(first.training.points, second.training.points);
  options.sampling.seed = 43;
  EXPECT_NE(DetectViewpoints(testing::TwoRooms(), options).training.points, first.training.points);
}

TEST(ViewpointDetectorTest, PlanNarrowerThanTheBufferHasNoViewpoints) {
  const ViewpointResult result =
      DetectViewpoints(Rectangle(0, 0, 10, 0.4), ViewpointOptions::Defaults());
  EXPECT_TRUE(result.prepared.empty());
  EXPECT_TRUE(result.viewpoints.empty());
}

TEST(ViewpointDetectorTest, ShallowPlanStillHasItsDeepestSpot) {
  // 1.4 m wide less a 0.25 m buffer on each side is 0.9 m: nowhere 0.5 m deep.
  const ViewpointResult result =
      DetectViewpoints(Rectangle(0, 0, 6, 1.4), ViewpointOptions::Defaults());
  ASSERT_EQ(result.viewpoints.size(), 1u);
  EXPECT_NEAR(result.viewpoints[0].y(), 0.7, 0.15);
}

TEST(ViewpointDetectorTest, VarianceIsComputedOnlyWhenAsked) {
  ViewpointOptions options = ViewpointOptions::Method();
  EXPECT_EQ(DetectViewpoints(Rectangle(0, 0, 6, 6), options).mesh.variance.size(), 0);
  options.mesh.compute_variance = true;
  const ViewpointResult result = DetectViewpoints(Rectangle(0, 0, 6, 6), options);
  ASSERT_EQ(result.mesh.variance.size(), result.mesh.mean.size());
  EXPECT_GE(result.mesh.variance.minCoeff(), 0.0f);
}

TEST(ViewpointDetectorTest, ZeroResidualsSkipTheFitAndGiveTheFittedMean) {
  // The defaults train on the exact depth over the exact depth as prior mean: asking for
  // the variance forces the fit, which must not move the mean by a bit.
  ViewpointOptions options = ViewpointOptions::Defaults();
  const ViewpointResult unfitted = DetectViewpoints(testing::TwoRooms(), options);
  options.mesh.compute_variance = true;
  const ViewpointResult fitted = DetectViewpoints(testing::TwoRooms(), options);
  ASSERT_EQ(unfitted.mesh.mean.size(), fitted.mesh.mean.size());
  EXPECT_TRUE((unfitted.mesh.mean == fitted.mesh.mean).all());
  EXPECT_EQ(unfitted.viewpoints, fitted.viewpoints);

  // Targets from the densified boundary differ from the exact prior: the fit still runs,
  // and its residuals move the mean.
  options.mesh.compute_variance = false;
  options.depth.method = DepthMethod::kKdTree;
  const ViewpointResult residual = DetectViewpoints(testing::TwoRooms(), options);
  ASSERT_EQ(residual.mesh.mean.size(), unfitted.mesh.mean.size());
  EXPECT_GT((residual.mesh.mean - unfitted.mesh.mean).abs().maxCoeff(), 1e-4f);
}

// Parity with the reference: same plan, same training points, method preset.
class ReferenceParityTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ReferenceParityTest, SameViewpointsWithinOneMeshCell) {
  const std::string name = GetParam();
  const Result<FloorPlan> plan =
      ParseFloorPlanJson(testing::ReadSharedFile("anchors/plans/" + name + ".json"));
  ASSERT_TRUE(plan.ok()) << plan.error().ToString();
  const auto samples = nlohmann::json::parse(
      testing::ReadSharedFile("anchors/python_ref/expected/" + name + ".samples.json"));
  const auto expected = nlohmann::json::parse(
      testing::ReadSharedFile("anchors/python_ref/expected/" + name + ".result.json"));
  TrainingSet training;
  for (std::size_t i = 0; i < samples["X"].size(); ++i) {
    training.points.emplace_back(samples["X"][i][0].get<double>(),
                                 samples["X"][i][1].get<double>());
    training.depths.push_back(samples["y"][i].get<double>());
  }
  const ViewpointResult result =
      DetectViewpoints(plan->regions, ViewpointOptions::Method(), training);
  const double cell = std::max(result.mesh.grid.CellWidth(), result.mesh.grid.CellHeight());
  ASSERT_EQ(result.viewpoints.size(), expected["viewpoints"].size());
  for (const auto& reference : expected["viewpoints"]) {
    const Point2 want(reference[0].get<double>(), reference[1].get<double>());
    double nearest = 1e9;
    for (const Point2& v : result.viewpoints) nearest = std::min(nearest, (v - want).norm());
    EXPECT_LE(nearest, cell * 1.01) << name << " reference viewpoint " << want.transpose();
  }
  const auto& bbox = expected["polygon"]["bbox_prepped"];
  EXPECT_NEAR(result.mesh.grid.box.min.x(), bbox[0].get<double>(), 1e-3);
  EXPECT_NEAR(result.mesh.grid.box.max.y(), bbox[3].get<double>(), 1e-3);
  // Clipper's and GEOS's arcs differ slightly, and so do the rings' first vertices,
  // which Douglas–Peucker always keeps.
  EXPECT_NEAR(Area(result.prepared), expected["polygon"]["area_prepped"].get<double>(), 0.1);
}

INSTANTIATE_TEST_SUITE_P(Plans, ReferenceParityTest,
                         ::testing::Values("lshape", "house_seed0", "house_seed1", "house_seed2",
                                           "house_seed3", "house_seed4"));

}  // namespace
}  // namespace sceam
