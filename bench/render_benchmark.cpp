// Render time of the two views at 1024 x 768: a 100 x 100 mesh and a 600 x 600 map
// (target: 100 ms each), with and without PNG encoding.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sceam/render/map_view.hpp"
#include "sceam/render/mesh_view.hpp"
#include "sceam/render/png_encoder.hpp"

namespace sceam {
namespace {

// A 20 m x 15 m room with a hipped roof of distances to its walls, and five viewpoints.
struct MeshInput {
  MultiPolygon room{Polygon{{{0, 0}, {20, 0}, {20, 15}, {0, 15}}, {}}};
  Mesh mesh;
  std::vector<Point2> viewpoints{{4, 4}, {10, 7.5}, {16, 4}, {4, 11}, {16, 11}};

  MeshInput() {
    mesh.grid = {{{0.0, 0.0}, {20.0, 15.0}}, 100, 100};
    mesh.mean.resize(100, 100);
    mesh.inside.resize(100, 100);
    for (int row = 0; row < 100; ++row) {
      for (int col = 0; col < 100; ++col) {
        const Point2 p = mesh.grid.CellCenter(col, row);
        mesh.mean(row, col) = static_cast<float>(
            std::min({p.x(), 20.0 - p.x(), p.y(), 15.0 - p.y()}) + 0.3 * std::sin(p.x()));
        mesh.inside(row, col) = p.x() > 0.2 && p.y() > 0.2 && p.x() < 19.8 && p.y() < 14.8;
      }
    }
  }
};

// A 30 m x 30 m grid at 5 cm (600 x 600 cells) with rooms of free space, an unknown
// quarter, a 2000-pose trajectory, viewpoints and goals.
MapScene MapInput() {
  MapScene scene;
  PlanningGrid grid = MakePlanningGrid(600, 600, 0.05, {0.0, 0.0}, kFreeCell);
  for (int y = 0; y < 600; ++y) {
    for (int x = 0; x < 600; ++x) {
      std::int8_t& value = grid.values[grid.Index({x, y})];
      if (x % 150 < 3 || y % 150 < 3) value = kOccupiedCell;
      if (x > 400 && y > 400) value = kUnknownCell;
    }
  }
  scene.grid = std::move(grid);
  scene.outline = {Polygon{{{0.2, 0.2}, {29.8, 0.2}, {29.8, 29.8}, {0.2, 29.8}}, {}}};
  for (int i = 0; i < 2000; ++i) {
    const double angle = 6.0 * std::numbers::pi * i / 2000.0;
    const double radius = 3.0 + 10.0 * i / 2000.0;
    scene.trajectory.emplace_back(15.0 + radius * std::cos(angle), 15.0 + radius * std::sin(angle));
    if (i % 20 == 0) scene.trajectory_nodes.push_back(scene.trajectory.back());
  }
  for (int i = 0; i < 16; ++i)
    scene.viewpoints.emplace_back(3.75 + 7.5 * (i % 4), 3.75 + 7.5 * (i / 4));
  for (int i = 0; i < 10; ++i) scene.goals.push_back(scene.viewpoints[static_cast<std::size_t>(i)]);
  scene.robot = Pose2{15.0, 15.0, 0.3};
  return scene;
}

OffscreenRenderer& Renderer() {
  static OffscreenRenderer renderer;
  return renderer;
}

void BM_MeshView100(benchmark::State& state) {
  const MeshInput input;
  const MeshViewOptions options{.width_px = 1024, .height_px = 768};
  for (auto _ : state) {
    Result<RgbImage> image =
        RenderMeshView(Renderer(), input.mesh, input.room, input.viewpoints, options);
    benchmark::DoNotOptimize(image);
  }
}
BENCHMARK(BM_MeshView100)->Unit(benchmark::kMillisecond);

void BM_MeshView100Png(benchmark::State& state) {
  const MeshInput input;
  const MeshViewOptions options{.width_px = 1024, .height_px = 768};
  for (auto _ : state) {
    Result<RgbImage> image =
        RenderMeshView(Renderer(), input.mesh, input.room, input.viewpoints, options);
    benchmark::DoNotOptimize(EncodePng(*image, static_cast<int>(state.range(0))));
  }
}
BENCHMARK(BM_MeshView100Png)->Arg(1)->Arg(6)->Unit(benchmark::kMillisecond);

void BM_MapView600(benchmark::State& state) {
  const MapScene scene = MapInput();
  const MapViewOptions options{.width_px = 1024, .height_px = 768};
  for (auto _ : state) {
    Result<RgbImage> image = RenderMapView(Renderer(), scene, options);
    benchmark::DoNotOptimize(image);
  }
}
BENCHMARK(BM_MapView600)->Unit(benchmark::kMillisecond);

void BM_MapView600Png(benchmark::State& state) {
  const MapScene scene = MapInput();
  const MapViewOptions options{.width_px = 1024, .height_px = 768};
  for (auto _ : state) {
    Result<RgbImage> image = RenderMapView(Renderer(), scene, options);
    benchmark::DoNotOptimize(EncodePng(*image, static_cast<int>(state.range(0))));
  }
}
BENCHMARK(BM_MapView600Png)->Arg(1)->Arg(6)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sceam

BENCHMARK_MAIN();
