#pragma once

// Where the rooms of a world are, for scoring only ("rooms visited"): either boxes (a
// generator's rooms, HouseExpo's `room_category` boxes, which overlap, so a point belongs
// to the smallest box holding it) or a label raster (ipa's ground-truth segmentation
// images: every 4-connected white region is a room). Rooms smaller than min_area_m2 are
// left out, as the room-hit score of the viewpoint issue does: closets and wall stubs are
// not places a robot is asked to visit.

#include <cstdint>
#include <optional>
#include <vector>

#include "sceam/geometry/polygon.hpp"
#include "sceam/io/grey_image.hpp"

namespace sceam {

inline constexpr double kMinScoredRoomAreaM2 = 6.0;

class RoomMap {
 public:
  RoomMap() = default;  // a world without room ground truth

  // Duplicate boxes are kept once.
  static RoomMap FromBoxes(const std::vector<BoundingBox>& boxes,
                           double min_area_m2 = kMinScoredRoomAreaM2);
  // White pixels (>= 250) of a segmentation image whose lower-left corner lies at
  // `origin`, rows stored top first as in the file.
  static RoomMap FromLabelImage(const GreyImage& image, double resolution_m, const Point2& origin,
                                double min_area_m2 = kMinScoredRoomAreaM2);

  int size() const { return static_cast<int>(areas_m2_.size()); }
  double AreaM2(int room) const { return areas_m2_[room]; }
  // The room's box, or the box around its label pixels: where to look for a room a
  // run missed.
  const BoundingBox& Bounds(int room) const { return bounds_[room]; }
  std::optional<int> RoomAt(const Point2& point) const;

 private:
  // Each room's box: the room itself for box rooms (RoomAt tests them), the extent of its
  // pixels for a label raster.
  std::vector<BoundingBox> bounds_;
  // Label raster, row 0 at the bottom; -1 where no scored room is.
  std::vector<int> labels_;
  int width_ = 0;
  int height_ = 0;
  double resolution_m_ = 0.0;
  Point2 origin_{0.0, 0.0};
  std::vector<double> areas_m2_;
};

}  // namespace sceam
