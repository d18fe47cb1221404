#include "plan_files.hpp"

#include <filesystem>
#include <fstream>
#include <span>
#include <sstream>

#include "sceam/io/map_yaml.hpp"
#include "sceam/io/raster_floor_plan.hpp"

namespace sceam::sim {
namespace {

bool EndsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

Result<FloorPlan> LoadRaster(const std::string& image_path, const MapMetadata& metadata) {
  Result<std::string> image = ReadFile(image_path);
  if (!image) return image.error();
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(image->data());
  Result<MultiPolygon> regions =
      ParseRasterFloorPlan(std::span<const std::uint8_t>(bytes, image->size()), metadata);
  if (!regions) return regions.error();
  return FloorPlan{std::move(regions).value(), {}};
}

}  // namespace

Result<std::string> ReadFile(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return InputError{path, "cannot be read"};
  std::ostringstream contents;
  contents << file.rdbuf();
  return contents.str();
}

Result<FloorPlan> LoadFloorPlan(const std::string& path, std::optional<double> resolution_m) {
  std::string lower = path;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (EndsWith(lower, ".yaml") || EndsWith(lower, ".yml")) {
    Result<std::string> text = ReadFile(path);
    if (!text) return text.error();
    Result<MapMetadata> metadata = ParseMapYaml(*text);
    if (!metadata) return metadata.error();
    std::filesystem::path image = metadata->image;
    if (image.is_relative()) image = std::filesystem::path(path).parent_path() / image;
    return LoadRaster(image.string(), *metadata);
  }
  if (EndsWith(lower, ".png") || EndsWith(lower, ".pgm")) {
    if (!resolution_m) return InputError{"--resolution", "a bare image needs its metres per pixel"};
    MapMetadata metadata;
    metadata.resolution_m = *resolution_m;
    // Only near-white is free (grey >= 250, ipa_room_segmentation's own rule): drawn plans
    // paint their outside light grey (230 in lab_b, 220 in the RRCE homes), which
    // map_server's 0.196 would call free.
    metadata.free_thresh = kBareImageFreeThresh;
    return LoadRaster(path, metadata);
  }
  Result<std::string> text = ReadFile(path);
  if (!text) return text.error();
  return ParseFloorPlanJson(*text);
}

}  // namespace sceam::sim
