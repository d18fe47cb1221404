#pragma once

// Encodings of a GP mesh (gp/mesh.hpp) for GET .../mesh. All three keep the mesh's own
// layout: row-major, row 0 at the lowest y, `width` columns spaced like numpy.linspace
// over the bounding box.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "sceam/gp/mesh.hpp"

namespace sceam::server {

struct EncodedMesh {
  std::string body;
  std::string content_type;
  std::vector<std::pair<std::string, std::string>> headers;
};

// {layer, revision, grid{width, height, min, max, cell_width_m, cell_height_m}, mean[],
//  variance[] or null, inside[] (0/1)}; floats written in their shortest exact form.
EncodedMesh EncodeMeshJson(const Mesh& mesh, const std::string& layer, std::uint64_t revision);
// Little-endian float32 arrays back to back (mean, variance when computed, inside as
// 0/1), named in X-Mesh-Arrays; the grid's geometry in X-Mesh-* headers.
EncodedMesh EncodeMeshBinary(const Mesh& mesh, const std::string& layer, std::uint64_t revision);
// Binary little-endian PLY: one vertex per cell at (x, y, mean) with its variance and
// inside flag, two triangles per grid square whose corners all lie inside the map (every
// square when no cell does).
EncodedMesh EncodeMeshPly(const Mesh& mesh, const std::string& layer, std::uint64_t revision);

}  // namespace sceam::server
