#pragma once

// The YAML file that ROS map_server pairs with a map image (image, resolution, origin,
// negate, thresholds, mode), parsed from text (core reads no files).

#include <string>
#include <string_view>

#include "sceam/common/result.hpp"

namespace sceam {

// map_server's meaning of each key, with its defaults where the key is optional.
struct MapMetadata {
  enum class Mode { kTrinary, kScale, kRaw };

  std::string image;          // the image's path relative to the YAML file, as written
  double resolution_m = 0.0;  // edge of a square cell
  // Pose of the lower-left corner of the lower-left pixel in the map frame (yaw CCW).
  double origin_x_m = 0.0;
  double origin_y_m = 0.0;
  double origin_yaw_rad = 0.0;
  // false: occupancy p = (255 - value) / 255 (white free); true: p = value / 255.
  bool negate = false;
  double occupied_thresh = 0.65;  // p > this is occupied
  double free_thresh = 0.196;     // p < this is free
  Mode mode = Mode::kTrinary;
};

// A small parser for the map_server keys only: top-level `key: value` lines, `origin` as a
// flow list `[x, y, yaw]`, quoted or plain scalars, `#` comments, blank lines and `---`.
// Unknown keys (and lines indented under them) are ignored. `image`, `resolution` and
// `origin` are required. Errors name the key (or "yaml" for a line that is not a key).
Result<MapMetadata> ParseMapYaml(std::string_view text);

}  // namespace sceam
