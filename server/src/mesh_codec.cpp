#include "sceam/server/mesh_codec.hpp"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>

namespace sceam::server {
namespace {

static_assert(std::endian::native == std::endian::little,
              "the binary mesh encodings write host floats as little-endian");

void AppendFloat(std::string& out, float value) {
  if (!std::isfinite(value)) {
    out += "null";
    return;
  }
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, result.ptr);
}

void AppendDouble(std::string& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, result.ptr);
}

template <typename Values>
void AppendArray(std::string& out, const Values& values) {
  out += '[';
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    if (i > 0) out += ',';
    AppendFloat(out, static_cast<float>(values.data()[i]));
  }
  out += ']';
}

template <typename T>
void AppendBinary(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

bool HasVariance(const Mesh& mesh) { return mesh.variance.size() == mesh.mean.size(); }
bool HasInside(const Mesh& mesh) { return mesh.inside.size() == mesh.mean.size(); }

std::vector<std::pair<std::string, std::string>> GridHeaders(const Mesh& mesh,
                                                             const std::string& layer,
                                                             std::uint64_t revision) {
  auto number = [](double value) {
    std::string text;
    AppendDouble(text, value);
    return text;
  };
  const MeshGrid& grid = mesh.grid;
  return {{"X-Mesh-Layer", layer},
          {"X-Revision", std::to_string(revision)},
          {"X-Mesh-Width", std::to_string(grid.width)},
          {"X-Mesh-Height", std::to_string(grid.height)},
          {"X-Mesh-Min-X", number(grid.box.min.x())},
          {"X-Mesh-Min-Y", number(grid.box.min.y())},
          {"X-Mesh-Max-X", number(grid.box.max.x())},
          {"X-Mesh-Max-Y", number(grid.box.max.y())},
          {"X-Mesh-Row-Order", "bottom-up"}};
}

}  // namespace

EncodedMesh EncodeMeshJson(const Mesh& mesh, const std::string& layer, std::uint64_t revision) {
  const MeshGrid& grid = mesh.grid;
  std::string out;
  out.reserve(static_cast<std::size_t>(mesh.mean.size()) * 24 + 256);
  out += "{\"layer\":\"" + layer + "\",\"revision\":" + std::to_string(revision);
  out += ",\"grid\":{\"width\":" + std::to_string(grid.width) +
         ",\"height\":" + std::to_string(grid.height) + ",\"min\":[";
  AppendDouble(out, grid.box.min.x());
  out += ',';
  AppendDouble(out, grid.box.min.y());
  out += "],\"max\":[";
  AppendDouble(out, grid.box.max.x());
  out += ',';
  AppendDouble(out, grid.box.max.y());
  out += "],\"cell_width_m\":";
  AppendDouble(out, grid.CellWidth());
  out += ",\"cell_height_m\":";
  AppendDouble(out, grid.CellHeight());
  out += "},\"mean\":";
  AppendArray(out, mesh.mean);
  out += ",\"variance\":";
  if (HasVariance(mesh)) {
    AppendArray(out, mesh.variance);
  } else {
    out += "null";
  }
  out += ",\"inside\":[";
  for (Eigen::Index i = 0; i < mesh.inside.size(); ++i) {
    if (i > 0) out += ',';
    out += mesh.inside.data()[i] ? '1' : '0';
  }
  out += "]}";
  return {std::move(out), "application/json", {{"X-Revision", std::to_string(revision)}}};
}

EncodedMesh EncodeMeshBinary(const Mesh& mesh, const std::string& layer, std::uint64_t revision) {
  const auto cells = static_cast<std::size_t>(mesh.mean.size());
  std::string out;
  out.reserve(cells * 3 * sizeof(float));
  std::string arrays = "mean";
  for (std::size_t i = 0; i < cells; ++i) AppendBinary(out, mesh.mean.data()[i]);
  if (HasVariance(mesh)) {
    arrays += ",variance";
    for (std::size_t i = 0; i < cells; ++i) AppendBinary(out, mesh.variance.data()[i]);
  }
  if (HasInside(mesh)) {
    arrays += ",inside";
    for (std::size_t i = 0; i < cells; ++i) AppendBinary(out, mesh.inside.data()[i] ? 1.0f : 0.0f);
  }
  EncodedMesh encoded{std::move(out), "application/octet-stream",
                      GridHeaders(mesh, layer, revision)};
  encoded.headers.emplace_back("X-Mesh-Arrays", arrays);
  encoded.headers.emplace_back("X-Mesh-Dtype", "float32-le");
  return encoded;
}

EncodedMesh EncodeMeshPly(const Mesh& mesh, const std::string& layer, std::uint64_t revision) {
  const MeshGrid& grid = mesh.grid;
  const int width = grid.width;
  const int height = grid.height;
  const bool has_variance = HasVariance(mesh);
  const bool has_inside = HasInside(mesh) && mesh.inside.any();
  auto index = [width](int col, int row) { return row * width + col; };
  auto inside = [&](int col, int row) {
    return !has_inside || mesh.inside.data()[index(col, row)];
  };

  std::vector<std::int32_t> squares;  // lower-left corner index of each emitted square
  for (int row = 0; row + 1 < height; ++row) {
    for (int col = 0; col + 1 < width; ++col) {
      if (inside(col, row) && inside(col + 1, row) && inside(col, row + 1) &&
          inside(col + 1, row + 1)) {
        squares.push_back(index(col, row));
      }
    }
  }
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment sceam " + layer +
                    " mesh, revision " + std::to_string(revision) + ", z = GP mean (m)\n";
  out += "element vertex " + std::to_string(width * height) + "\n";
  out += "property float x\nproperty float y\nproperty float z\n";
  if (has_variance) out += "property float variance\n";
  out += "property uchar inside\n";
  out += "element face " + std::to_string(squares.size() * 2) + "\n";
  out += "property list uchar int vertex_indices\nend_header\n";
  for (int row = 0; row < height; ++row) {
    for (int col = 0; col < width; ++col) {
      const int i = index(col, row);
      AppendBinary(out, static_cast<float>(grid.X(col)));
      AppendBinary(out, static_cast<float>(grid.Y(row)));
      AppendBinary(out, mesh.mean.data()[i]);
      if (has_variance) AppendBinary(out, mesh.variance.data()[i]);
      AppendBinary(out, static_cast<std::uint8_t>(HasInside(mesh) && mesh.inside.data()[i]));
    }
  }
  for (const std::int32_t corner : squares) {
    const std::int32_t up = corner + width;
    const std::int32_t triangles[2][3] = {{corner, corner + 1, up + 1}, {corner, up + 1, up}};
    for (const auto& triangle : triangles) {
      AppendBinary(out, static_cast<std::uint8_t>(3));
      for (const std::int32_t vertex : triangle) AppendBinary(out, vertex);
    }
  }
  return {std::move(out), "application/x-ply", GridHeaders(mesh, layer, revision)};
}

}  // namespace sceam::server
