#pragma once

// Runs a parsed CARMEN log through a Mapper, as the replay command, the log tests and the
// benchmark all do. Only the laser of the log's first scan is used (the mapper has one
// sensor offset); its mounting is read from that scan's two poses. Optionally the
// odometry is perturbed by seeded drift, and the log's own poses are kept as the
// reference to score the corrected trajectory against.

#include <optional>
#include <vector>

#include "sceam/io/carmen_log.hpp"
#include "sceam/mapping/mapper.hpp"
#include "sceam/mapping/odometry_drift.hpp"

namespace sceam {

struct CarmenReplayResult {
  std::vector<CarmenLineError> errors;  // scans the mapper refused, by line
  std::vector<Pose2> reference;         // the log's robot pose of every applied scan
  std::size_t skipped_scans = 0;        // from another laser than the first scan's
};

// The laser's pose on the robot: odometry^-1 * laser pose of the first scan.
Pose2 CarmenSensorOffset(const CarmenLog& log);

CarmenReplayResult ReplayCarmenLog(const CarmenLog& log, Mapper& mapper,
                                   const std::optional<OdometryDriftOptions>& drift = {});

}  // namespace sceam
