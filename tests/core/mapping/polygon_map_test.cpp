#include "sceam/mapping/polygon_map.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "../scan/synthetic_world.hpp"
#include "sceam/geometry/polygon_containment.hpp"
#include "sceam/polygon/polygon_ops.hpp"

namespace sceam {
namespace {

class PolygonMapTest : public ::testing::Test {
 protected:
  void DriveLoop(PolygonMap& map) {
    for (const Pose2& pose : testing::HouseLoop()) {
      map.AddScan(testing::CastScan(world_, pose, testing::ScanSpec{}, noise_), pose);
    }
  }

  MultiPolygon world_ = testing::HouseFreeSpace();
  SeededGaussian noise_{31};
};

TEST_F(PolygonMapTest, ScanPolygonIsClosedThroughTheSensor) {
  const Pose2 pose{2.0, 2.0, 0.0};
  const LaserScan scan = testing::CastScan(world_, pose, testing::ScanSpec{}, noise_);
  const Ring ring = ScanPolygon(scan, pose, 1e9);
  ASSERT_EQ(ring.size(), scan.ranges.size() + 1);
  EXPECT_EQ(ring.front(), pose.Translation());
  // A 270 degree view from (2, 2) of the 5.9 x 4.4 room misses the 4 m2 wedge behind it
  // and looks through both doors.
  EXPECT_GT(std::abs(SignedArea(ring)), 5.9 * 4.4 - 4.0);
  EXPECT_LT(std::abs(SignedArea(ring)), 40.0);
}

TEST_F(PolygonMapTest, LoopThroughTheHouseMatchesItsBufferedFreeSpace) {
  PolygonMap map;
  DriveLoop(map);
  EXPECT_GT(map.pending_keyframes(), 20u);  // nothing united yet: the map is lazy
  const MultiPolygon& polygons = map.Polygons();
  EXPECT_EQ(map.pending_keyframes(), 0u);

  const double truth = Area(Buffer(world_, -0.25));
  EXPECT_NEAR(Area(polygons), truth, 0.05 * truth);
  std::printf("polygon area %.3f m2, buffered truth %.3f m2, %zu vertices, %zu keyframes\n",
              Area(polygons), truth, VertexCount(polygons), map.keyframe_count());

  // The pillar is a hole: its centre is outside the map, the ring around it inside.
  const PolygonContainment inside(polygons);
  EXPECT_FALSE(inside.Contains({9.0, 4.0}));
  EXPECT_TRUE(inside.Contains({9.0, 3.0}));
  EXPECT_TRUE(inside.Contains({9.0, 5.0}));
  bool pillar_hole = false;
  for (const Polygon& polygon : polygons) {
    for (const Ring& hole : polygon.holes) {
      if (PolygonContainment({Polygon{hole, {}}}).Contains({9.0, 4.0})) pillar_hole = true;
    }
  }
  EXPECT_TRUE(pillar_hole);
}

TEST_F(PolygonMapTest, RevisitsDoNotGrowTheVertexCount) {
  PolygonMap map;
  std::vector<std::size_t> vertices;
  for (int lap = 0; lap < 4; ++lap) {
    DriveLoop(map);
    vertices.push_back(VertexCount(map.Polygons()));
  }
  std::printf("vertices per lap: %zu %zu %zu %zu\n", vertices[0], vertices[1], vertices[2],
              vertices[3]);
  // Re-observed walls add sub-gamma teeth that Douglas-Peucker removes again.
  EXPECT_LE(vertices[3], vertices[0] * 5 / 4);
  EXPECT_LE(vertices[3], vertices[1] * 11 / 10);
}

TEST_F(PolygonMapTest, AStreamNobodyReadsQueuesAtMostTheCap) {
  PolygonMapOptions options;
  options.max_pending_keyframes = 8;
  PolygonMap capped(options);
  PolygonMap lazy;
  std::size_t most_pending = 0;
  for (int lap = 0; lap < 3; ++lap) {
    for (const Pose2& pose : testing::HouseLoop()) {
      const LaserScan scan = testing::CastScan(world_, pose, testing::ScanSpec{}, noise_);
      capped.AddScan(scan, pose);
      lazy.AddScan(scan, pose);
      most_pending = std::max(most_pending, capped.pending_keyframes());
    }
  }
  EXPECT_LT(most_pending, 8u);
  EXPECT_GT(lazy.pending_keyframes(), 40u);  // 44: three laps of the loop
  // United in batches or all at once, the same free space.
  const double lazy_area = Area(lazy.Polygons());
  EXPECT_NEAR(Area(capped.Polygons()), lazy_area, 0.01 * lazy_area);
}

TEST_F(PolygonMapTest, KeyframesNeedMotion) {
  PolygonMap map;
  const Pose2 pose{2.0, 2.0, 0.0};
  const LaserScan scan = testing::CastScan(world_, pose, testing::ScanSpec{}, noise_);
  EXPECT_TRUE(map.AddScan(scan, pose));
  EXPECT_FALSE(map.AddScan(scan, {2.2, 2.0, 0.1}));
  EXPECT_TRUE(map.AddScan(scan, {2.6, 2.0, 0.1}));
  EXPECT_TRUE(map.AddScan(scan, {2.6, 2.0, 0.7}));
  EXPECT_EQ(map.keyframe_count(), 3u);
  map.Reset({Polygon{testing::Box(0, 0, 1, 1), {}}});
  EXPECT_EQ(map.pending_keyframes(), 0u);
  EXPECT_DOUBLE_EQ(Area(map.Polygons()), 1.0);
}

}  // namespace
}  // namespace sceam
