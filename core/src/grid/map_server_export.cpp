#include "sceam/grid/map_server_export.hpp"

#include <cmath>
#include <cstdio>

namespace sceam {

MapServerFiles ToMapServer(const OccupancyGrid& grid, std::string_view image_file_name) {
  const OccupancyGridOptions& options = grid.options();
  const auto occupied_above =
      static_cast<float>(LogOddsFromProbability(options.occupied_threshold));
  const auto free_below = static_cast<float>(LogOddsFromProbability(options.free_threshold));
  const std::vector<float> log_odds = grid.LogOddsValues();
  const int width = grid.width(), height = grid.height();

  MapServerFiles files;
  files.pgm = "P5\n# CREATOR: sceam " + std::to_string(options.resolution_m) + " m/pix\n" +
              std::to_string(width) + " " + std::to_string(height) + "\n255\n";
  const std::size_t header = files.pgm.size();
  files.pgm.resize(header + static_cast<std::size_t>(width) * height);
  char* pixel = files.pgm.data() + header;
  for (int row = height - 1; row >= 0; --row) {
    const float* value = log_odds.data() + static_cast<std::size_t>(row) * width;
    for (int column = 0; column < width; ++column) {
      const float v = value[column];
      // NaN (unknown) fails both comparisons.
      *pixel++ = static_cast<char>(v > occupied_above ? 0 : v < free_below ? 254 : 205);
    }
  }

  const Point2 origin = grid.OriginM();
  char yaml[512];
  std::snprintf(yaml, sizeof yaml,
                "image: %.*s\nresolution: %.6f\norigin: [%.6f, %.6f, 0.000000]\nnegate: 0\n"
                "occupied_thresh: %g\nfree_thresh: %g\n",
                static_cast<int>(image_file_name.size()), image_file_name.data(),
                options.resolution_m, origin.x(), origin.y(), options.occupied_threshold,
                options.free_threshold);
  files.yaml = yaml;
  return files;
}

}  // namespace sceam
