#include "experiment_inputs.hpp"

#include <algorithm>
#include <filesystem>
#include <span>

#include "house_json.hpp"
#include "plan_files.hpp"
#include "sceam/io/grey_image.hpp"

namespace sceam::sim {
namespace {

namespace fs = std::filesystem;

std::string Lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

bool IsImage(const fs::path& path) {
  const std::string extension = Lower(path.extension().string());
  return extension == ".png" || extension == ".pgm";
}

bool IsTruthImage(const fs::path& path) {
  const std::string stem = path.stem().string();
  return stem.ends_with("_gt_segmentation") || stem.ends_with("_furnitures");
}

fs::path TruthImageOf(const fs::path& image) {
  return image.parent_path() / (image.stem().string() + "_gt_segmentation.png");
}

// The directory keeps plans apart that share a file name (map.yaml).
std::string PlanName(const fs::path& path) {
  const std::string parent = path.parent_path().filename().string();
  return parent.empty() ? path.stem().string() : parent + "/" + path.stem().string();
}

// The rooms of a plan and where they came from.
std::pair<RoomMap, std::string> RoomTruth(const fs::path& path, const FloorPlan& plan,
                                          double resolution_m) {
  const std::string extension = Lower(path.extension().string());
  if (extension == ".json") {
    const Result<std::string> text = ReadFile(path.string());
    if (text) {
      if (const auto boxes = MetaRoomBoxes(*text)) return {RoomMap::FromBoxes(*boxes), "generated"};
    }
    if (!plan.rooms.empty()) {
      std::vector<BoundingBox> boxes;
      for (const RoomAnnotation& room : plan.rooms) boxes.push_back(room.box);
      return {RoomMap::FromBoxes(boxes), "houseexpo"};
    }
  }
  if (IsImage(path) && fs::exists(TruthImageOf(path))) {
    const Result<std::string> bytes = ReadFile(TruthImageOf(path).string());
    if (bytes) {
      const auto* data = reinterpret_cast<const std::uint8_t*>(bytes->data());
      const Result<GreyImage> image = DecodeGreyImage(std::span(data, bytes->size()));
      if (image) return {RoomMap::FromLabelImage(*image, resolution_m, {0.0, 0.0}), "ipa"};
    }
  }
  return {RoomMap{}, "none"};
}

}  // namespace

Result<ExperimentPlan> LoadExperimentPlan(const std::string& path,
                                          std::optional<double> resolution_m) {
  const fs::path file(path);
  if (!resolution_m && IsImage(file) && fs::exists(TruthImageOf(file))) {
    resolution_m = kIpaResolutionM;
  }
  Result<FloorPlan> plan = LoadFloorPlan(path, resolution_m);
  if (!plan) return plan.error();
  auto [rooms, kind] = RoomTruth(file, *plan, resolution_m.value_or(kIpaResolutionM));
  return PrepareExperimentPlan(PlanName(file), std::move(plan->regions), std::move(rooms),
                               std::move(kind));
}

std::vector<std::string> ExpandPlanPaths(const std::vector<std::string>& paths) {
  std::vector<std::string> expanded;
  for (const std::string& path : paths) {
    if (!fs::is_directory(path)) {
      expanded.push_back(path);
      continue;
    }
    std::vector<std::string> found;
    for (const fs::directory_entry& entry : fs::recursive_directory_iterator(path)) {
      if (!entry.is_regular_file()) continue;
      const fs::path& file = entry.path();
      const std::string extension = Lower(file.extension().string());
      const bool has_yaml = std::any_of(
          fs::directory_iterator(file.parent_path()), fs::directory_iterator(),
          [](const fs::directory_entry& other) {
            const std::string other_extension = Lower(other.path().extension().string());
            return other_extension == ".yaml" || other_extension == ".yml";
          });
      if (extension == ".json" || extension == ".yaml" || extension == ".yml" ||
          (IsImage(file) && !IsTruthImage(file) && !has_yaml)) {
        found.push_back(file.string());
      }
    }
    std::sort(found.begin(), found.end());
    expanded.insert(expanded.end(), found.begin(), found.end());
  }
  return expanded;
}

ExperimentPlan GeneratedExperimentPlan(const HouseOptions& options) {
  GeneratedHouse house = GenerateHouse(options);
  return PrepareExperimentPlan("generated/house_seed" + std::to_string(options.seed) + "_" +
                                   std::to_string(options.rooms) + "rooms",
                               std::move(house.free_space), RoomMap::FromBoxes(house.rooms),
                               "generated");
}

}  // namespace sceam::sim
