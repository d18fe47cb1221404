#pragma once

// Floor plans given as occupancy images (ROS map_server PGM/PNG + YAML) turned into the
// polygon map: the free space the robot stands in, with the obstacles inside it as holes.

#include <cstddef>
#include <cstdint>
#include <span>

#include "sceam/common/result.hpp"
#include "sceam/geometry/polygon.hpp"
#include "sceam/io/grey_image.hpp"
#include "sceam/io/map_yaml.hpp"
#include "sceam/polygon/polygon_validation.hpp"

namespace sceam {

// Classifies pixels as map_server does (p = (255 - v) / 255, or v / 255 with negate; free
// when p < free_thresh; in raw mode free when v == 0), picks the 4-connected free region
// holding the map-frame point (0, 0) if that pixel is free, else the largest one (first in
// row order on a tie), and traces its boundary along pixel edges. Lattice corner (i, j),
// j counted from the top, lies at origin + R(yaw) * (i * res, (height - j) * res).
// Collinear edges are merged; the rings are made valid with Normalize (diagonal pinch
// points split), but not simplified or buffered. Errors: no free pixel, or more than
// kMaxPlanVertices vertices, the bound ValidatePolygons applies, checked here before the
// costly Normalize (field "image"); a bad resolution or origin (fields "resolution", "origin").
Result<MultiPolygon> TraceFreeSpace(const GreyImage& image, const MapMetadata& map);

// DecodeGreyImage, then TraceFreeSpace.
Result<MultiPolygon> ParseRasterFloorPlan(std::span<const std::uint8_t> image_bytes,
                                          const MapMetadata& map);

}  // namespace sceam
