#include "sceam/io/carmen_log.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "../test_data.hpp"

namespace sceam {
namespace {

class CarmenLogTest : public ::testing::Test {
 protected:
  // A FLASER line with the given readings and both poses equal.
  static std::string Flaser(const std::string& readings, int count, const std::string& pose,
                            const std::string& stamp) {
    return "FLASER " + std::to_string(count) + " " + readings + " " + pose + " " + pose + " " +
           stamp + " host " + stamp + "\n";
  }
};

TEST_F(CarmenLogTest, ParsesFlaserWithTheDefaultFan) {
  std::string readings;
  for (int i = 0; i < 181; ++i)
    readings += (i == 7 ? "81.91" : "1.5") + std::string(i < 180 ? " " : "");
  const CarmenLog log = ParseCarmenLog("# comment\n" + Flaser(readings, 181, "1 2 0.5", "3.25"));
  ASSERT_TRUE(log.errors.empty()) << log.errors.front().ToString();
  ASSERT_EQ(log.scans.size(), 1u);
  const CarmenScan& scan = log.scans[0];
  EXPECT_EQ(scan.line, 2u);
  EXPECT_EQ(scan.scan.seq, 1u);
  EXPECT_DOUBLE_EQ(scan.scan.stamp_s, 3.25);
  EXPECT_DOUBLE_EQ(scan.scan.angle_min_rad, -std::numbers::pi / 2);
  EXPECT_NEAR(scan.scan.angle_max_rad, std::numbers::pi / 2, 1e-12);  // 181 beams end at +90
  EXPECT_TRUE(std::isnan(scan.scan.ranges[7]));
  EXPECT_FLOAT_EQ(scan.scan.ranges[8], 1.5f);
  EXPECT_DOUBLE_EQ(scan.laser_pose.x, 1.0);
  EXPECT_DOUBLE_EQ(scan.odometry.theta, 0.5);
  EXPECT_EQ(log.skipped_lines, 1u);
}

TEST_F(CarmenLogTest, EvenBeamCountsStopOneStepShortAndParamsOverride) {
  std::string readings;
  for (int i = 0; i < 360; ++i) readings += "50 ";
  readings.pop_back();
  CarmenLog log = ParseCarmenLog(Flaser(readings, 360, "0 0 0", "1"));
  ASSERT_EQ(log.scans.size(), 1u);
  EXPECT_DOUBLE_EQ(log.scans[0].scan.angle_increment_rad, std::numbers::pi / 360);
  EXPECT_TRUE(std::isnan(log.scans[0].scan.ranges[0]));  // ACES's 50 m no-return

  log = ParseCarmenLog(
      "PARAM laser_front_laser_fov 100 1 host 1\n"
      "PARAM laser_front_laser_resolution 0.25 nohost 0\n" +
      Flaser(readings, 360, "0 0 0", "1"));
  ASSERT_EQ(log.scans.size(), 1u);
  EXPECT_NEAR(log.scans[0].scan.angle_min_rad, -50.0 * std::numbers::pi / 180, 1e-12);
  EXPECT_NEAR(log.scans[0].scan.angle_increment_rad, 0.25 * std::numbers::pi / 180, 1e-12);
  EXPECT_EQ(log.params.at("laser_front_laser_fov"), "100");
}

TEST_F(CarmenLogTest, SkipsZeroTimestampOdometryEchoes) {
  const CarmenLog log = ParseCarmenLog(
      "ODOM 0.5 2.458e-06 0.1 0 0 0 12.5 pippo 12.5\n"
      "ODOM 0.89706 -0.180771 -0.454003 0 0 0 0 pippo 0\n"
      "NEFF 30\n");
  ASSERT_EQ(log.odometry.size(), 1u);
  EXPECT_DOUBLE_EQ(log.odometry[0].pose.y, 2.458e-06);
  EXPECT_DOUBLE_EQ(log.odometry[0].stamp_s, 12.5);
  EXPECT_TRUE(log.errors.empty());
  EXPECT_EQ(log.skipped_lines, 2u);
}

TEST_F(CarmenLogTest, ParsesRobotLaser) {
  // 5 readings from -0.5 rad in steps of 0.25, max range 30, 2 remissions.
  const CarmenLog log = ParseCarmenLog(
      "ROBOTLASER1 0 -0.5 1.0 0.25 30 0.01 0 5 1 2 30 4 5 2 0.1 0.2 "
      "1 2 0.3 0.9 2 0.3 0.5 0.1 0.4 0.3 0.5 7.5 host 7.6\n");
  ASSERT_TRUE(log.errors.empty()) << log.errors.front().ToString();
  ASSERT_EQ(log.scans.size(), 1u);
  const CarmenScan& scan = log.scans[0];
  EXPECT_EQ(scan.laser, CarmenLaser::kRobotLaser);
  EXPECT_DOUBLE_EQ(scan.scan.angle_min_rad, -0.5);
  EXPECT_DOUBLE_EQ(scan.scan.angle_max_rad, 0.5);
  EXPECT_DOUBLE_EQ(scan.scan.range_max_m, 30.0);
  EXPECT_FALSE(scan.scan.IsReturn(scan.scan.ranges[2]));  // at the maximum
  EXPECT_DOUBLE_EQ(scan.laser_pose.x, 1.0);
  EXPECT_DOUBLE_EQ(scan.odometry.x, 0.9);
  EXPECT_DOUBLE_EQ(scan.scan.stamp_s, 7.5);
  EXPECT_DOUBLE_EQ(scan.logger_stamp_s, 7.6);
}

TEST_F(CarmenLogTest, RejectsARemissionCountNoLineCouldHold) {
  // Counts beyond size_t once reached a float-to-integer cast (undefined behaviour).
  for (const char* remissions : {"1e30", "1e300", "-1", "2.5"}) {
    SCOPED_TRACE(remissions);
    const CarmenLog log =
        ParseCarmenLog(std::string("ROBOTLASER1 0 -1.5 3.14 0.01 30 0.01 0 1 1.0 ") + remissions +
                       " 0 0 0 0 0 0 0 0 0 0 0 0 0 0\n");
    EXPECT_TRUE(log.scans.empty());
    ASSERT_EQ(log.errors.size(), 1u);
    EXPECT_NE(log.errors[0].message.find("num_remissions"), std::string::npos)
        << log.errors[0].message;
  }
}

TEST_F(CarmenLogTest, ReportsBadLinesAndKeepsTheRest) {
  const std::string good = Flaser("1 2 3", 3, "0 0 0", "1");
  const CarmenLog log = ParseCarmenLog(good +
                                       "FLASER 3 1 2 0 0 0 0 0 0 1 h 1\n"    // a reading short
                                       "FLASER 3 1 x 3 0 0 0 0 0 0 1 h 1\n"  // not a number
                                       "ODOM 1 2 3\n"                        // too few fields
                                       "RLASER 3 1 2 3 0 0 3.14 0 0 0 2 h 2\n");
  EXPECT_EQ(log.scans.size(), 2u);
  EXPECT_EQ(log.scans[1].laser, CarmenLaser::kRear);
  EXPECT_EQ(log.scans[1].scan.seq, 2u);
  ASSERT_EQ(log.errors.size(), 3u);
  EXPECT_EQ(log.errors[0].line, 2u);
  EXPECT_EQ(log.errors[1].line, 3u);
  EXPECT_NE(log.errors[1].message.find("'x'"), std::string::npos);
  EXPECT_EQ(log.errors[2].ToString().rfind("line 4: ODOM", 0), 0u);
}

TEST_F(CarmenLogTest, ReadsTheSharedLogs) {
  struct Expected {
    const char* file;
    std::size_t scans;
    std::size_t beams;
  };
  for (const Expected& expected :
       {Expected{"mit-csail.clf", 1988, 361}, Expected{"aces-corrected.log", 440, 180},
        Expected{"freiburg-079-corrected.prefix.log", 2108, 360}}) {
    SCOPED_TRACE(expected.file);
    const std::string text =
        testing::ReadSharedFile(std::string("data/laser_logs/") + expected.file);
    ASSERT_FALSE(text.empty());
    const CarmenLog log = ParseCarmenLog(text);
    EXPECT_TRUE(log.errors.empty()) << log.errors.front().ToString();
    ASSERT_EQ(log.scans.size(), expected.scans);
    EXPECT_EQ(log.scans.front().scan.ranges.size(), expected.beams);
    for (const CarmenScan& scan : log.scans) {
      for (const float range : scan.scan.ranges) {
        ASSERT_TRUE(std::isnan(range) || range < 81.0f) << "line " << scan.line;
      }
    }
  }
}

}  // namespace
}  // namespace sceam
