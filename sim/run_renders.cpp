#include "run_renders.hpp"

#include <filesystem>

#include "run_outputs.hpp"
#include "sceam/exploration/viewpoint_detector.hpp"
#include "sceam/render/map_view.hpp"
#include "sceam/render/mesh_view.hpp"
#include "sceam/render/png_encoder.hpp"

namespace sceam::sim {

Result<Valid> WriteRunRenders(const std::string& directory, const ExperimentResult& result) {
  if (result.final_polygons.empty() && result.final_map.width == 0) return Valid{};
  const std::filesystem::path root(directory);
  OffscreenRenderer renderer;
  const ViewpointResult viewpoints =
      result.final_polygons.empty()
          ? ViewpointResult{}
          : DetectViewpoints(result.final_polygons, ViewpointOptions::Defaults());

  MapScene scene;
  if (result.final_map.width > 0) scene.grid = result.final_map;
  scene.outline = result.final_polygons;
  for (const RunSample& sample : result.record.samples) {
    scene.trajectory.push_back(sample.estimate.Translation());
  }
  if (!result.record.samples.empty()) scene.robot = result.record.samples.back().estimate;
  scene.viewpoints = viewpoints.viewpoints;
  for (const GoalRecord& goal : result.record.goals) scene.goals.push_back(goal.position);
  const Result<RgbImage> map =
      RenderMapView(renderer, scene, {.width_px = 1024, .height_px = 1024});
  if (!map) return map.error();
  if (Result<Valid> written = WriteTextFile((root / "map.png").string(), EncodePng(*map));
      !written) {
    return written;
  }

  if (viewpoints.mesh.grid.width == 0) return Valid{};
  const Result<RgbImage> mesh =
      RenderMeshView(renderer, viewpoints.mesh, viewpoints.prepared, viewpoints.viewpoints,
                     {.width_px = 1024, .height_px = 768});
  if (!mesh) return mesh.error();
  return WriteTextFile((root / "mesh.png").string(), EncodePng(*mesh));
}

}  // namespace sceam::sim
