#pragma once

// The JSON field list of core's viewpoint-pipeline options (exploration/viewpoint_detector.hpp),
// walked by OptionsDecoder and OptionsEncoder. Defaults stay in core's structs; this file
// only names the fields, their spellings and the bounds the service accepts (the bounds
// also cap the work one request can cause: GP samples and mesh cells).

#include "sceam/exploration/viewpoint_detector.hpp"
#include "sceam/server/option_visitors.hpp"

namespace sceam::server {

inline constexpr int kMaxGpSamples = 5000;
inline constexpr int kMaxMeshSide = 1000;

inline constexpr EnumName<DepthMethod> kDepthMethods[] = {{"kd_tree", DepthMethod::kKdTree},
                                                          {"exact", DepthMethod::kExact}};
inline constexpr EnumName<KernelType> kKernels[] = {{"matern52", KernelType::kMatern52},
                                                    {"rbf", KernelType::kRbf}};
inline constexpr EnumName<PriorMean> kPriorMeans[] = {{"zero", PriorMean::kZero},
                                                      {"depth", PriorMean::kDepth}};
inline constexpr EnumName<PeakRule> kPeakRules[] = {{"local_maximum", PeakRule::kLocalMaximum},
                                                    {"prominence", PeakRule::kProminence}};
inline constexpr EnumName<NormalizeOver> kNormalizeOver[] = {
    {"whole_mesh", NormalizeOver::kWholeMesh}, {"interior", NormalizeOver::kInterior}};
inline constexpr Preset<ViewpointOptions> kViewpointPresets[] = {
    {"defaults", &ViewpointOptions::Defaults}, {"method", &ViewpointOptions::Method}};

template <typename V>
void VisitFields(V& v, PrepOptions& o) {
  v.Number("buffer_m", o.buffer_m, {-5.0, 5.0});
  v.Number("simplify_tolerance_m", o.simplify_tolerance_m, {0.0, 1.0});
}

template <typename V>
void VisitFields(V& v, SamplingOptions& o) {
  v.Integer("samples", o.samples, {1, kMaxGpSamples});
  v.Number("samples_per_m2", o.samples_per_m2, {0.0, 100.0});
  v.Integer("min_samples", o.min_samples, {1, kMaxGpSamples});
  v.Integer("max_samples", o.max_samples, {1, kMaxGpSamples});
  v.Seed("seed", o.seed);
}

template <typename V>
void VisitFields(V& v, DepthOptions& o) {
  v.Choice("method", o.method, kDepthMethods);
  v.Number("boundary_spacing_m", o.boundary_spacing_m, {0.005, 1.0});
}

template <typename V>
void VisitFields(V& v, GpOptions& o) {
  v.Choice("kernel", o.kernel, kKernels);
  v.Number("length_scale_m", o.length_scale_m, {0.01, 100.0});
  v.Number("signal_variance", o.signal_variance, {1e-6, 1e6});
  v.Number("noise_variance", o.noise_variance, {1e-10, 1e3});
  v.Choice("prior_mean", o.prior_mean, kPriorMeans);
}

template <typename V>
void VisitFields(V& v, MeshOptions& o) {
  v.Integer("size", o.size, {2, kMaxMeshSide});
  v.Number("cell_size_m", o.cell_size_m, {0.0, 100.0});
  v.Integer("max_size", o.max_size, {2, kMaxMeshSide});
  v.Boolean("compute_variance", o.compute_variance);
}

template <typename V>
void VisitFields(V& v, PeakOptions& o) {
  v.Choice("rule", o.rule, kPeakRules);
  v.Choice("normalize_over", o.normalize_over, kNormalizeOver);
  v.Integer("min_distance_cells", o.min_distance_cells, {-1, kMaxMeshSide});
  v.Number("min_distance_fraction", o.min_distance_fraction, {0.0, 1.0});
  v.Number("threshold_abs", o.threshold_abs, {-1.0, 1.0});
  v.Number("threshold_rel", o.threshold_rel, {0.0, 1.0});
  v.Boolean("exclude_border", o.exclude_border);
  v.Number("min_prominence_m", o.min_prominence_m, {0.0, 100.0});
  v.Number("min_depth_m", o.min_depth_m, {0.0, 100.0});
  v.Number("coverage_radius_m", o.coverage_radius_m, {0.0, 1000.0});
  v.Number("plateau_tolerance_m", o.plateau_tolerance_m, {0.0, 100.0});
}

template <typename V>
void VisitFields(V& v, ViewpointOptions& o) {
  v.StartFrom("preset", o, kViewpointPresets);
  v.Object("prep", o.prep);
  v.Object("sampling", o.sampling);
  v.Object("depth", o.depth);
  v.Object("gp", o.gp);
  v.Object("mesh", o.mesh);
  v.Object("peaks", o.peaks);
}

}  // namespace sceam::server
