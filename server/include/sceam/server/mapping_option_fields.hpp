#pragma once

// The JSON field list of core's scan-mapping options (mapping/mapper.hpp), walked by
// OptionsDecoder and OptionsEncoder. Defaults stay in core's structs. The service's scan
// limits (beams, range, pose distance) are not a session's to change.

#include <numbers>

#include "sceam/mapping/mapper.hpp"
#include "sceam/server/option_visitors.hpp"

namespace sceam::server {

inline constexpr double kTurn = 2.0 * std::numbers::pi;

template <typename V>
void VisitFields(V& v, Pose2& pose) {
  v.Number("x", pose.x, {-10.0, 10.0});
  v.Number("y", pose.y, {-10.0, 10.0});
  v.Number("theta", pose.theta, {-kTurn, kTurn});
}

template <typename V>
void VisitFields(V& v, IcpOptions& o) {
  v.Number("max_correspondence_distance_m", o.max_correspondence_distance_m, {1e-3, 10.0});
  v.Integer("max_iterations", o.max_iterations, {1, 1000});
  v.Number("transformation_epsilon_m2", o.transformation_epsilon_m2, {0.0, 1.0});
  v.Number("rotation_epsilon_rad", o.rotation_epsilon_rad, {0.0, 1.0});
  v.Number("relative_mse_epsilon", o.relative_mse_epsilon, {0.0, 1.0});
  v.Number("huber_m", o.huber_m, {0.0, 10.0});
  v.Number("point_sigma_m", o.point_sigma_m, {1e-4, 10.0});
  v.Number("max_normal_angle_rad", o.max_normal_angle_rad, {0.0, std::numbers::pi});
  v.Number("inlier_distance_m", o.inlier_distance_m, {1e-3, 10.0});
}

template <typename V>
void VisitFields(V& v, ScanMatcherOptions& o) {
  v.Object("icp", o.icp);
  v.Number("decimation_m", o.decimation_m, {0.0, 10.0});
  v.Number("max_range_m", o.max_range_m, {0.1, 100.0});
  v.Count("min_points", o.min_points, {1, 10'000});
  v.Number("keyframe_translation_m", o.keyframe_translation_m, {0.0, 100.0});
  v.Number("keyframe_rotation_rad", o.keyframe_rotation_rad, {0.0, kTurn});
  v.Number("local_map_radius_m", o.local_map_radius_m, {0.1, 1000.0});
  v.Number("rebuild_distance_m", o.rebuild_distance_m, {0.01, 1000.0});
  v.Count("max_recent_points", o.max_recent_points, {1, 1'000'000});
  v.Number("map_spacing_m", o.map_spacing_m, {1e-3, 10.0});
  v.Number("min_inlier_fraction", o.min_inlier_fraction, {0.0, 1.0});
  v.Number("max_inlier_rms_m", o.max_inlier_rms_m, {0.0, 10.0});
  v.Number("max_correction_m", o.max_correction_m, {0.0, 100.0});
  v.Number("max_correction_rad", o.max_correction_rad, {0.0, kTurn});
}

template <typename V>
void VisitFields(V& v, OccupancyGridOptions& o) {
  v.Number("resolution_m", o.resolution_m, {0.01, 10.0});
  v.Number("hit_log_odds", o.hit_log_odds, {0.0, 20.0});
  v.Number("miss_log_odds", o.miss_log_odds, {-20.0, 0.0});
  v.Number("min_log_odds", o.min_log_odds, {-50.0, 0.0});
  v.Number("max_log_odds", o.max_log_odds, {0.0, 50.0});
  v.Number("hit_depth_m", o.hit_depth_m, {0.0, 1.0});
  v.Boolean("no_return_clears", o.no_return_clears);
  v.Number("no_return_clear_m", o.no_return_clear_m, {0.0, 100.0});
  v.Count("max_cells", o.max_cells, {1, 16'000'000});
  v.Box("region", o.region, 10'000.0);
  v.Number("occupied_threshold", o.occupied_threshold, {0.0, 1.0});
  v.Number("free_threshold", o.free_threshold, {0.0, 1.0});
}

template <typename V>
void VisitFields(V& v, PolygonMapOptions& o) {
  v.Number("keyframe_translation_m", o.keyframe_translation_m, {0.0, 100.0});
  v.Number("keyframe_rotation_rad", o.keyframe_rotation_rad, {0.0, kTurn});
  v.Number("simplify_tolerance_m", o.simplify_tolerance_m, {0.0, 1.0});
  v.Number("buffer_m", o.buffer_m, {-5.0, 5.0});
  v.Limit("max_range_m", o.max_range_m, {0.1, 100.0});
}

template <typename V>
void VisitFields(V& v, TrajectoryOptions& o) {
  v.Number("node_spacing_m", o.node_spacing_m, {0.01, 100.0});
}

template <typename V>
void VisitFields(V& v, MapperOptions& o) {
  v.Object("sensor_offset", o.sensor_offset);
  v.Boolean("use_scan_matching", o.use_scan_matching);
  v.Object("matcher", o.matcher);
  v.Object("grid", o.grid);
  v.Object("polygon", o.polygon);
  v.Object("trajectory", o.trajectory);
}

}  // namespace sceam::server
