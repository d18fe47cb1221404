#pragma once

#include "sceam/gp/mesh.hpp"
#include "sceam/peaks/peak_options.hpp"

namespace sceam {

// Min–max normalisation of a mesh's mean to [0, 1]. Over the interior, cells outside the
// plan are set to 0 so that they can never be peaks. A flat mesh normalises to zeros.
MeshValues NormalizeMesh(const Mesh& mesh, NormalizeOver over);

}  // namespace sceam
