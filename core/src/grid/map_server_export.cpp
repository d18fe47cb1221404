#include "sceam/grid/map_server_export.hpp"

#include <cmath>
#include <cstdio>

namespace sceam {
namespace {

constexpr std::uint8_t kOccupiedGrey = 0;
constexpr std::uint8_t kFreeGrey = 254;
constexpr std::uint8_t kUnknownGrey = 205;

}  // namespace

MapServerFiles ToMapServer(const MapServerImage& image, std::string_view image_file_name) {
  const int width = image.width, height = image.height;
  char creator[64];
  std::snprintf(creator, sizeof creator, "# CREATOR: sceam %.6f m/pix\n", image.resolution_m);
  MapServerFiles files;
  files.pgm = "P5\n" + std::string(creator) + std::to_string(width) + " " + std::to_string(height) +
              "\n255\n";
  const std::size_t header = files.pgm.size();
  files.pgm.resize(header + static_cast<std::size_t>(width) * height);
  char* pixel = files.pgm.data() + header;
  for (int row = height - 1; row >= 0; --row) {
    const std::uint8_t* grey = image.greys.data() + static_cast<std::size_t>(row) * width;
    for (int column = 0; column < width; ++column) *pixel++ = static_cast<char>(grey[column]);
  }

  char yaml[512];
  std::snprintf(yaml, sizeof yaml,
                "image: %.*s\nresolution: %.6f\norigin: [%.6f, %.6f, 0.000000]\nnegate: 0\n"
                "occupied_thresh: %g\nfree_thresh: %g\n",
                static_cast<int>(image_file_name.size()), image_file_name.data(),
                image.resolution_m, image.origin.x(), image.origin.y(), image.occupied_thresh,
                image.free_thresh);
  files.yaml = yaml;
  return files;
}

MapServerFiles ToMapServer(const OccupancyGrid& grid, std::string_view image_file_name) {
  const OccupancyGridOptions& options = grid.options();
  const auto occupied_above =
      static_cast<float>(LogOddsFromProbability(options.occupied_threshold));
  const auto free_below = static_cast<float>(LogOddsFromProbability(options.free_threshold));
  const std::vector<float> log_odds = grid.LogOddsValues();
  MapServerImage image{.width = grid.width(),
                       .height = grid.height(),
                       .resolution_m = options.resolution_m,
                       .origin = grid.OriginM(),
                       .occupied_thresh = options.occupied_threshold,
                       .free_thresh = options.free_threshold};
  image.greys.reserve(log_odds.size());
  for (const float v : log_odds) {
    // NaN (unknown) fails both comparisons.
    image.greys.push_back(v > occupied_above ? kOccupiedGrey
                          : v < free_below   ? kFreeGrey
                                             : kUnknownGrey);
  }
  return ToMapServer(image, image_file_name);
}

MapServerFiles ToMapServer(const PlanningGrid& grid, std::string_view image_file_name) {
  MapServerImage image{.width = grid.width,
                       .height = grid.height,
                       .resolution_m = grid.resolution_m,
                       .origin = grid.origin};
  const CellThresholds thresholds{.occupied = image.occupied_thresh};
  image.greys.reserve(grid.values.size());
  for (const std::int8_t value : grid.values) {
    // Open but above free_thresh is not free to map_server: unknown grey.
    image.greys.push_back(thresholds.IsOccupied(value) ? kOccupiedGrey
                          : thresholds.IsOpen(value) && value < image.free_thresh * 100.0
                              ? kFreeGrey
                              : kUnknownGrey);
  }
  return ToMapServer(image, image_file_name);
}

}  // namespace sceam
