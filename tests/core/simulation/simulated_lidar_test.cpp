#include "sceam/simulation/simulated_lidar.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "simulation_test_plans.hpp"

namespace sceam {
namespace {

TEST(SimulatedLidarTest, NoiselessBeamsMeasureTheRoom) {
  const WallIndex walls(testing::SquareRoom(4.0));
  LidarOptions options;
  options.range_noise_sigma_m = 0.0;
  options.dropout_probability = 0.0;
  SimulatedLidar lidar(walls, options);
  const LaserScan scan = lidar.Scan({1.0, 2.0, 0.0}, 0.5, 3);
  ASSERT_EQ(scan.ranges.size(), 720u);
  EXPECT_EQ(scan.seq, 3u);
  EXPECT_DOUBLE_EQ(scan.stamp_s, 0.5);
  EXPECT_NEAR(scan.angle_max_rad - scan.angle_min_rad, 719 * scan.angle_increment_rad, 1e-12);
  // Beam 360 looks forward (+x): 3 m to the wall; beam 0 backward: 1 m.
  EXPECT_NEAR(scan.ranges[360], 3.0, 1e-6);
  EXPECT_NEAR(scan.ranges[0], 1.0, 1e-6);
  EXPECT_NEAR(scan.ranges[540], 2.0, 1e-6);  // +90 degrees
}

TEST(SimulatedLidarTest, NoiseHasTheConfiguredSpreadAndDropoutsTheirRate) {
  const WallIndex walls(testing::SquareRoom(4.0));
  LidarOptions options;
  options.dropout_probability = 0.1;
  SimulatedLidar lidar(walls, options);
  double sum_squared = 0.0;
  int returns = 0, beams = 0;
  for (int k = 0; k < 50; ++k) {
    const LaserScan scan = lidar.Scan({2.0, 2.0, 0.0}, 0.0, k);
    for (std::size_t i = 0; i < scan.ranges.size(); i += 180) {  // the four axis beams: 2 m
      ++beams;
      if (!scan.IsReturn(scan.ranges[i])) continue;
      ++returns;
      sum_squared += std::pow(scan.ranges[i] - 2.0, 2);
    }
  }
  EXPECT_NEAR(std::sqrt(sum_squared / returns), 0.01, 0.002);
  EXPECT_NEAR(1.0 - static_cast<double>(returns) / beams, 0.1, 0.04);
}

TEST(SimulatedLidarTest, SameSeedSameScan) {
  const WallIndex walls(testing::TwoRoomPlan());
  SimulatedLidar first(walls, LidarOptions{});
  SimulatedLidar second(walls, LidarOptions{});
  LidarOptions other_options;
  other_options.seed = 2;
  SimulatedLidar other(walls, other_options);
  const LaserScan a = first.Scan({2, 2, 0.3}, 0, 0), b = second.Scan({2, 2, 0.3}, 0, 0);
  const LaserScan c = other.Scan({2, 2, 0.3}, 0, 0);
  for (std::size_t i = 0; i < a.ranges.size(); ++i) {
    if (std::isnan(a.ranges[i])) {
      EXPECT_TRUE(std::isnan(b.ranges[i]));
    } else {
      EXPECT_EQ(a.ranges[i], b.ranges[i]);
    }
  }
  int differing = 0;
  for (std::size_t i = 0; i < a.ranges.size(); ++i) differing += a.ranges[i] != c.ranges[i];
  EXPECT_GT(differing, 600);
}

TEST(SimulatedLidarTest, WallsBeyondTheRangeGiveNoReturn) {
  const WallIndex walls(testing::SquareRoom(40.0));
  LidarOptions options;
  options.dropout_probability = 0.0;
  SimulatedLidar lidar(walls, options);
  const LaserScan scan = lidar.Scan({20.0, 20.0, 0.0}, 0.0, 0);
  for (float range : scan.ranges) EXPECT_FALSE(scan.IsReturn(range));
}

}  // namespace
}  // namespace sceam
