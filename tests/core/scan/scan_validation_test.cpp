#include "sceam/scan/scan_validation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace sceam {
namespace {

class ScanValidationTest : public ::testing::Test {
 protected:
  static LaserScan ValidScan(int beams = 181) {
    LaserScan scan;
    scan.angle_min_rad = -std::numbers::pi / 2;
    scan.angle_increment_rad = std::numbers::pi / 180;
    scan.angle_max_rad = scan.BeamAngle(beams - 1);
    scan.range_min_m = 0.1;
    scan.range_max_m = 30.0;
    scan.ranges.assign(beams, 2.0f);
    return scan;
  }
  static std::string FieldOf(const LaserScan& scan) {
    const Result<Valid> result = ValidateScan(scan, ScanLimits{});
    return result ? "" : result.error().field;
  }
};

TEST_F(ScanValidationTest, AcceptsAValidScanWithNoReturns) {
  LaserScan scan = ValidScan();
  scan.ranges[3] = kNoReturn;
  scan.ranges[4] = std::numeric_limits<float>::infinity();
  scan.ranges[5] = 55.0f;  // above range_max: a no-return, not an error
  scan.ranges[6] = 0.01f;  // below range_min: likewise
  EXPECT_TRUE(ValidateScan(scan, ScanLimits{}));
  EXPECT_FALSE(scan.IsReturn(scan.ranges[5]));
  EXPECT_FALSE(scan.IsReturn(scan.ranges[6]));
  EXPECT_EQ(ScanPoints(scan).size(), 177u);
}

TEST_F(ScanValidationTest, NamesTheOffendingField) {
  LaserScan scan = ValidScan();
  scan.ranges.push_back(1.0f);  // one beam more than the angles allow
  EXPECT_EQ(FieldOf(scan), "ranges");

  scan = ValidScan();
  scan.angle_increment_rad = 0.0;
  EXPECT_EQ(FieldOf(scan), "angle_increment");
  scan.angle_increment_rad = -0.01;
  EXPECT_EQ(FieldOf(scan), "angle_increment");
  scan.angle_increment_rad = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(FieldOf(scan), "angle_increment");

  scan = ValidScan();
  scan.range_max_m = 100.5;
  EXPECT_EQ(FieldOf(scan), "range_max");

  scan = ValidScan();
  scan.intensities.assign(3, 1.0f);
  EXPECT_EQ(FieldOf(scan), "intensities");

  scan = ValidScan();
  scan.ranges.clear();
  scan.angle_max_rad = scan.angle_min_rad;
  EXPECT_EQ(FieldOf(scan), "ranges");
}

TEST_F(ScanValidationTest, BoundsTheBeamCount) {
  LaserScan scan;
  scan.angle_min_rad = 0.0;
  scan.angle_increment_rad = 2.0 * std::numbers::pi / 10'001;
  scan.range_max_m = 10.0;
  scan.ranges.assign(10'000, 1.0f);
  scan.angle_max_rad = scan.BeamAngle(9'999);
  EXPECT_TRUE(ValidateScan(scan, ScanLimits{}));
  scan.ranges.push_back(1.0f);
  scan.angle_max_rad = scan.BeamAngle(10'000);
  const Result<Valid> result = ValidateScan(scan, ScanLimits{});
  ASSERT_FALSE(result);
  EXPECT_EQ(result.error().field, "ranges");
  EXPECT_NE(result.error().message.find("10000"), std::string::npos);
}

TEST_F(ScanValidationTest, BoundsThePose) {
  const LaserScan scan = ValidScan();
  EXPECT_TRUE(ValidateScan(OdometryScan{scan, {9'999.0, 0.0, 0.0}}, ScanLimits{}));
  const Result<Valid> far = ValidateScan(OdometryScan{scan, {8'000.0, 7'000.0, 0.0}}, ScanLimits{});
  ASSERT_FALSE(far);
  EXPECT_EQ(far.error().field, "pose");
  EXPECT_FALSE(ValidateScan(OdometryScan{scan, {0.0, 0.0, std::nan("")}}, ScanLimits{}));
}

}  // namespace
}  // namespace sceam
