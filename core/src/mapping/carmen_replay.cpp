#include "sceam/mapping/carmen_replay.hpp"

namespace sceam {

Pose2 CarmenSensorOffset(const CarmenLog& log) {
  if (log.scans.empty()) return {};
  return Between(log.scans.front().odometry, log.scans.front().laser_pose);
}

CarmenReplayResult ReplayCarmenLog(const CarmenLog& log, Mapper& mapper,
                                   const std::optional<OdometryDriftOptions>& drift) {
  CarmenReplayResult result;
  if (log.scans.empty()) return result;
  const CarmenLaser laser = log.scans.front().laser;
  const Pose2 offset_inverse = mapper.options().sensor_offset.Inverse();
  std::optional<OdometryDrift> drifted;
  if (drift) drifted.emplace(*drift);
  result.reference.reserve(log.scans.size());
  for (const CarmenScan& scan : log.scans) {
    if (scan.laser != laser) {
      ++result.skipped_scans;
      continue;
    }
    const Pose2 odometry = drifted ? drifted->Apply(scan.odometry) : scan.odometry;
    const Result<ScanOutcome> outcome = mapper.AddScan(scan.scan, odometry);
    if (!outcome) {
      result.errors.push_back({scan.line, outcome.error().ToString()});
      continue;
    }
    if (outcome->applied) result.reference.push_back(scan.laser_pose * offset_inverse);
  }
  return result;
}

}  // namespace sceam
