#include "sceam/mapping/mapper.hpp"

#include <gtest/gtest.h>

#include "../scan/synthetic_world.hpp"
#include "sceam/geometry/polygon_containment.hpp"
#include "sceam/mapping/odometry_drift.hpp"

namespace sceam {
namespace {

class MapperTest : public ::testing::Test {
 protected:
  LaserScan ScanAt(const Pose2& pose, std::uint64_t seq) {
    return testing::CastScan(world_, pose, testing::ScanSpec{}, noise_, seq);
  }

  MultiPolygon world_ = testing::HouseFreeSpace();
  SeededGaussian noise_{41};
};

// The acceptance test: with the benchmark's drift model on a loop through the
// house, the corrected final pose is at least 5x closer to the truth than raw odometry.
TEST_F(MapperTest, CorrectsOdometryDriftOnALoop) {
  const std::vector<Pose2> loop = testing::HouseLoop();
  for (const std::uint64_t seed : {1, 2, 3}) {
    SCOPED_TRACE(seed);
    Mapper mapper;
    OdometryDrift drift(OdometryDriftOptions{.seed = seed});
    Pose2 odometry;
    std::uint64_t seq = 0;
    for (const Pose2& truth : loop) {
      odometry = drift.Apply(truth);
      ASSERT_TRUE(mapper.AddScan(ScanAt(truth, ++seq), odometry));
    }
    const Pose2 end = loop.back();
    const Pose2 corrected = mapper.trajectory().poses().back().pose;
    const double raw_error = (odometry.Translation() - end.Translation()).norm();
    const double corrected_error = (corrected.Translation() - end.Translation()).norm();
    std::printf("seed %d: raw odometry %.3f m, corrected %.3f m, %zu rejected of %zu\n",
                static_cast<int>(seed), raw_error, corrected_error, mapper.rejected_matches(),
                mapper.scan_count());
    EXPECT_LE(5.0 * corrected_error, raw_error);
    EXPECT_LT(mapper.rejected_matches(), mapper.scan_count() / 20);
    EXPECT_EQ(mapper.revision(), loop.size());
  }
}

TEST_F(MapperTest, RepeatedSeqIsAppliedOnceAndBackwardsSeqIsRefused) {
  Mapper mapper;
  const Pose2 pose{2.0, 2.0, 0.0};
  const LaserScan scan = ScanAt(pose, 7);
  Result<ScanOutcome> first = mapper.AddScan(scan, pose);
  ASSERT_TRUE(first);
  EXPECT_TRUE(first->applied);
  EXPECT_EQ(first->revision, 1u);
  Result<ScanOutcome> retry = mapper.AddScan(scan, pose);
  ASSERT_TRUE(retry);
  EXPECT_FALSE(retry->applied);
  EXPECT_EQ(retry->revision, 1u);
  EXPECT_EQ(mapper.scan_count(), 1u);
  const Result<ScanOutcome> backwards = mapper.AddScan(ScanAt(pose, 6), pose);
  ASSERT_FALSE(backwards);
  EXPECT_EQ(backwards.error().field, "seq");
  EXPECT_EQ(mapper.revision(), 1u);
}

TEST_F(MapperTest, RefusesBadInputWhole) {
  MapperOptions options;
  options.grid.max_cells = 300 * 300;
  Mapper mapper(options);
  const Pose2 pose{2.0, 2.0, 0.0};
  ASSERT_TRUE(mapper.AddScan(ScanAt(pose, 1), pose));
  const std::size_t observed = mapper.grid().ObservedCells();

  LaserScan bad = ScanAt(pose, 2);
  bad.angle_increment_rad = -0.1;
  EXPECT_EQ(mapper.AddScan(bad, pose).error().field, "angle_increment");
  EXPECT_EQ(mapper.AddScan(ScanAt(pose, 3), {20'000.0, 0.0, 0.0}).error().field, "pose");
  // A scan whose returns would stretch the grid past 15 m x 15 m.
  LaserScan far = ScanAt(pose, 4);
  far.range_max_m = 60.0;
  far.ranges[100] = 50.0f;
  EXPECT_EQ(mapper.AddScan(far, pose).error().field, "ranges");

  EXPECT_EQ(mapper.revision(), 1u);
  EXPECT_EQ(mapper.scan_count(), 1u);
  EXPECT_EQ(mapper.grid().ObservedCells(), observed);
  EXPECT_TRUE(mapper.AddScan(ScanAt(pose, 5), pose));
}

TEST_F(MapperTest, WithoutScanMatchingThePosesAreTheOdometry) {
  MapperOptions options;
  options.use_scan_matching = false;
  Mapper mapper(options);
  const std::vector<Pose2> path = testing::HouseLoop();
  for (std::size_t i = 0; i < 40; ++i) {
    const Pose2 odometry{path[i].x + 0.01 * i, path[i].y, path[i].theta};
    const Result<ScanOutcome> outcome = mapper.AddScan(ScanAt(path[i], i + 1), odometry);
    ASSERT_TRUE(outcome);
    EXPECT_EQ(outcome->status, MatchStatus::kDisabled);
    EXPECT_NEAR(outcome->pose.x, odometry.x, 1e-9);
  }
  EXPECT_EQ(mapper.rejected_matches(), 0u);
}

TEST_F(MapperTest, SensorOffsetSeparatesRobotAndLaserPoses) {
  MapperOptions options;
  options.sensor_offset = {0.2, 0.0, 0.0};
  Mapper mapper(options);
  const std::vector<Pose2> path = testing::HouseLoop();
  for (std::size_t i = 0; i < 60; ++i) {
    // Scans are taken by the laser, 0.2 m ahead of the robot's pose.
    ASSERT_TRUE(mapper.AddScan(ScanAt(path[i] * options.sensor_offset, i + 1), path[i]));
  }
  const Pose2 last = mapper.trajectory().poses().back().pose;
  EXPECT_NEAR(last.x, path[59].x, 0.02);
  EXPECT_NEAR(last.y, path[59].y, 0.02);
  // The polygon map was built from the laser's poses: the start room is in it.
  const PolygonContainment inside(mapper.Polygons());
  EXPECT_TRUE(inside.Contains({3.0, 2.0}));
}

}  // namespace
}  // namespace sceam
