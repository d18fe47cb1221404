#include "sceam/render/mesh_view.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "sceam/render/colormap.hpp"
#include "sceam/render/palette.hpp"

namespace sceam {
namespace {

constexpr double kAmbient = 0.35;
constexpr float kFitMargin = 0.06f;  // of the picture, around the fitted mesh

InputError SizeError(const char* field, int value) {
  return {field, "must be between " + std::to_string(kMinRenderSide) + " and " +
                     std::to_string(kMaxRenderSide) + " pixels, got " + std::to_string(value)};
}

// Heights of the grid's points in [0, 1]: the mean normalised over the inside cells
// (outside ones clamped, since they only tilt the normals at the edge).
struct Relief {
  Eigen::ArrayXXf height;  // (row, col)
  bool any_inside = false;
};

Relief NormalisedRelief(const Mesh& mesh) {
  Relief relief;
  const int rows = mesh.grid.height;
  const int cols = mesh.grid.width;
  relief.height = Eigen::ArrayXXf::Zero(rows, cols);
  float low = std::numeric_limits<float>::infinity();
  float high = -low;
  for (int row = 0; row < rows; ++row) {
    for (int col = 0; col < cols; ++col) {
      if (!mesh.inside(row, col) || !std::isfinite(mesh.mean(row, col))) continue;
      low = std::min(low, mesh.mean(row, col));
      high = std::max(high, mesh.mean(row, col));
      relief.any_inside = true;
    }
  }
  if (!relief.any_inside) return relief;
  const float span = high - low;
  for (int row = 0; row < rows; ++row) {
    for (int col = 0; col < cols; ++col) {
      const float value = mesh.mean(row, col);
      relief.height(row, col) =
          span > 0.0f && std::isfinite(value) ? std::clamp((value - low) / span, 0.0f, 1.0f) : 0.5f;
    }
  }
  return relief;
}

struct Camera {
  Eigen::Vector3f right, up, toward;  // toward: from the scene's centre to the camera
};

Camera OrbitCamera(double azimuth_deg, double elevation_deg) {
  const double azimuth = azimuth_deg * std::numbers::pi / 180.0;
  const double elevation = elevation_deg * std::numbers::pi / 180.0;
  Camera camera;
  camera.toward = Eigen::Vector3d(std::cos(elevation) * std::cos(azimuth),
                                  std::cos(elevation) * std::sin(azimuth), std::sin(elevation))
                      .cast<float>();
  // Well defined at elevation 90 too, where "up" on screen becomes the azimuth's direction.
  camera.right = Eigen::Vector3d(-std::sin(azimuth), std::cos(azimuth), 0.0).cast<float>();
  camera.up = camera.right.cross(-camera.toward);
  return camera;
}

}  // namespace

Result<MeshViewOptions> Validated(const MeshViewOptions& options) {
  if (options.width_px < kMinRenderSide || options.width_px > kMaxRenderSide) {
    return SizeError("width_px", options.width_px);
  }
  if (options.height_px < kMinRenderSide || options.height_px > kMaxRenderSide) {
    return SizeError("height_px", options.height_px);
  }
  if (!std::isfinite(options.azimuth_deg) || std::abs(options.azimuth_deg) > 360.0) {
    return InputError{"azimuth_deg", "must be between -360 and 360 degrees"};
  }
  if (!(options.elevation_deg >= 0.0 && options.elevation_deg <= 90.0)) {
    return InputError{"elevation_deg", "must be between 0 and 90 degrees"};
  }
  if (!(options.relief >= 0.0 && options.relief <= 10.0)) {
    return InputError{"relief", "must be between 0 and 10"};
  }
  return options;
}

Result<DrawList> DrawMeshView(const Mesh& mesh, const MultiPolygon& outline,
                              std::span<const Point2> viewpoints, const MeshViewOptions& options) {
  if (Result<MeshViewOptions> valid = Validated(options); !valid) return valid.error();
  const MeshGrid& grid = mesh.grid;
  const Point2 centre = 0.5 * (grid.box.min + grid.box.max);
  const double longest = std::max({grid.box.Width(), grid.box.Height(), 1e-3});
  const float top = static_cast<float>(options.relief * longest);
  const Relief relief = NormalisedRelief(mesh);
  const Camera camera = OrbitCamera(options.azimuth_deg, options.elevation_deg);
  auto local = [&](const Point2& point) { return Eigen::Vector2f((point - centre).cast<float>()); };

  DrawList list;
  list.width_px = options.width_px;
  list.height_px = options.height_px;
  list.background = Palette::kBackground;

  // The orthographic volume around the scene's box, as the camera sees it.
  BoundingBox box = grid.box;
  if (!outline.empty()) {
    const BoundingBox outline_box = Bounds(outline);
    box.min = box.min.cwiseMin(outline_box.min);
    box.max = box.max.cwiseMax(outline_box.max);
  }
  Eigen::Vector3f view_min = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity());
  Eigen::Vector3f view_max = -view_min;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector2f xy =
        local({corner & 1 ? box.max.x() : box.min.x(), corner & 2 ? box.max.y() : box.min.y()});
    const ScenePoint point(xy.x(), xy.y(), corner & 4 ? top : 0.0f);
    const Eigen::Vector3f view(camera.right.dot(point), camera.up.dot(point),
                               camera.toward.dot(point));
    view_min = view_min.cwiseMin(view);
    view_max = view_max.cwiseMax(view);
  }
  Eigen::Vector2f half = 0.5f * (view_max - view_min).head<2>();
  const Eigen::Vector2f middle = 0.5f * (view_max + view_min).head<2>();
  half = half.cwiseMax(1e-3f) * (1.0f + 2.0f * kFitMargin);
  const float aspect = static_cast<float>(options.width_px) / static_cast<float>(options.height_px);
  if (half.x() / half.y() < aspect) {
    half.x() = half.y() * aspect;
  } else {
    half.y() = half.x() / aspect;
  }
  Eigen::Matrix4f view_from_scene = Eigen::Matrix4f::Identity();
  view_from_scene.block<1, 3>(0, 0) = camera.right.transpose();
  view_from_scene.block<1, 3>(1, 0) = camera.up.transpose();
  view_from_scene.block<1, 3>(2, 0) = camera.toward.transpose();
  // Eye coordinates look down -z: the camera sits beyond the box's nearest point.
  const float depth_pad = 1.0f + 0.01f * (view_max.z() - view_min.z());
  list.clip_from_scene =
      Orthographic(middle.x() - half.x(), middle.x() + half.x(), middle.y() - half.y(),
                   middle.y() + half.y(), -view_max.z() - depth_pad, -view_min.z() + depth_pad) *
      view_from_scene;

  // The surface, lit in the scene's frame by a light above and behind the camera.
  if (relief.any_inside && grid.width >= 2 && grid.height >= 2) {
    const Eigen::Vector3f light =
        (camera.toward + 0.5f * camera.up - 0.3f * camera.right).normalized();
    const float dx = static_cast<float>(grid.CellWidth());
    const float dy = static_cast<float>(grid.CellHeight());
    TriangleBatch surface;
    surface.positions.reserve(static_cast<std::size_t>(grid.width) * grid.height);
    surface.colours.reserve(surface.positions.capacity());
    for (int row = 0; row < grid.height; ++row) {
      for (int col = 0; col < grid.width; ++col) {
        const Eigen::Vector2f xy = local(grid.CellCenter(col, row));
        const float t = relief.height(row, col);
        surface.positions.emplace_back(xy.x(), xy.y(), t * top);
        const int left = std::max(col - 1, 0), right = std::min(col + 1, grid.width - 1);
        const int below = std::max(row - 1, 0), above = std::min(row + 1, grid.height - 1);
        const float slope_x = (relief.height(row, right) - relief.height(row, left)) * top /
                              (static_cast<float>(right - left) * dx);
        const float slope_y = (relief.height(above, col) - relief.height(below, col)) * top /
                              (static_cast<float>(above - below) * dy);
        const Eigen::Vector3f normal = Eigen::Vector3f(-slope_x, -slope_y, 1.0f).normalized();
        const double lambert = std::max(0.0f, normal.dot(light));
        surface.colours.push_back(Shade(Viridis(t), kAmbient + (1.0 - kAmbient) * lambert));
      }
    }
    auto index = [&](int row, int col) {
      return static_cast<std::uint32_t>(row * grid.width + col);
    };
    for (int row = 0; row + 1 < grid.height; ++row) {
      for (int col = 0; col + 1 < grid.width; ++col) {
        if (!mesh.inside(row, col) || !mesh.inside(row, col + 1) || !mesh.inside(row + 1, col) ||
            !mesh.inside(row + 1, col + 1)) {
          continue;
        }
        surface.indices.insert(surface.indices.end(),
                               {index(row, col), index(row, col + 1), index(row + 1, col + 1),
                                index(row, col), index(row + 1, col + 1), index(row + 1, col)});
      }
    }
    list.items.push_back({std::move(surface), true});
  }

  auto ring_batch = [&](const Ring& ring) {
    LineBatch batch{
        .points = {}, .mode = LineMode::kLoop, .colour = Palette::kOutline, .width_px = 2.0f};
    for (const Point2& vertex : ring) {
      const Eigen::Vector2f xy = local(vertex);
      batch.points.emplace_back(xy.x(), xy.y(), 0.0f);
    }
    list.items.push_back({std::move(batch), false});
  };
  for (const Polygon& polygon : outline) {
    ring_batch(polygon.outer);
    for (const Ring& hole : polygon.holes) ring_batch(hole);
  }

  // Markers sit on the surface (bilinear height) and are drawn over it.
  MarkerBatch border{.points = {}, .colour = Palette::kMarkerBorder, .size_px = 11.0f};
  MarkerBatch fill{.points = {}, .colour = Palette::kViewpoint, .size_px = 7.0f};
  for (const Point2& viewpoint : viewpoints) {
    float z = 0.0f;
    if (relief.any_inside && grid.CellWidth() > 0.0 && grid.CellHeight() > 0.0) {
      const double u =
          std::clamp((viewpoint.x() - grid.box.min.x()) / grid.CellWidth(), 0.0, grid.width - 1.0);
      const double v = std::clamp((viewpoint.y() - grid.box.min.y()) / grid.CellHeight(), 0.0,
                                  grid.height - 1.0);
      const int col = std::min(static_cast<int>(u), grid.width - 2);
      const int row = std::min(static_cast<int>(v), grid.height - 2);
      const float fu = static_cast<float>(u - col), fv = static_cast<float>(v - row);
      const float h = (1 - fu) * (1 - fv) * relief.height(row, col) +
                      fu * (1 - fv) * relief.height(row, col + 1) +
                      (1 - fu) * fv * relief.height(row + 1, col) +
                      fu * fv * relief.height(row + 1, col + 1);
      z = h * top;
    }
    const Eigen::Vector2f xy = local(viewpoint);
    border.points.emplace_back(xy.x(), xy.y(), z);
    fill.points.emplace_back(xy.x(), xy.y(), z);
  }
  list.items.push_back({std::move(border), false});
  list.items.push_back({std::move(fill), false});
  return list;
}

Result<RgbImage> RenderMeshView(OffscreenRenderer& renderer, const Mesh& mesh,
                                const MultiPolygon& outline, std::span<const Point2> viewpoints,
                                const MeshViewOptions& options) {
  Result<DrawList> list = DrawMeshView(mesh, outline, viewpoints, options);
  if (!list) return list.error();
  return renderer.Render(*list);
}

}  // namespace sceam
