#include "sceam/render/draw_list.hpp"

namespace sceam {

Eigen::Matrix4f Orthographic(float left, float right, float bottom, float top, float near_z,
                             float far_z) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m(0, 0) = 2.0f / (right - left);
  m(1, 1) = 2.0f / (top - bottom);
  m(2, 2) = -2.0f / (far_z - near_z);
  m(0, 3) = -(right + left) / (right - left);
  m(1, 3) = -(top + bottom) / (top - bottom);
  m(2, 3) = -(far_z + near_z) / (far_z - near_z);
  return m;
}

Eigen::Vector2f ToPixel(const DrawList& list, const ScenePoint& point) {
  const Eigen::Vector4f clip = list.clip_from_scene * point.homogeneous();
  const float x_ndc = clip.x() / clip.w();
  const float y_ndc = clip.y() / clip.w();
  return {(x_ndc + 1.0f) * 0.5f * static_cast<float>(list.width_px),
          (1.0f - y_ndc) * 0.5f * static_cast<float>(list.height_px)};
}

}  // namespace sceam
