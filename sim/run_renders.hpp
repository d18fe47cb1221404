#pragma once

// The pictures of one run beside its other files: map.png (the final grid, polygon map,
// driven path, viewpoints of the final map, the goals the run went to, the robot) and
// mesh.png (the final map's visibility mesh), as sceamd's render routes draw them.

#include <string>

#include "experiment.hpp"
#include "sceam/common/result.hpp"

namespace sceam::sim {

Result<Valid> WriteRunRenders(const std::string& directory, const ExperimentResult& result);

}  // namespace sceam::sim
