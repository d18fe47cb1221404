#pragma once

#include <cstdint>
#include <optional>

#include "sceam/gp/gp_options.hpp"
#include "sceam/gp/mesh.hpp"
#include "sceam/grid/planning_grid.hpp"

namespace sceam {

struct InformativeMeshOptions {
  // Cells whose occupancy probability lies strictly between these train the GP. The
  // method's text says 0.3–0.5 (its code used 0.1–0.5).
  double p_low = 0.3;
  double p_high = 0.5;
  // A grid has tens of thousands of such cells; a seeded random subset of this many
  // trains the GP (the method's visibility GP uses 300 samples).
  int max_samples = 300;
  std::uint64_t seed = 0;
  // The method's Matérn 5/2 with a 3 m length scale. Uncertain cells lie 5 cm apart, so
  // the noise is larger than the visibility GP's to keep the Cholesky factor stable.
  GpOptions gp{.kernel = KernelType::kMatern52,
               .length_scale_m = 3.0,
               .signal_variance = 1.0,
               .noise_variance = 1e-2,
               .prior_mean = PriorMean::kZero};
};

// The informative mesh of iSCEAM: a GP trained on uncertain occupancy cells with their
// probability as target, predicted on the visibility mesh's grid (so the two add cell by
// cell) and masked by its `inside`. None when the grid has no uncertain cell or the fit
// fails.
std::optional<Mesh> InformativeMesh(const PlanningGrid& grid, const Mesh& visibility,
                                    const InformativeMeshOptions& options);

// The combined mesh: normalise(normalise(visibility) + weight · normalise(informative))
// over the interior, cells below zeta set to 0. Without an informative mesh it is the
// normalised visibility mesh, thresholded the same way.
Mesh CombinedMesh(const Mesh& visibility, const Mesh* informative, double informative_weight,
                  double zeta);

}  // namespace sceam
