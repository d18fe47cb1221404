#pragma once

#include <string>
#include <utility>
#include <vector>

#include "sceam/io/grey_image.hpp"

namespace sceam::server {

// An 8-bit greyscale PNG of `image` (row 0 at the top, as in the PGM it came from).
std::string EncodePng(const GreyImage& image);

// A zip archive (stored, not compressed: PGM and YAML are small next to the request's
// cost) holding the named files in order.
std::string EncodeZip(const std::vector<std::pair<std::string, std::string>>& files);

}  // namespace sceam::server
