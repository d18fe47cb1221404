#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string_view>
#include <vector>

#include "sceam/geometry/polygon.hpp"
#include "sceam/gp/gp_options.hpp"
#include "sceam/gp/mesh.hpp"
#include "sceam/peaks/peak_options.hpp"
#include "sceam/polygon/polygon_preparation.hpp"

namespace sceam {

enum class DepthMethod {
  kKdTree,  // nearest point of the boundary densified to boundary_spacing_m (the method)
  kExact,   // exact point-to-segment distance
};

struct SamplingOptions {
  int samples = 300;            // used when samples_per_m2 is 0
  double samples_per_m2 = 0.0;  // > 0: the count scales with the prepared area
  int min_samples = 50;
  int max_samples = 2500;
  std::uint64_t seed = 0;
};

struct DepthOptions {
  DepthMethod method = DepthMethod::kKdTree;
  double boundary_spacing_m = 0.05;
};

struct MeshOptions {
  int size = 100;            // cells per side when cell_size_m is 0 (the method)
  double cell_size_m = 0.0;  // > 0: square-ish cells of this size, capped by max_size
  int max_size = 1000;
  bool compute_variance = false;
};

// Everything the floor-plan viewpoint pipeline can be tuned by, in stage order.
struct ViewpointOptions {
  PrepOptions prep;
  SamplingOptions sampling;
  DepthOptions depth;
  GpOptions gp;
  MeshOptions mesh;
  PeakOptions peaks;

  // The method's exact settings, which the Python reference in shared/anchors reproduces.
  static ViewpointOptions Method();
  // Ours: finds a viewpoint in every room of office floors as well as houses.
  static ViewpointOptions Defaults();
  // Defaults for a polygon map built from scans, whose keyframes PolygonMap has already
  // shrunk by its buffer: shrinking again would close 0.8 m doorways (0.8 - 4 x 0.25 < 0)
  // and hide every room seen through one.
  static ViewpointOptions ForPolygonMap();
};

// Training points with their targets (depth, in metres), e.g. the reference's
// `expected/*.samples.json`, so both sides can run on identical data.
struct TrainingSet {
  std::vector<Point2> points;
  std::vector<double> depths;
};

struct ViewpointResult {
  std::vector<Point2> viewpoints;   // metres, highest peak first, inside the prepared plan
  std::vector<double> peak_values;  // the normalised mesh value at each viewpoint
  MultiPolygon prepared;            // the plan after buffer and simplification
  TrainingSet training;
  Mesh mesh;  // the visibility mesh
};

// Called after each stage ("prep", "sampling", "depth", "gp_fit", "gp_predict", "peaks")
// so that a caller with a clock can time them; core has none.
using StageCallback = std::function<void(std::string_view stage)>;

// The visibility-mesh pipeline: prepare the plan, sample training points, depth targets,
// GP fit and predict on the mesh, normalise, pick peaks. `training` replaces sampling
// and depth when given. Returns no viewpoints (not an error) when the prepared plan is
// empty.
ViewpointResult DetectViewpoints(const MultiPolygon& plan, const ViewpointOptions& options,
                                 const std::optional<TrainingSet>& training = std::nullopt,
                                 const StageCallback& on_stage_done = nullptr);

// The mesh geometry the options give for a prepared plan's bounding box.
MeshGrid MakeMeshGrid(const BoundingBox& box, const MeshOptions& options);

}  // namespace sceam
