#include "sceam/exploration/viewpoint_detector.hpp"

namespace sceam {

ViewpointOptions ViewpointOptions::Method() {
  ViewpointOptions options;
  options.prep = PrepOptions{.buffer_m = -0.25, .simplify_tolerance_m = 0.04};
  options.sampling = SamplingOptions{.samples = 300, .samples_per_m2 = 0.0, .seed = 0};
  options.depth = DepthOptions{.method = DepthMethod::kKdTree, .boundary_spacing_m = 0.05};
  options.gp = GpOptions{.kernel = KernelType::kMatern52,
                         .length_scale_m = 2.0,
                         .signal_variance = 1.0,
                         .noise_variance = 1e-4,
                         .prior_mean = PriorMean::kZero};
  options.mesh = MeshOptions{.size = 100, .cell_size_m = 0.0};
  options.peaks = PeakOptions{.rule = PeakRule::kLocalMaximum,
                              .normalize_over = NormalizeOver::kWholeMesh,
                              .min_distance_cells = -1,
                              .min_distance_fraction = 0.1,
                              .threshold_abs = 0.3,
                              .threshold_rel = 0.0,
                              .exclude_border = false};
  return options;
}

ViewpointOptions ViewpointOptions::Defaults() {
  ViewpointOptions options = Method();
  // Sample density, not a fixed count, so that a 3 000 m² office floor is resolved as
  // finely as a flat (FINDINGS: 1 sample per m² with exact targets follows the distance
  // field well).
  options.sampling.samples_per_m2 = 1.0;
  options.depth.method = DepthMethod::kExact;
  options.gp.length_scale_m = 1.0;
  // The exact depth is the GP's prior mean (the method's text calls it the mean
  // function), so the posterior mean is the distance field itself and the GP's variance
  // still says where training points are thin. A zero-mean GP's bumps cost 0.11 in
  // extra viewpoints on the room ground truth (shared/tools/room_hit.py).
  options.gp.prior_mean = PriorMean::kDepth;
  // Square cells of 0.2 m: a fixed 100 x 100 mesh has 1 m cells on a 100 m office floor.
  options.mesh.cell_size_m = 0.2;
  options.mesh.max_size = 600;
  // Rooms are told apart by how far their centre rises above the doorway, not by a
  // window of 10 % of the plan's width (FINDINGS: 0.61 of rooms hit with the window).
  options.peaks.rule = PeakRule::kProminence;
  options.peaks.normalize_over = NormalizeOver::kInterior;
  options.peaks.min_prominence_m = 0.2;
  options.peaks.min_depth_m = 0.5;
  options.peaks.coverage_radius_m = 8.0;
  // A long room's ridge is flat: its middle, not wherever the GP's residuals peak.
  options.peaks.plateau_tolerance_m = 0.1;
  return options;
}

ViewpointOptions ViewpointOptions::ForPolygonMap() {
  ViewpointOptions options = Defaults();
  options.prep.buffer_m = 0.0;
  return options;
}

}  // namespace sceam
