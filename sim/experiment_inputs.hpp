#pragma once

// Plans named on the command line, made ready for experiments: the floor plan (every
// format LoadFloorPlan reads), its room ground truth, and its complete-map viewpoints.
// Rooms come from a plan JSON's `meta.rooms` (generated houses), HouseExpo's
// `room_category` boxes, or an ipa ground-truth image `<name>_gt_segmentation.png` beside
// the map image.

#include <optional>
#include <string>
#include <vector>

#include "experiment.hpp"
#include "sceam/common/result.hpp"
#include "sceam/simulation/house_generator.hpp"

namespace sceam::sim {

// ipa's maps are bare PNGs at 5 cm: the resolution used for an image with a ground-truth
// segmentation beside it when none is given.
inline constexpr double kIpaResolutionM = 0.05;

Result<ExperimentPlan> LoadExperimentPlan(const std::string& path,
                                          std::optional<double> resolution_m);

// Directories become the plan files below them: .json and .yaml files, and .png/.pgm
// images with no YAML in their directory, except ground-truth and furniture images.
// Files are kept as given. Sorted, so that a bench's order does not depend on the disk.
std::vector<std::string> ExpandPlanPaths(const std::vector<std::string>& paths);

// "house_seed<S>_<K>rooms", with the generator's rooms as ground truth.
ExperimentPlan GeneratedExperimentPlan(const HouseOptions& options);

}  // namespace sceam::sim
