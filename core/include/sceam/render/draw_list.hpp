#pragma once

// What the offscreen renderer draws, as plain data: the views (mesh_view, map_view) build
// it from maps, the renderer rasterises it. Keeping the scene description apart from the
// GL code lets the views be tested without a GL context and keeps GL in one file.
//
// Scene coordinates are 3D (metres in the map frame, z up); `clip_from_scene` takes them
// to OpenGL clip space. Items are drawn in order; an item without depth test is painted
// over whatever is there (markers, outlines on top of a surface).

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sceam/io/grey_image.hpp"
#include "sceam/render/rgb_image.hpp"

namespace sceam {

using ScenePoint = Eigen::Vector3f;

// Triangles with a colour per vertex, interpolated across each face (lighting is baked
// into the colours by the view that builds them).
struct TriangleBatch {
  std::vector<ScenePoint> positions;
  std::vector<Rgb> colours;            // one per position
  std::vector<std::uint32_t> indices;  // three per triangle
};

enum class LineMode { kStrip, kLoop, kSegments };

struct LineBatch {
  std::vector<ScenePoint> points;
  LineMode mode = LineMode::kStrip;
  Rgb colour;
  float width_px = 1.0f;
};

// Axis-aligned squares of size_px a side, centred on each point, facing the viewer.
struct MarkerBatch {
  std::vector<ScenePoint> points;
  Rgb colour;
  float size_px = 5.0f;
};

// A grey picture laid flat at height z over [min, max] of the scene's xy plane; row 0 of
// the image at max.y (the image's top is the map's north). Sampled nearest-neighbour.
struct GreyQuad {
  GreyImage image;
  Eigen::Vector2f min{0.0f, 0.0f};
  Eigen::Vector2f max{0.0f, 0.0f};
  float z = 0.0f;
};

using DrawPrimitive = std::variant<TriangleBatch, LineBatch, MarkerBatch, GreyQuad>;

struct DrawItem {
  DrawPrimitive primitive;
  bool depth_test = true;
};

// Text painted after rasterising, in pixels: `anchor` is the label's centre, column and
// row from the top-left of the image.
struct TextLabel {
  Eigen::Vector2f anchor{0.0f, 0.0f};
  std::string text;
  Rgb colour;
  int scale = 2;  // each font pixel becomes scale x scale image pixels
};

struct DrawList {
  int width_px = 0;
  int height_px = 0;
  Rgb background;
  Eigen::Matrix4f clip_from_scene = Eigen::Matrix4f::Identity();
  std::vector<DrawItem> items;
  std::vector<TextLabel> labels;
};

// An OpenGL orthographic projection (glOrtho's matrix).
Eigen::Matrix4f Orthographic(float left, float right, float bottom, float top, float near_z,
                             float far_z);

// Where a scene point lands, in pixels from the image's top-left corner.
Eigen::Vector2f ToPixel(const DrawList& list, const ScenePoint& point);

}  // namespace sceam
