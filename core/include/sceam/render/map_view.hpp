#pragma once

#include <optional>
#include <vector>

#include "sceam/common/result.hpp"
#include "sceam/geometry/polygon.hpp"
#include "sceam/geometry/pose2.hpp"
#include "sceam/grid/planning_grid.hpp"
#include "sceam/render/draw_list.hpp"
#include "sceam/render/offscreen_renderer.hpp"
#include "sceam/render/palette.hpp"

namespace sceam {

struct MapViewOptions {
  int width_px = 800;
  int height_px = 800;
  int margin_px = 24;  // kept free around everything drawn
};

// Fields named as in MapViewOptions.
Result<MapViewOptions> Validated(const MapViewOptions& options);

// Everything a top-down map shows; any part may be empty.
struct MapScene {
  std::optional<PlanningGrid> grid;  // nav_msgs values: grey, black occupied, white free
  MultiPolygon outline;
  std::vector<Point2> trajectory;  // the driven path, pose by pose
  std::vector<Point2> trajectory_nodes;
  std::vector<Point2> viewpoints;
  std::vector<Point2> goals;  // in visiting order, numbered from 1 with arrows between
  std::optional<Pose2> robot;
};

// The scene seen from above, north up, at one scale that fits everything into the image
// (less the margin), centred; and a scale bar in metres in the lower-left corner.
Result<DrawList> DrawMapView(const MapScene& scene, const MapViewOptions& options);

Result<RgbImage> RenderMapView(OffscreenRenderer& renderer, const MapScene& scene,
                               const MapViewOptions& options);

}  // namespace sceam
