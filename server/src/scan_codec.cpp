#include "sceam/server/scan_codec.hpp"

#include <cmath>
#include <numbers>

#include "sceam/server/api_error.hpp"
#include "sceam/server/geometry_codec.hpp"

namespace sceam::server {
namespace {

constexpr double kMaxScanAngleRad = 2.0 * std::numbers::pi;

std::vector<float> DecodeBeams(const JsonReader& array, bool allow_null) {
  const std::size_t n = array.ArraySize();
  std::vector<float> values(n);
  const nlohmann::json& json = array.json();
  for (std::size_t i = 0; i < n; ++i) {
    const nlohmann::json& value = json[i];
    if (value.is_number()) {
      values[i] = static_cast<float>(value.get<double>());
    } else if (value.is_null() && allow_null) {
      values[i] = kNoReturn;
    } else {
      array.Element(i).Number();  // throws, naming the element
    }
  }
  return values;
}

nlohmann::json EncodeBeams(const std::vector<float>& values) {
  nlohmann::json array = nlohmann::json::array();
  array.get_ref<nlohmann::json::array_t&>().reserve(values.size());
  for (const float value : values) {
    if (std::isnan(value)) {
      array.push_back(nullptr);
    } else {
      array.push_back(static_cast<double>(value));
    }
  }
  return array;
}

}  // namespace

ScanRequest DecodeScan(const JsonReader& scan, const ScanLimits& limits) {
  scan.OnlyKeys({"seq", "stamp", "angle_min", "angle_max", "angle_increment", "range_min",
                 "range_max", "ranges", "intensities", "pose"});
  ScanRequest request;
  request.path = scan.path();
  LaserScan& laser = request.input.scan;
  if (auto seq = scan.Optional("seq")) {
    laser.seq = seq->Unsigned();
    request.has_seq = true;
  }
  laser.stamp_s = scan.Has("stamp") ? scan.Required("stamp").Number() : 0.0;
  laser.angle_min_rad = scan.Required("angle_min").Number();
  laser.angle_increment_rad = scan.Required("angle_increment").Number();
  // Core only asks for finite angles; at 1e300 rad every beam rounds to one direction, and
  // an increment above a turn makes angle_max infinite, which core would blame on
  // angle_min.
  if (!(std::abs(laser.angle_min_rad) <= kMaxScanAngleRad)) {
    throw ApiError::Unprocessable(scan.ChildPath("angle_min"), "must lie in [-2 pi, 2 pi]");
  }
  if (!(laser.angle_increment_rad <= kMaxScanAngleRad)) {
    throw ApiError::Unprocessable(scan.ChildPath("angle_increment"), "must not exceed 2 pi");
  }
  laser.range_min_m = scan.Required("range_min").Number();
  laser.range_max_m = scan.Required("range_max").Number();
  laser.ranges = DecodeBeams(scan.Required("ranges"), true);
  if (auto intensities = scan.Optional("intensities")) {
    laser.intensities = DecodeBeams(*intensities, false);
  }
  laser.angle_max_rad = scan.Has("angle_max")
                            ? scan.Required("angle_max").Number()
                            : laser.BeamAngle(laser.ranges.empty() ? 0 : laser.ranges.size() - 1);
  request.input.odometry = DecodePose(scan.Required("pose"));
  if (Result<Valid> valid = ValidateScan(request.input, limits); !valid) {
    throw ApiError::FromInputError(valid.error(), scan.path());
  }
  return request;
}

std::vector<ScanRequest> DecodeScanBatch(const JsonReader& body, const ScanLimits& limits) {
  if (!body.json().is_object()) body.ExpectObject();  // names the type error
  std::vector<ScanRequest> scans;
  if (!body.json().contains("scans")) {
    scans.push_back(DecodeScan(body, limits));
    return scans;
  }
  body.OnlyKeys({"scans"});
  const JsonReader list = body.Required("scans");
  const std::size_t count = list.ArraySize();
  if (count == 0 || count > kMaxScansPerRequest) {
    throw ApiError::Unprocessable(list.path(), std::to_string(count) +
                                                   " scans; a request holds 1 to " +
                                                   std::to_string(kMaxScansPerRequest));
  }
  scans.reserve(count);
  for (std::size_t i = 0; i < count; ++i) scans.push_back(DecodeScan(list.Element(i), limits));
  return scans;
}

nlohmann::json EncodeScan(const OdometryScan& input) {
  const LaserScan& scan = input.scan;
  nlohmann::json json = {{"seq", scan.seq},
                         {"stamp", scan.stamp_s},
                         {"angle_min", scan.angle_min_rad},
                         {"angle_max", scan.angle_max_rad},
                         {"angle_increment", scan.angle_increment_rad},
                         {"range_min", scan.range_min_m},
                         {"range_max", scan.range_max_m},
                         {"ranges", EncodeBeams(scan.ranges)},
                         {"pose", EncodePose(input.odometry)}};
  if (!scan.intensities.empty()) json["intensities"] = EncodeBeams(scan.intensities);
  return json;
}

}  // namespace sceam::server
