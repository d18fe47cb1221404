#pragma once

// CARMEN laser logs (the format of the Freiburg/Radish SLAM data sets) parsed from text.
// Understood: FLASER, RLASER, ROBOTLASER1, ODOM and PARAM; other messages (NEFF, SYNC,
// TRUEPOS, RAWLASER*, ...) and comments are skipped. A malformed line is reported with
// its 1-based line number and the rest of the log is still used.
//
// FLASER/RLASER carry no angles: beams fan from -fov/2 in steps of the resolution, taken
// from PARAM laser_{front,rear}_laser_{fov,resolution} (degrees) when the log sets them;
// otherwise a 180 degree fan with pi/(N-1) steps for odd N and pi/N for even N (the
// CARMEN/GMapping convention). Readings at a sensor's "no return" value become kNoReturn.

#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "sceam/geometry/pose2.hpp"
#include "sceam/scan/laser_scan.hpp"

namespace sceam {

struct CarmenOptions {
  // SICK LMS maximum in cm mode (81.91, 81.83) and the ACES log's 50 m.
  std::vector<double> no_return_ranges_m = {81.91, 81.83, 50.0};
  double no_return_tolerance_m = 0.005;
  // FLASER/RLASER carry no maximum; PARAM robot_{front,rear}_laser_max overrides this.
  double range_max_m = 80.0;
};

enum class CarmenLaser { kFront, kRear, kRobotLaser };

struct CarmenScan {
  CarmenLaser laser = CarmenLaser::kFront;
  LaserScan scan;    // seq counts the log's scans from 1; stamp is the ipc timestamp
  Pose2 laser_pose;  // first pose of the line: the laser's (corrected poses in SLAM logs)
  Pose2 odometry;    // the robot's odometry pose at the scan
  double logger_stamp_s = 0.0;
  std::size_t line = 0;
};

struct CarmenOdometry {
  Pose2 pose;
  double translational_velocity_mps = 0.0;
  double rotational_velocity_radps = 0.0;
  double stamp_s = 0.0;
  std::size_t line = 0;
};

struct CarmenLineError {
  std::size_t line = 0;
  std::string message;

  std::string ToString() const { return "line " + std::to_string(line) + ": " + message; }
};

struct CarmenLog {
  std::vector<CarmenScan> scans;
  std::vector<CarmenOdometry> odometry;  // zero-timestamp echoes are skipped
  std::map<std::string, std::string, std::less<>> params;
  std::vector<CarmenLineError> errors;
  std::size_t skipped_lines = 0;  // comments, blank lines, messages not understood, echoes
};

CarmenLog ParseCarmenLog(std::string_view text, const CarmenOptions& options = {});

}  // namespace sceam
