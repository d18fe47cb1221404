#pragma once

// The ROS map_server pair (map_saver's trinary convention): a binary PGM whose first row
// is the top of the map (0 occupied, 254 free, 205 unknown) and the YAML that locates it.

#include <string>
#include <string_view>

#include "sceam/grid/occupancy_grid.hpp"

namespace sceam {

struct MapServerFiles {
  std::string pgm;   // bytes of the P5 image
  std::string yaml;  // text; `image:` names image_file_name
};

MapServerFiles ToMapServer(const OccupancyGrid& grid, std::string_view image_file_name);

}  // namespace sceam
