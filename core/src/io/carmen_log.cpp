#include "sceam/io/carmen_log.hpp"

#include <charconv>
#include <cmath>
#include <numbers>
#include <optional>

namespace sceam {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

// The whitespace-separated fields of one line, without allocation per field.
std::vector<std::string_view> SplitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) fields.push_back(line.substr(start, i - start));
  }
  return fields;
}

// Throws nothing: a field that is not a whole finite number is reported by index.
class FieldReader {
 public:
  explicit FieldReader(const std::vector<std::string_view>& fields) : fields_(fields) {}

  double Number(std::size_t index) {
    double value = 0.0;
    if (index >= fields_.size()) {
      Fail("field " + std::to_string(index + 1) + " is missing");
      return 0.0;
    }
    const std::string_view text = fields_[index];
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
      Fail("field " + std::to_string(index + 1) + " '" + std::string(text) + "' is not a number");
    }
    return value;
  }

  Pose2 Pose(std::size_t index) { return {Number(index), Number(index + 1), Number(index + 2)}; }

  const std::optional<std::string>& error() const { return error_; }
  void Fail(std::string message) {
    if (!error_) error_ = std::move(message);
  }

 private:
  const std::vector<std::string_view>& fields_;
  std::optional<std::string> error_;
};

class Parser {
 public:
  explicit Parser(const CarmenOptions& options) : options_(options) {}

  void ParseLine(std::string_view line, std::size_t line_number) {
    const std::vector<std::string_view> fields = SplitFields(line);
    if (fields.empty() || fields[0].front() == '#') {
      ++log_.skipped_lines;
      return;
    }
    FieldReader reader(fields);
    const std::string_view type = fields[0];
    if (type == "FLASER" || type == "RLASER") {
      ParseOldLaser(fields, reader, line_number,
                    type == "FLASER" ? CarmenLaser::kFront : CarmenLaser::kRear);
    } else if (type == "ROBOTLASER1") {
      ParseRobotLaser(fields, reader, line_number);
    } else if (type == "ODOM") {
      ParseOdometry(fields, reader, line_number);
    } else if (type == "PARAM") {
      // 6 fields in most logs, 5 in ACES (no ipc timestamp).
      if (fields.size() < 5 || fields.size() > 6) {
        reader.Fail("PARAM: expected 5 or 6 fields, found " + std::to_string(fields.size()));
      } else {
        log_.params[std::string(fields[1])] = std::string(fields[2]);
      }
    } else {
      ++log_.skipped_lines;
    }
    if (reader.error()) log_.errors.push_back({line_number, *reader.error()});
  }

  CarmenLog Finish() && { return std::move(log_); }

 private:
  // FLASER num_readings r_1..r_N x y theta odom_x odom_y odom_theta ipc_ts host logger_ts
  void ParseOldLaser(const std::vector<std::string_view>& fields, FieldReader& reader,
                     std::size_t line_number, CarmenLaser laser) {
    const std::string_view type = fields[0];
    const double count = fields.size() > 1 ? reader.Number(1) : -1.0;
    if (reader.error()) return;
    if (count < 1.0 || count != std::floor(count) || fields.size() != count + 11) {
      reader.Fail(std::string(type) + ": expected num_readings + 11 fields, found " +
                  std::to_string(fields.size()));
      return;
    }
    const auto n = static_cast<std::size_t>(count);
    const bool front = laser == CarmenLaser::kFront;
    const std::optional<double> fov_deg =
        Param(front ? "laser_front_laser_fov" : "laser_rear_laser_fov");
    const std::optional<double> res_deg =
        Param(front ? "laser_front_laser_resolution" : "laser_rear_laser_resolution");
    const std::optional<double> max_m =
        Param(front ? "robot_front_laser_max" : "robot_rear_laser_max");
    CarmenScan out;
    out.laser = laser;
    out.line = line_number;
    LaserScan& scan = out.scan;
    const double fov = fov_deg ? *fov_deg * kDegree : std::numbers::pi;
    scan.angle_increment_rad = res_deg      ? *res_deg * kDegree
                               : n % 2 == 1 ? fov / static_cast<double>(n - 1)
                                            : fov / static_cast<double>(n);
    scan.angle_min_rad = -0.5 * fov;
    scan.angle_max_rad = scan.BeamAngle(n - 1);
    scan.range_max_m = max_m ? *max_m : options_.range_max_m;
    ReadRanges(reader, 2, n, scan);
    out.laser_pose = reader.Pose(2 + n);
    out.odometry = reader.Pose(5 + n);
    scan.stamp_s = reader.Number(8 + n);
    out.logger_stamp_s = reader.Number(10 + n);
    if (!reader.error()) AddScan(std::move(out));
  }

  // ROBOTLASER1 laser_type start_angle fov resolution max_range accuracy remission_mode
  //   N r_1..r_N M rem_1..rem_M laser_pose(3) robot_pose(3) tv rv fsd ssd turn_axis
  //   ipc_ts host logger_ts
  void ParseRobotLaser(const std::vector<std::string_view>& fields, FieldReader& reader,
                       std::size_t line_number) {
    const double count = fields.size() > 8 ? reader.Number(8) : -1.0;
    if (reader.error()) return;
    if (count < 1.0 || count != std::floor(count) || fields.size() < count + 10) {
      reader.Fail("ROBOTLASER1: num_readings does not match the line");
      return;
    }
    const auto n = static_cast<std::size_t>(count);
    const double remissions = reader.Number(9 + n);
    if (reader.error()) return;
    // Compared as doubles: a count too large for size_t must fail here, not in the cast.
    if (remissions < 0.0 || remissions != std::floor(remissions) ||
        static_cast<double>(fields.size()) != count + remissions + 24.0) {
      reader.Fail("ROBOTLASER1: expected " + std::to_string(24 + n) +
                  " + num_remissions fields, found " + std::to_string(fields.size()));
      return;
    }
    const std::size_t tail = 10 + n + static_cast<std::size_t>(remissions);
    CarmenScan out;
    out.laser = CarmenLaser::kRobotLaser;
    out.line = line_number;
    LaserScan& scan = out.scan;
    scan.angle_min_rad = reader.Number(2);
    scan.angle_increment_rad = reader.Number(4);
    scan.angle_max_rad = scan.BeamAngle(n - 1);
    scan.range_max_m = reader.Number(5);
    ReadRanges(reader, 9, n, scan);
    // The sensor writes its maximum for "nothing there".
    for (float& range : scan.ranges) {
      if (range >= scan.range_max_m) range = kNoReturn;
    }
    out.laser_pose = reader.Pose(tail);
    out.odometry = reader.Pose(tail + 3);
    scan.stamp_s = reader.Number(tail + 11);
    out.logger_stamp_s = reader.Number(tail + 13);
    if (!reader.error()) AddScan(std::move(out));
  }

  // ODOM x y theta tv rv accel ipc_ts host logger_ts
  void ParseOdometry(const std::vector<std::string_view>& fields, FieldReader& reader,
                     std::size_t line_number) {
    if (fields.size() != 10) {
      reader.Fail("ODOM: expected 10 fields, found " + std::to_string(fields.size()));
      return;
    }
    CarmenOdometry odometry{reader.Pose(1), reader.Number(4), reader.Number(5), reader.Number(7),
                            line_number};
    const double logger_stamp = reader.Number(9);
    if (reader.error()) return;
    // SLAM-corrected logs echo each scan's pose as an ODOM with both stamps zero.
    if (odometry.stamp_s == 0.0 && logger_stamp == 0.0) {
      ++log_.skipped_lines;
      return;
    }
    log_.odometry.push_back(odometry);
  }

  void ReadRanges(FieldReader& reader, std::size_t first, std::size_t n, LaserScan& scan) {
    scan.ranges.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double range = reader.Number(first + i);
      scan.ranges[i] = IsNoReturn(range) ? kNoReturn : static_cast<float>(range);
    }
  }

  bool IsNoReturn(double range) const {
    for (const double value : options_.no_return_ranges_m) {
      if (std::abs(range - value) <= options_.no_return_tolerance_m) return true;
    }
    return false;
  }

  std::optional<double> Param(std::string_view name) const {
    const auto it = log_.params.find(name);
    if (it == log_.params.end()) return std::nullopt;
    double value = 0.0;
    const std::string& text = it->second;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value) ||
        value <= 0.0) {
      return std::nullopt;
    }
    return value;
  }

  void AddScan(CarmenScan scan) {
    scan.scan.seq = log_.scans.size() + 1;
    log_.scans.push_back(std::move(scan));
  }

  const CarmenOptions& options_;
  CarmenLog log_;
};

}  // namespace

CarmenLog ParseCarmenLog(std::string_view text, const CarmenOptions& options) {
  Parser parser(options);
  std::size_t line_number = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    parser.ParseLine(text.substr(start, end - start), ++line_number);
    start = end + 1;
  }
  return std::move(parser).Finish();
}

}  // namespace sceam
