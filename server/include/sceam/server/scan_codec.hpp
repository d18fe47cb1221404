#pragma once

// JSON shape of a scan (ROS sensor_msgs/LaserScan plus the odometry pose):
//   {"seq": 7, "stamp": 12.5, "angle_min": -1.57, "angle_max": 1.57 (optional),
//    "angle_increment": 0.0087, "range_min": 0.1, "range_max": 30.0,
//    "ranges": [1.2, null, ...], "intensities": [...] (optional),
//    "pose": {"x": 0, "y": 0, "theta": 0}}
// null is a no-return beam (JSON has no NaN). Without angle_max the beams define it.

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sceam/scan/laser_scan.hpp"
#include "sceam/scan/scan_validation.hpp"
#include "sceam/server/json_reader.hpp"

namespace sceam::server {

inline constexpr std::size_t kMaxScansPerRequest = 1000;

struct ScanRequest {
  OdometryScan input;
  bool has_seq = false;  // without one the session numbers the scan (no idempotent retry)
  std::string path;      // where it sat in the request ("" or "scans[3]"), for errors
};

// One scan object, checked by core's ValidateScan; errors name "scans[i].field".
ScanRequest DecodeScan(const JsonReader& scan, const ScanLimits& limits);
// A scan object or {"scans": [...]} with 1..kMaxScansPerRequest scans.
std::vector<ScanRequest> DecodeScanBatch(const JsonReader& body, const ScanLimits& limits);

// The canonical form the journal stores; DecodeScan reads it back exactly (ranges are
// float32 values, which JSON doubles hold exactly).
nlohmann::json EncodeScan(const OdometryScan& input);

}  // namespace sceam::server
