#include "sceam/peaks/mesh_normalization.hpp"

#include <limits>

namespace sceam {

MeshValues NormalizeMesh(const Mesh& mesh, NormalizeOver over) {
  float low = std::numeric_limits<float>::infinity();
  float high = -std::numeric_limits<float>::infinity();
  for (Eigen::Index i = 0; i < mesh.mean.size(); ++i) {
    if (over == NormalizeOver::kInterior && !mesh.inside.data()[i]) continue;
    low = std::min(low, mesh.mean.data()[i]);
    high = std::max(high, mesh.mean.data()[i]);
  }
  if (!(high > low)) return MeshValues::Zero(mesh.mean.rows(), mesh.mean.cols());
  MeshValues normalized = (mesh.mean - low) / (high - low);
  if (over == NormalizeOver::kInterior) normalized = mesh.inside.select(normalized, 0.0f);
  return normalized;
}

}  // namespace sceam
