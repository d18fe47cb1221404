#pragma once

// The ROS map_server pair (map_saver's trinary convention): a binary PGM whose first row
// is the top of the map (0 occupied, 254 free, 205 unknown) and the YAML that locates it.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "sceam/grid/occupancy_grid.hpp"
#include "sceam/grid/planning_grid.hpp"

namespace sceam {

struct MapServerFiles {
  std::string pgm;   // bytes of the P5 image
  std::string yaml;  // text; `image:` names image_file_name
};

// Grey levels of a grid, one a cell, row-major from the lower-left cell (PlanningGrid's
// order), with what the YAML says of them.
struct MapServerImage {
  int width = 0;
  int height = 0;
  double resolution_m = 0.05;
  Point2 origin{0.0, 0.0};  // the lower-left cell's corner
  std::vector<std::uint8_t> greys = {};
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
};

MapServerFiles ToMapServer(const MapServerImage& image, std::string_view image_file_name);
MapServerFiles ToMapServer(const OccupancyGrid& grid, std::string_view image_file_name);
// A snapshot's cells by map_saver's thresholds: occupied from 65 %, free below 19.6 %.
MapServerFiles ToMapServer(const PlanningGrid& grid, std::string_view image_file_name);

}  // namespace sceam
