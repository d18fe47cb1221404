#pragma once

#include <span>

#include "sceam/common/result.hpp"
#include "sceam/geometry/polygon.hpp"
#include "sceam/gp/mesh.hpp"
#include "sceam/render/draw_list.hpp"
#include "sceam/render/offscreen_renderer.hpp"

namespace sceam {

// The camera orbits the mesh's centre and looks at it with an orthographic projection
// that fits the whole mesh. At azimuth -90 and elevation 90 the picture is the map seen
// from above with north up, x to the right.
struct MeshViewOptions {
  int width_px = 800;
  int height_px = 600;
  double azimuth_deg = -60.0;   // where the camera stands, counter-clockwise from +x
  double elevation_deg = 35.0;  // above the horizon, 0..90
  double relief = 0.25;         // the highest cell's height over the lowest, per longest side
};

// Fields named as in MeshViewOptions ("width_px", "elevation_deg", ...).
Result<MeshViewOptions> Validated(const MeshViewOptions& options);

// A GP mesh as a lit height field: cells inside the polygon the GP was trained on, with
// height and viridis colour from the mean normalised over those cells, lit by a light
// above the camera's shoulder (Lambert, with ambient); the polygon's outline at the
// lowest height and a marker at each viewpoint, both drawn over the surface. A mesh with
// no inside cell draws the outline and markers alone.
Result<DrawList> DrawMeshView(const Mesh& mesh, const MultiPolygon& outline,
                              std::span<const Point2> viewpoints, const MeshViewOptions& options);

Result<RgbImage> RenderMeshView(OffscreenRenderer& renderer, const Mesh& mesh,
                                const MultiPolygon& outline, std::span<const Point2> viewpoints,
                                const MeshViewOptions& options);

}  // namespace sceam
