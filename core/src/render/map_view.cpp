#include "sceam/render/map_view.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

namespace sceam {
namespace {

constexpr float kGoalRadiusPx = 10.0f;
constexpr int kDiscSegments = 24;
// GL textures are safe up to this side on every Mesa driver; larger grids are subsampled.
constexpr int kMaxTextureSide = 4096;

InputError SizeError(const char* field, int value) {
  return {field, "must be between " + std::to_string(kMinRenderSide) + " and " +
                     std::to_string(kMaxRenderSide) + " pixels, got " + std::to_string(value)};
}

void Include(BoundingBox& box, bool& empty, const Point2& point) {
  if (!point.allFinite()) return;
  if (empty) {
    box = {point, point};
    empty = false;
    return;
  }
  box.min = box.min.cwiseMin(point);
  box.max = box.max.cwiseMax(point);
}

BoundingBox ContentBounds(const MapScene& scene) {
  BoundingBox box;
  bool empty = true;
  if (scene.grid && scene.grid->width > 0 && scene.grid->height > 0) {
    const BoundingBox extent = scene.grid->Extent();
    Include(box, empty, extent.min);
    Include(box, empty, extent.max);
  }
  ForEachEdge(scene.outline, [&](const Point2& a, const Point2&) { Include(box, empty, a); });
  for (const auto* points :
       {&scene.trajectory, &scene.trajectory_nodes, &scene.viewpoints, &scene.goals}) {
    for (const Point2& point : *points) Include(box, empty, point);
  }
  if (scene.robot) Include(box, empty, scene.robot->Translation());
  if (empty) box = {{-1.0, -1.0}, {1.0, 1.0}};
  // A single point or a straight corridor still gets a readable scale.
  const Point2 centre = 0.5 * (box.min + box.max);
  const Point2 half = (0.5 * (box.max - box.min)).cwiseMax(Point2(0.5, 0.5));
  return {centre - half, centre + half};
}

// The grid as an image, north up; nav_msgs values to map_server's greys.
GreyImage GridImage(const PlanningGrid& grid) {
  const int step =
      std::max(1, (std::max(grid.width, grid.height) + kMaxTextureSide - 1) / kMaxTextureSide);
  GreyImage image;
  image.width = (grid.width + step - 1) / step;
  image.height = (grid.height + step - 1) / step;
  image.pixels.resize(static_cast<std::size_t>(image.width) * image.height);
  for (int row = 0; row < image.height; ++row) {
    const int grid_y = grid.height - 1 - row * step;
    for (int col = 0; col < image.width; ++col) {
      const std::int8_t value = grid.values[grid.Index({col * step, std::max(grid_y, 0)})];
      image.pixels[static_cast<std::size_t>(row) * image.width + col] =
          value < 0
              ? Palette::kUnknownGrey
              : static_cast<std::uint8_t>(255 - std::lround(std::min<int>(value, 100) * 2.55));
    }
  }
  return image;
}

void AddDisc(TriangleBatch& batch, const ScenePoint& centre, float radius, Rgb colour) {
  const auto first = static_cast<std::uint32_t>(batch.positions.size());
  batch.positions.push_back(centre);
  batch.colours.push_back(colour);
  for (int i = 0; i < kDiscSegments; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / kDiscSegments;
    batch.positions.push_back(centre + ScenePoint(radius * static_cast<float>(std::cos(angle)),
                                                  radius * static_cast<float>(std::sin(angle)),
                                                  0.0f));
    batch.colours.push_back(colour);
    batch.indices.insert(batch.indices.end(),
                         {first, first + 1 + static_cast<std::uint32_t>(i),
                          first + 1 + static_cast<std::uint32_t>((i + 1) % kDiscSegments)});
  }
}

void AddTriangle(TriangleBatch& batch, const ScenePoint& a, const ScenePoint& b,
                 const ScenePoint& c, Rgb colour) {
  const auto first = static_cast<std::uint32_t>(batch.positions.size());
  for (const ScenePoint& point : {a, b, c}) {
    batch.positions.push_back(point);
    batch.colours.push_back(colour);
  }
  batch.indices.insert(batch.indices.end(), {first, first + 1, first + 2});
}

// 1, 2 or 5 times a power of ten, the longest not above `at_most_m`.
double NiceLength(double at_most_m) {
  const double power = std::pow(10.0, std::floor(std::log10(at_most_m)));
  for (const double factor : {5.0, 2.0, 1.0}) {
    if (factor * power <= at_most_m) return factor * power;
  }
  return power;
}

std::string MetresLabel(double length_m) {
  std::ostringstream out;
  if (length_m >= 1000.0) {
    out << length_m / 1000.0 << " km";
  } else {
    out << length_m << " m";
  }
  return out.str();
}

}  // namespace

Result<MapViewOptions> Validated(const MapViewOptions& options) {
  if (options.width_px < kMinRenderSide || options.width_px > kMaxRenderSide) {
    return SizeError("width_px", options.width_px);
  }
  if (options.height_px < kMinRenderSide || options.height_px > kMaxRenderSide) {
    return SizeError("height_px", options.height_px);
  }
  if (options.margin_px < 0 ||
      4 * options.margin_px >= std::min(options.width_px, options.height_px)) {
    return InputError{"margin_px", "must be at least 0 and below a quarter of the smaller side"};
  }
  return options;
}

Result<DrawList> DrawMapView(const MapScene& scene, const MapViewOptions& options) {
  if (Result<MapViewOptions> valid = Validated(options); !valid) return valid.error();
  const BoundingBox box = ContentBounds(scene);
  const Point2 centre = 0.5 * (box.min + box.max);
  const float width = static_cast<float>(options.width_px);
  const float height = static_cast<float>(options.height_px);
  const float margin = static_cast<float>(options.margin_px);
  // Pixels per metre; scene units are metres from the content's centre.
  const float scale = std::min((width - 2 * margin) / static_cast<float>(box.Width()),
                               (height - 2 * margin) / static_cast<float>(box.Height()));
  const float px = 1.0f / scale;  // one pixel in metres
  auto local = [&](const Point2& point) {
    const Eigen::Vector2f xy = (point - centre).cast<float>();
    return ScenePoint(xy.x(), xy.y(), 0.0f);
  };
  auto from_pixel = [&](float column, float row) {
    return ScenePoint((column - width / 2) * px, (height / 2 - row) * px, 0.0f);
  };

  DrawList list;
  list.width_px = options.width_px;
  list.height_px = options.height_px;
  list.background = Palette::kBackground;
  list.clip_from_scene =
      Orthographic(-width / 2 * px, width / 2 * px, -height / 2 * px, height / 2 * px, -1, 1);
  auto add = [&](DrawPrimitive primitive) { list.items.push_back({std::move(primitive), false}); };

  if (scene.grid && scene.grid->width > 0 && scene.grid->height > 0) {
    const BoundingBox extent = scene.grid->Extent();
    const ScenePoint low = local(extent.min), high = local(extent.max);
    add(GreyQuad{GridImage(*scene.grid), low.head<2>(), high.head<2>(), 0.0f});
  }
  auto ring_batch = [&](const Ring& ring) {
    LineBatch batch{
        .points = {}, .mode = LineMode::kLoop, .colour = Palette::kOutline, .width_px = 2.0f};
    for (const Point2& vertex : ring) batch.points.push_back(local(vertex));
    add(std::move(batch));
  };
  for (const Polygon& polygon : scene.outline) {
    ring_batch(polygon.outer);
    for (const Ring& hole : polygon.holes) ring_batch(hole);
  }

  // Nodes first and wider than the path, so that both stay visible where they overlap.
  MarkerBatch nodes{.points = {}, .colour = Palette::kTrajectoryNode, .size_px = 5.0f};
  for (const Point2& point : scene.trajectory_nodes) nodes.points.push_back(local(point));
  add(std::move(nodes));
  LineBatch path{
      .points = {}, .mode = LineMode::kStrip, .colour = Palette::kTrajectory, .width_px = 3.0f};
  for (const Point2& point : scene.trajectory) path.points.push_back(local(point));
  add(std::move(path));

  MarkerBatch border{.points = {}, .colour = Palette::kMarkerBorder, .size_px = 11.0f};
  MarkerBatch fill{.points = {}, .colour = Palette::kViewpoint, .size_px = 7.0f};
  for (const Point2& point : scene.viewpoints) {
    border.points.push_back(local(point));
    fill.points.push_back(local(point));
  }
  add(std::move(border));
  add(std::move(fill));

  // Arrows from the robot through the goals, each ending at its goal's disc.
  LineBatch shafts{
      .points = {}, .mode = LineMode::kSegments, .colour = Palette::kGoal, .width_px = 2.0f};
  TriangleBatch heads;
  TriangleBatch discs;
  std::optional<ScenePoint> from;
  bool from_goal = false;
  if (scene.robot) from = local(scene.robot->Translation());
  for (const Point2& goal : scene.goals) {
    const ScenePoint to = local(goal);
    if (from && (to - *from).norm() > 2.5f * kGoalRadiusPx * px) {
      const ScenePoint direction = (to - *from).normalized();
      const ScenePoint side(-direction.y(), direction.x(), 0.0f);
      const ScenePoint tip = to - direction * (kGoalRadiusPx + 1.0f) * px;
      const ScenePoint base = tip - direction * 9.0f * px;
      shafts.points.push_back(*from + direction * (from_goal ? kGoalRadiusPx * px : 0.0f));
      shafts.points.push_back(base);
      AddTriangle(heads, tip, base + side * 5.0f * px, base - side * 5.0f * px, Palette::kGoal);
    }
    AddDisc(discs, to, kGoalRadiusPx * px, Palette::kGoal);
    from = to;
    from_goal = true;
  }
  add(std::move(shafts));
  add(std::move(heads));
  add(std::move(discs));

  if (scene.robot) {
    const ScenePoint at = local(scene.robot->Translation());
    const ScenePoint ahead(static_cast<float>(std::cos(scene.robot->theta)),
                           static_cast<float>(std::sin(scene.robot->theta)), 0.0f);
    const ScenePoint side(-ahead.y(), ahead.x(), 0.0f);
    TriangleBatch robot;
    AddTriangle(robot, at + ahead * 14.0f * px, at - ahead * 8.0f * px + side * 8.0f * px,
                at - ahead * 8.0f * px - side * 8.0f * px, Palette::kRobot);
    add(std::move(robot));
  }

  // The scale bar: lower-left, at most a fifth of the picture wide.
  const double bar_m = NiceLength(0.2 * width * px);
  const float bar_px = static_cast<float>(bar_m) * scale;
  const float bar_left = std::max(margin, 8.0f);
  const float bar_row = height - std::max(margin * 0.5f, 8.0f);
  TriangleBatch bar;
  const ScenePoint a = from_pixel(bar_left, bar_row - 2),
                   b = from_pixel(bar_left + bar_px, bar_row - 2);
  const ScenePoint c = from_pixel(bar_left + bar_px, bar_row + 2),
                   d = from_pixel(bar_left, bar_row + 2);
  AddTriangle(bar, a, b, c, Palette::kInk);
  AddTriangle(bar, a, c, d, Palette::kInk);
  add(std::move(bar));

  for (std::size_t index = 0; index < scene.goals.size(); ++index) {
    const std::string number = std::to_string(index + 1);
    list.labels.push_back({ToPixel(list, local(scene.goals[index])), number, Palette::kMarkerBorder,
                           number.size() == 1 ? 2 : 1});
  }
  list.labels.push_back(
      {{bar_left + bar_px / 2, bar_row - 12.0f}, MetresLabel(bar_m), Palette::kInk, 2});
  return list;
}

Result<RgbImage> RenderMapView(OffscreenRenderer& renderer, const MapScene& scene,
                               const MapViewOptions& options) {
  Result<DrawList> list = DrawMapView(scene, options);
  if (!list) return list.error();
  return renderer.Render(*list);
}

}  // namespace sceam
