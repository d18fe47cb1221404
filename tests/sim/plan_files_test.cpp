#include "plan_files.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "sceam/geometry/polygon.hpp"

namespace sceam::sim {
namespace {

// A 40 x 40 pixel PGM at 0.05 m: a white 20 x 20 room inside light grey, as drawn plans
// paint their outside.
std::string DrawnPlanPgm(unsigned char outside) {
  std::string image = "P5\n40 40\n255\n";
  for (int row = 0; row < 40; ++row) {
    for (int col = 0; col < 40; ++col) {
      const bool room = row >= 10 && row < 30 && col >= 10 && col < 30;
      image.push_back(static_cast<char>(room ? 255 : outside));
    }
  }
  return image;
}

TEST(PlanFilesTest, ABareImagesFreeSpaceIsItsNearWhitePixelsOnly) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  for (unsigned char outside : {220, 230, 249}) {
    const std::filesystem::path path =
        dir / ("sceam_drawn_plan_" + std::to_string(outside) + ".pgm");
    std::ofstream(path, std::ios::binary) << DrawnPlanPgm(outside);
    const Result<FloorPlan> plan = LoadFloorPlan(path.string(), 0.05);
    std::filesystem::remove(path);
    ASSERT_TRUE(plan) << plan.error().ToString();
    EXPECT_NEAR(Area(plan->regions), 1.0, 0.01) << "outside grey " << int{outside};  // 1 m x 1 m
  }
}

}  // namespace
}  // namespace sceam::sim
