// Every shared log replays to the end; the two SLAM-corrected logs, fed their own poses
// perturbed by the benchmark's seeded drift, are corrected back towards those poses.
#include "sceam/mapping/carmen_replay.hpp"

#include <gtest/gtest.h>

#include "../test_data.hpp"

namespace sceam {
namespace {

class CarmenReplayTest : public ::testing::Test {
 protected:
  struct Run {
    std::size_t scans = 0;
    std::size_t rejected = 0;
    double rms_m = 0.0;
    double odometry_rms_m = 0.0;
  };

  static Run Replay(const char* file, bool drift) {
    const CarmenLog log =
        ParseCarmenLog(testing::ReadSharedFile(std::string("data/laser_logs/") + file));
    EXPECT_TRUE(log.errors.empty());
    MapperOptions options;
    options.sensor_offset = CarmenSensorOffset(log);
    Mapper mapper(options);
    const std::optional<OdometryDriftOptions> drift_options =
        drift ? std::optional(OdometryDriftOptions{.seed = 1}) : std::nullopt;
    const CarmenReplayResult result = ReplayCarmenLog(log, mapper, drift_options);
    EXPECT_TRUE(result.errors.empty()) << result.errors.front().ToString();
    EXPECT_EQ(mapper.scan_count(), log.scans.size());
    std::vector<Pose2> poses, odometry;
    for (const TrajectoryPose& pose : mapper.trajectory().poses()) poses.push_back(pose.pose);
    OdometryDrift replayed_drift(drift_options.value_or(OdometryDriftOptions{}));
    for (const CarmenScan& scan : log.scans) {
      odometry.push_back(drift ? replayed_drift.Apply(scan.odometry) : scan.odometry);
    }
    Run run{mapper.scan_count(), mapper.rejected_matches(),
            RmsPositionError(poses, result.reference),
            RmsPositionError(odometry, result.reference)};
    std::printf("%s: %zu scans, %zu rejected, rms %.3f m (odometry %.3f m)\n", file, run.scans,
                run.rejected, run.rms_m, run.odometry_rms_m);
    EXPECT_FALSE(mapper.Polygons().empty());
    EXPECT_GT(mapper.grid().FreeAreaM2(), 100.0);
    return run;
  }
};

TEST_F(CarmenReplayTest, MitCsailReplaysToTheEnd) {
  const Run run = Replay("mit-csail.clf", false);
  EXPECT_EQ(run.scans, 1988u);
  EXPECT_LT(run.rejected, run.scans / 10);
}

TEST_F(CarmenReplayTest, Freiburg079WithDriftStaysCloseToTheCorrectedPoses) {
  const Run run = Replay("freiburg-079-corrected.prefix.log", true);
  EXPECT_EQ(run.scans, 2108u);
  EXPECT_LE(run.rms_m, 0.25);
  EXPECT_LT(run.rms_m, run.odometry_rms_m);
}

TEST_F(CarmenReplayTest, AcesWithDriftIsCorrected) {
  const Run run = Replay("aces-corrected.log", true);
  EXPECT_EQ(run.scans, 440u);
  EXPECT_LT(run.rms_m, run.odometry_rms_m);
  // No loop closure yet: ACES's loops leave metres of drift for any local matcher (MRPT's
  // icp-slam: 2.9 m even on the corrected poses), and how much depends on rounding: 0.44 m
  // in the GCC -O3 build, 1.01 m in the clang -O1 sanitizer build. Odometry alone: 25 m.
  EXPECT_LE(run.rms_m, 1.5);
}

}  // namespace
}  // namespace sceam
