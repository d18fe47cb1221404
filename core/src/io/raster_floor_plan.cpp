#include "sceam/io/raster_floor_plan.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "sceam/polygon/polygon_ops.hpp"

namespace sceam {
namespace {

// Per-pixel states of the region search; pixel indices are row * width + column.
enum PixelState : std::uint8_t { kBlocked, kFree, kSurveyed, kRegion };

// A lookup table keeps the per-pixel classification to one load.
std::array<bool, 256> FreeValues(const MapMetadata& map) {
  std::array<bool, 256> free{};
  for (int value = 0; value < 256; ++value) {
    if (map.mode == MapMetadata::Mode::kRaw) {
      free[value] = value == 0;
    } else {
      const double occupancy = map.negate ? value / 255.0 : (255.0 - value) / 255.0;
      free[value] = occupancy < map.free_thresh;
    }
  }
  return free;
}

// Turns the 4-connected component of `seed` from state `from` to `to`; returns its size.
std::size_t Flood(std::vector<std::uint8_t>& states, int width, std::uint32_t seed,
                  std::uint8_t from, std::uint8_t to, std::vector<std::uint32_t>& stack) {
  const std::uint32_t count = static_cast<std::uint32_t>(states.size());
  const std::uint32_t row = static_cast<std::uint32_t>(width);
  std::size_t size = 0;
  states[seed] = to;
  stack.assign(1, seed);
  while (!stack.empty()) {
    const std::uint32_t pixel = stack.back();
    stack.pop_back();
    ++size;
    auto visit = [&](std::uint32_t neighbour) {
      if (states[neighbour] != from) return;
      states[neighbour] = to;
      stack.push_back(neighbour);
    };
    const std::uint32_t column = pixel % row;
    if (column > 0) visit(pixel - 1);
    if (column + 1 < row) visit(pixel + 1);
    if (pixel >= row) visit(pixel - row);
    if (pixel + row < count) visit(pixel + row);
  }
  return size;
}

// The pixel holding the map-frame point (0, 0), if it lies on the image.
std::optional<std::uint32_t> PixelAtMapZero(const GreyImage& image, const MapMetadata& map) {
  const Point2 local = Eigen::Rotation2Dd(-map.origin_yaw_rad) *
                       Point2(-map.origin_x_m, -map.origin_y_m) / map.resolution_m;
  if (!local.allFinite()) return std::nullopt;
  const double column = std::floor(local.x());
  const double row_from_bottom = std::floor(local.y());
  if (column < 0 || column >= image.width || row_from_bottom < 0 ||
      row_from_bottom >= image.height) {
    return std::nullopt;
  }
  return static_cast<std::uint32_t>((image.height - 1 - static_cast<int>(row_from_bottom)) *
                                        image.width +
                                    static_cast<int>(column));
}

// Marks the region (state kRegion) and returns false when no pixel is free.
bool SelectRegion(const GreyImage& image, const MapMetadata& map,
                  std::vector<std::uint8_t>& states) {
  const std::array<bool, 256> free_values = FreeValues(map);
  states.resize(image.pixels.size());
  for (std::size_t i = 0; i < states.size(); ++i) {
    states[i] = free_values[image.pixels[i]] ? kFree : kBlocked;
  }
  std::vector<std::uint32_t> stack;
  const std::optional<std::uint32_t> zero = PixelAtMapZero(image, map);
  if (zero && states[*zero] == kFree) {
    Flood(states, image.width, *zero, kFree, kRegion, stack);
    return true;
  }
  std::optional<std::uint32_t> largest_seed;
  std::size_t largest_size = 0;
  for (std::uint32_t i = 0; i < states.size(); ++i) {
    if (states[i] != kFree) continue;
    const std::size_t size = Flood(states, image.width, i, kFree, kSurveyed, stack);
    if (size > largest_size) {
      largest_size = size;
      largest_seed = i;
    }
  }
  if (!largest_seed) return false;
  Flood(states, image.width, *largest_seed, kSurveyed, kRegion, stack);
  return true;
}

// Boundary edges run along pixel sides with the region on their left (so the outer ring
// is counter-clockwise in the map frame, y up). Directions in that order of left turns:
enum Direction : int { kEast, kNorth, kWest, kSouth };

// Rings of the region's boundary as lattice corner indices (j * (width + 1) + i), only
// where the direction changes. Each corner keeps its outgoing edges as bits 0..3 and the
// edges already walked as bits 4..7, so chaining costs O(corners).
//
// Where two region pixels touch only diagonally a corner has two outgoing edges; turning
// left there keeps the two pixels apart, which treats the region as 4-connected (as it was
// selected) and its complement as 8-connected. Then each boundary curve is one ring: one
// counter-clockwise outer ring, one clockwise ring per island, either possibly touching
// itself at such corners (Normalize splits those).
std::vector<std::vector<std::uint32_t>> TraceBoundary(const std::vector<std::uint8_t>& states,
                                                      int width, int height) {
  const std::uint32_t stride = static_cast<std::uint32_t>(width) + 1;
  std::vector<std::uint8_t> edges(static_cast<std::size_t>(stride) * (height + 1), 0);
  auto in_region = [&](int column, int row) {
    return column >= 0 && row >= 0 && column < width && row < height &&
           states[static_cast<std::size_t>(row) * width + column] == kRegion;
  };
  auto corner = [&](int i, int j) { return static_cast<std::uint32_t>(j) * stride + i; };
  for (int row = 0; row < height; ++row) {
    for (int column = 0; column < width; ++column) {
      if (!in_region(column, row)) continue;
      if (!in_region(column, row + 1)) edges[corner(column, row + 1)] |= 1 << kEast;
      if (!in_region(column + 1, row)) edges[corner(column + 1, row + 1)] |= 1 << kNorth;
      if (!in_region(column, row - 1)) edges[corner(column + 1, row)] |= 1 << kWest;
      if (!in_region(column - 1, row)) edges[corner(column, row)] |= 1 << kSouth;
    }
  }
  const std::array<std::int64_t, 4> step = {1, -static_cast<std::int64_t>(stride), -1, stride};
  auto next_direction = [&](std::uint8_t outgoing, int arriving) {
    for (int turn : {1, 0, 3}) {  // left, straight on, right
      const int direction = (arriving + turn) & 3;
      if (outgoing & (1 << direction)) return direction;
    }
    return arriving;  // unreachable: every edge has a successor
  };
  std::vector<std::vector<std::uint32_t>> rings;
  for (std::uint32_t start = 0; start < edges.size(); ++start) {
    while (const int unwalked = edges[start] & 0x0F & ~(edges[start] >> 4)) {
      int direction = std::countr_zero(static_cast<unsigned>(unwalked));
      edges[start] |= 1 << (direction + 4);
      std::vector<std::uint32_t>& ring = rings.emplace_back();
      std::uint32_t at = start;
      while (true) {
        at = static_cast<std::uint32_t>(at + step[direction]);
        const int next = next_direction(edges[at] & 0x0F, direction);
        if (next != direction) ring.push_back(at);
        if (edges[at] & (1 << (next + 4))) break;  // back at the first edge
        edges[at] |= 1 << (next + 4);
        direction = next;
      }
    }
  }
  return rings;
}

// A corner of the (width + 1) x (height + 1) pixel-edge lattice in lattice units, y up:
// rows run down the image and y up the map.
struct LatticeCorner {
  std::int64_t x = 0;
  std::int64_t y = 0;
};

LatticeCorner ToLattice(std::uint32_t corner, int width, int height) {
  const std::uint32_t stride = static_cast<std::uint32_t>(width) + 1;
  return {corner % stride, height - static_cast<std::int64_t>(corner / stride)};
}

Point2 CornerPosition(const LatticeCorner& corner, const MapMetadata& map) {
  Point2 local(static_cast<double>(corner.x) * map.resolution_m,
               static_cast<double>(corner.y) * map.resolution_m);
  // Exact coordinates for the usual yaw of 0: no rotation round-off.
  if (map.origin_yaw_rad != 0.0) local = Eigen::Rotation2Dd(map.origin_yaw_rad) * local;
  return Point2(map.origin_x_m, map.origin_y_m) + local;
}

InputError ImageError(std::string message) { return InputError{"image", std::move(message)}; }

}  // namespace

Result<MultiPolygon> TraceFreeSpace(const GreyImage& image, const MapMetadata& map) {
  if (!std::isfinite(map.resolution_m) || map.resolution_m <= 0.0) {
    return InputError{"resolution", "must be a positive finite number of metres per cell"};
  }
  // Polygons are kept to 10 µm (polygon_ops): finer cells would merge into points.
  constexpr double kMinResolutionM = 1e-3;
  if (map.resolution_m < kMinResolutionM) {
    return InputError{"resolution", "must be at least 0.001 m per cell"};
  }
  if (!std::isfinite(map.origin_x_m) || !std::isfinite(map.origin_y_m) ||
      !std::isfinite(map.origin_yaw_rad)) {
    return InputError{"origin", "must be three finite numbers [x, y, yaw]"};
  }
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != static_cast<std::size_t>(image.width) * image.height) {
    return ImageError("image has no pixels or its pixel count does not match its size");
  }
  // Polygon clean-up overflows on coordinates near 1e300 (a resolution of 1e300 crashed it);
  // no building spans a thousand kilometres.
  constexpr double kMaxMapExtentM = 1e6;
  if (!(map.resolution_m * std::max(image.width, image.height) <= kMaxMapExtentM)) {
    return InputError{"resolution", "the map would span more than 1000 km"};
  }
  if (!(std::max(std::abs(map.origin_x_m), std::abs(map.origin_y_m)) <= kMaxMapExtentM)) {
    return InputError{"origin", "must lie within 1000 km of the map frame's origin"};
  }
  std::vector<std::uint8_t> states;
  if (!SelectRegion(image, map, states)) {
    return ImageError("no free pixel under the map's thresholds (free_thresh " +
                      std::to_string(map.free_thresh) + ", negate " + std::to_string(map.negate) +
                      ")");
  }
  const std::vector<std::vector<std::uint32_t>> corner_rings =
      TraceBoundary(states, image.width, image.height);
  std::size_t vertex_count = 0;
  for (const std::vector<std::uint32_t>& ring : corner_rings) vertex_count += ring.size();
  if (vertex_count > kMaxPlanVertices) {
    return ImageError("the free space traces to " + std::to_string(vertex_count) +
                      " vertices, more than the limit of " + std::to_string(kMaxPlanVertices) +
                      "; use a coarser or cleaner image");
  }
  // Rings are classified by orientation, so Normalize's OrientRings reverses none of them
  // and its non-zero union reproduces exactly the traced pixels. There is one outer ring
  // (see TraceBoundary); the islands go to it as holes.
  MultiPolygon traced;
  std::vector<Ring> holes;
  for (const std::vector<std::uint32_t>& corner_ring : corner_rings) {
    Ring ring;
    ring.reserve(corner_ring.size());
    // Twice the ring's area in pixel units, exact: in metres a ring of pixels far smaller
    // than its distance from the origin loses its sign to rounding (a fuzzed 0.5 nm
    // resolution made every ring a hole, and no outer ring was left).
    std::int64_t twice_area = 0;
    LatticeCorner previous = ToLattice(corner_ring.back(), image.width, image.height);
    for (std::uint32_t index : corner_ring) {
      const LatticeCorner corner = ToLattice(index, image.width, image.height);
      twice_area += previous.x * corner.y - corner.x * previous.y;
      previous = corner;
      ring.push_back(CornerPosition(corner, map));
    }
    if (twice_area > 0) {
      traced.push_back(Polygon{std::move(ring), {}});
    } else {
      holes.push_back(std::move(ring));
    }
  }
  if (traced.empty()) return ImageError("the free space traces to no outer boundary");
  traced.front().holes = std::move(holes);
  return Normalize(traced);
}

Result<MultiPolygon> ParseRasterFloorPlan(std::span<const std::uint8_t> image_bytes,
                                          const MapMetadata& map) {
  Result<GreyImage> image = DecodeGreyImage(image_bytes);
  if (!image) return image.error();
  return TraceFreeSpace(*image, map);
}

}  // namespace sceam
