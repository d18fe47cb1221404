#include "sceam/exploration/isceam_meshes.hpp"

#include <algorithm>
#include <random>
#include <vector>

#include "sceam/gp/gaussian_process.hpp"
#include "sceam/peaks/mesh_normalization.hpp"

namespace sceam {

std::optional<Mesh> InformativeMesh(const PlanningGrid& grid, const Mesh& visibility,
                                    const InformativeMeshOptions& options) {
  std::vector<std::size_t> uncertain;
  for (std::size_t i = 0; i < grid.values.size(); ++i) {
    const std::int8_t value = grid.values[i];
    if (value > options.p_low * 100.0 && value < options.p_high * 100.0) uncertain.push_back(i);
  }
  if (uncertain.empty()) return std::nullopt;
  // A seeded partial Fisher–Yates shuffle picks the subset, the same on every machine.
  std::mt19937_64 random(options.seed);
  const std::size_t count =
      std::min(uncertain.size(), static_cast<std::size_t>(std::max(options.max_samples, 1)));
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t j = i + static_cast<std::size_t>(random() % (uncertain.size() - i));
    std::swap(uncertain[i], uncertain[j]);
  }
  std::vector<Point2> points;
  Eigen::VectorXd targets(static_cast<Eigen::Index>(count));
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t index = uncertain[k];
    const GridCoord cell{static_cast<int>(index % grid.width),
                         static_cast<int>(index / grid.width)};
    points.push_back(grid.CellCenter(cell));
    targets[static_cast<Eigen::Index>(k)] = grid.values[index] / 100.0;
  }
  GaussianProcess process(options.gp);
  if (!process.Fit(points, targets)) return std::nullopt;
  Mesh mesh;
  mesh.grid = visibility.grid;
  mesh.inside = visibility.inside;
  process.PredictOnGrid(mesh.grid, mesh.mean, nullptr);
  return mesh;
}

Mesh CombinedMesh(const Mesh& visibility, const Mesh* informative, double informative_weight,
                  double zeta) {
  Mesh combined;
  combined.grid = visibility.grid;
  combined.inside = visibility.inside;
  combined.mean = NormalizeMesh(visibility, NormalizeOver::kInterior);
  if (informative) {
    combined.mean += static_cast<float>(informative_weight) *
                     NormalizeMesh(*informative, NormalizeOver::kInterior);
    combined.mean = NormalizeMesh(combined, NormalizeOver::kInterior);
  }
  combined.mean = (combined.mean < static_cast<float>(zeta)).select(0.0f, combined.mean);
  return combined;
}

}  // namespace sceam
