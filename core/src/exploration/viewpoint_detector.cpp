#include "sceam/exploration/viewpoint_detector.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sceam/depth/boundary_distance.hpp"
#include "sceam/geometry/polygon_containment.hpp"
#include "sceam/gp/gaussian_process.hpp"
#include "sceam/peaks/coverage_peaks.hpp"
#include "sceam/peaks/mesh_normalization.hpp"
#include "sceam/peaks/peak_local_max.hpp"
#include "sceam/peaks/plateau_centre.hpp"
#include "sceam/peaks/prominence_peaks.hpp"
#include "sceam/sampling/uniform_sampler.hpp"

namespace sceam {
namespace {

void Notify(const StageCallback& on_stage_done, std::string_view stage) {
  if (on_stage_done) on_stage_done(stage);
}

int TrainingCount(const SamplingOptions& options, double area_m2) {
  if (options.samples_per_m2 <= 0.0) return options.samples;
  const int scaled = static_cast<int>(std::ceil(options.samples_per_m2 * area_m2));
  return std::clamp(scaled, options.min_samples, options.max_samples);
}

double Depth(const BoundaryDistance& boundary, const DepthOptions& options, const Point2& point) {
  return options.method == DepthMethod::kExact ? boundary.Exact(point)
                                               : boundary.ToNearestSample(point);
}

std::vector<MeshCell> SelectPeaks(const Mesh& mesh, const MeshValues& normalized,
                                  const PeakOptions& options) {
  if (options.rule == PeakRule::kProminence) {
    std::vector<MeshCell> cells;
    for (const ProminentPeak& peak :
         ProminentPeaks(mesh.mean, mesh.inside, options.min_prominence_m, options.min_depth_m)) {
      cells.push_back(
          options.plateau_tolerance_m > 0.0
              ? CentreOfPlateau(mesh.mean, mesh.inside, peak.cell, options.plateau_tolerance_m)
              : peak.cell);
    }
    // A plan with no spot min_depth_m deep (a cluttered arena) still has a best spot.
    if (cells.empty()) {
      const std::vector<ProminentPeak> summits =
          ProminentPeaks(mesh.mean, mesh.inside, 0.0, -std::numeric_limits<double>::infinity());
      if (!summits.empty()) cells.push_back(summits.front().cell);
    }
    return AddCoveragePeaks(mesh.mean, mesh.inside, mesh.grid, std::move(cells),
                            options.coverage_radius_m, options.min_depth_m);
  }
  const int size = std::max(mesh.grid.width, mesh.grid.height);
  // Python's round() (half to even), as the reference computes its spacing.
  const int min_distance =
      options.min_distance_cells >= 0
          ? options.min_distance_cells
          : static_cast<int>(std::nearbyint(options.min_distance_fraction * size));
  return PeakLocalMax(normalized, LocalMaximumOptions{.min_distance = min_distance,
                                                      .threshold_abs = options.threshold_abs,
                                                      .threshold_rel = options.threshold_rel,
                                                      .exclude_border = options.exclude_border});
}

}  // namespace

MeshGrid MakeMeshGrid(const BoundingBox& box, const MeshOptions& options) {
  MeshGrid grid{box, options.size, options.size};
  if (options.cell_size_m > 0.0) {
    const double cell = std::max({options.cell_size_m, box.Width() / (options.max_size - 1),
                                  box.Height() / (options.max_size - 1)});
    grid.width = std::max(2, static_cast<int>(std::ceil(box.Width() / cell)) + 1);
    grid.height = std::max(2, static_cast<int>(std::ceil(box.Height() / cell)) + 1);
  }
  return grid;
}

ViewpointResult DetectViewpoints(const MultiPolygon& plan, const ViewpointOptions& options,
                                 const std::optional<TrainingSet>& training,
                                 const StageCallback& on_stage_done) {
  ViewpointResult result;
  result.prepared = PreparePolygon(plan, options.prep);
  Notify(on_stage_done, "prep");
  if (result.prepared.empty()) return result;

  const BoundaryDistance boundary(result.prepared, options.depth.boundary_spacing_m);
  if (training) {
    result.training = *training;
    Notify(on_stage_done, "sampling");
  } else {
    result.training.points =
        SampleUniformInside(result.prepared, TrainingCount(options.sampling, Area(result.prepared)),
                            options.sampling.seed);
    Notify(on_stage_done, "sampling");
    for (const Point2& point : result.training.points) {
      result.training.depths.push_back(Depth(boundary, options.depth, point));
    }
  }
  Notify(on_stage_done, "depth");

  const bool depth_prior = options.gp.prior_mean == PriorMean::kDepth;
  Eigen::VectorXd targets(static_cast<Eigen::Index>(result.training.points.size()));
  for (std::size_t i = 0; i < result.training.points.size(); ++i) {
    const double prior = depth_prior ? boundary.Exact(result.training.points[i]) : 0.0;
    targets[static_cast<Eigen::Index>(i)] = result.training.depths[i] - prior;
  }
  // With the exact depth as both the targets and the prior mean (the defaults) every
  // residual is zero, the posterior mean is the prior, and the Cholesky factor (n^3 / 3,
  // 159 ms at 2,500 points on an office floor) would serve only the variance.
  const bool fit_needed = options.mesh.compute_variance || (targets.array() != 0.0).any();
  GaussianProcess process(options.gp);
  const bool fitted = fit_needed && process.Fit(result.training.points, targets);
  Notify(on_stage_done, "gp_fit");

  Mesh& mesh = result.mesh;
  mesh.grid = MakeMeshGrid(Bounds(result.prepared), options.mesh);
  if (fitted) {
    process.PredictOnGrid(mesh.grid, mesh.mean,
                          options.mesh.compute_variance ? &mesh.variance : nullptr);
  } else {
    mesh.mean = MeshValues::Zero(mesh.grid.height, mesh.grid.width);
  }
  const PolygonContainment containment(result.prepared);
  mesh.inside.resize(mesh.grid.height, mesh.grid.width);
  for (int row = 0; row < mesh.grid.height; ++row) {
    for (int col = 0; col < mesh.grid.width; ++col) {
      const Point2 cell = mesh.grid.CellCenter(col, row);
      mesh.inside(row, col) = containment.Contains(cell);
      // The depth is a prior inside the map only: outside, the distance to its boundary
      // would rise without bound and swamp a whole-mesh normalisation. Outside cells were
      // also most of the cost (an L-shaped office floor: 82 -> 21 ms for this stage).
      if (depth_prior && mesh.inside(row, col)) {
        mesh.mean(row, col) += static_cast<float>(boundary.Exact(cell));
      }
    }
  }
  Notify(on_stage_done, "gp_predict");

  const MeshValues normalized = NormalizeMesh(mesh, options.peaks.normalize_over);
  for (const MeshCell& cell : SelectPeaks(mesh, normalized, options.peaks)) {
    if (!mesh.inside(cell.row, cell.col)) continue;
    result.viewpoints.push_back(mesh.grid.CellCenter(cell.col, cell.row));
    result.peak_values.push_back(normalized(cell.row, cell.col));
  }
  Notify(on_stage_done, "peaks");
  return result;
}

}  // namespace sceam
