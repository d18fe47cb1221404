#include "sceam/render/map_view.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "png_test_util.hpp"
#include "sceam/render/png_encoder.hpp"

namespace sceam {
namespace {

using testing::ColourNear;
using testing::DecodePngRgb;

// A 10 m x 5 m room mapped at 5 cm: walls occupied, the west half free, the east half
// unknown; a robot that drove an L and stands at its end facing north.
class MapViewTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { renderer_ = std::make_unique<OffscreenRenderer>(); }
  static void TearDownTestSuite() { renderer_.reset(); }

  MapViewTest() {
    PlanningGrid grid = MakePlanningGrid(200, 100, 0.05, {0.0, 0.0}, kUnknownCell);
    for (int y = 0; y < grid.height; ++y) {
      for (int x = 0; x < grid.width; ++x) {
        const bool wall = x < 2 || y < 2 || x >= grid.width - 2 || y >= grid.height - 2;
        if (wall) {
          grid.values[grid.Index({x, y})] = kOccupiedCell;
        } else if (x < 100) {
          grid.values[grid.Index({x, y})] = kFreeCell;
        }
      }
    }
    scene_.grid = grid;
    scene_.outline = {Polygon{{{0.1, 0.1}, {9.9, 0.1}, {9.9, 4.9}, {0.1, 4.9}}, {}}};
    for (double x = 1.0; x <= 8.0; x += 0.25) scene_.trajectory.emplace_back(x, 1.0);
    for (double y = 1.25; y <= 4.0; y += 0.25) scene_.trajectory.emplace_back(8.0, y);
    for (double x = 1.0; x <= 8.0; x += 1.0) scene_.trajectory_nodes.emplace_back(x, 1.0);
    scene_.viewpoints = {{3.0, 3.6}, {6.0, 3.5}};
    scene_.goals = {{4.5, 2.0}, {1.5, 4.0}};
    scene_.robot = Pose2{8.0, 4.0, std::numbers::pi / 2};
  }

  RgbImage RenderPng(const MapViewOptions& options) {
    Result<RgbImage> image = RenderMapView(*renderer_, scene_, options);
    EXPECT_TRUE(image.ok());
    if (!image) return {};
    return DecodePngRgb(EncodePng(*image));
  }

  // The documented fit: everything drawn (here the grid's 10 m x 5 m) scaled to the
  // picture less its margin, centred.
  Eigen::Vector2i Pixel(const Point2& p) const {
    const double scale = std::min((options_.width_px - 2.0 * options_.margin_px) / 10.0,
                                  (options_.height_px - 2.0 * options_.margin_px) / 5.0);
    return {static_cast<int>(std::floor(options_.width_px / 2.0 + (p.x() - 5.0) * scale)),
            static_cast<int>(std::floor(options_.height_px / 2.0 - (p.y() - 2.5) * scale))};
  }

  static inline std::unique_ptr<OffscreenRenderer> renderer_;
  MapScene scene_;
  MapViewOptions options_{.width_px = 800, .height_px = 600, .margin_px = 24};
};

TEST_F(MapViewTest, BackgroundWhereNothingIs) {
  const RgbImage image = RenderPng(options_);
  ASSERT_EQ(image.width, 800);
  ASSERT_EQ(image.height, 600);
  EXPECT_EQ(image.At(400, 5), Palette::kBackground);    // above the grid
  EXPECT_EQ(image.At(790, 595), Palette::kBackground);  // lower right, clear of the scale bar
  const Eigen::Vector2i above = Pixel({5.0, 5.3});
  EXPECT_EQ(image.At(above.x(), above.y()), Palette::kBackground);
}

TEST_F(MapViewTest, GridInGrey) {
  const RgbImage image = RenderPng(options_);
  const Eigen::Vector2i free = Pixel({2.0, 2.2});
  const Eigen::Vector2i unknown = Pixel({7.0, 2.2});
  const Eigen::Vector2i wall = Pixel({5.0, 0.04});
  EXPECT_EQ(image.At(free.x(), free.y()), (Rgb{255, 255, 255}));
  EXPECT_EQ(image.At(unknown.x(), unknown.y()), (Rgb{205, 205, 205}));
  EXPECT_EQ(image.At(wall.x(), wall.y()), (Rgb{0, 0, 0}));
}

TEST_F(MapViewTest, TrajectoryAlongTheDrivenPath) {
  const RgbImage image = RenderPng(options_);
  int on_path = 0, samples = 0;
  for (const Point2& pose : scene_.trajectory) {
    if ((pose - scene_.robot->Translation()).norm() < 0.5) continue;  // under the robot
    const Eigen::Vector2i pixel = Pixel(pose);
    const Rgb colour = image.At(pixel.x(), pixel.y());
    ++samples;
    on_path += colour == Palette::kTrajectory || colour == Palette::kTrajectoryNode;
  }
  EXPECT_EQ(on_path, samples);
  // And nowhere near it: a metre off the path is the grid.
  const Eigen::Vector2i off = Pixel({4.0, 0.4});
  EXPECT_NE(image.At(off.x(), off.y()), Palette::kTrajectory);
}

TEST_F(MapViewTest, MarkerAtEachViewpoint) {
  const RgbImage image = RenderPng(options_);
  for (const Point2& viewpoint : scene_.viewpoints) {
    const Eigen::Vector2i pixel = Pixel(viewpoint);
    EXPECT_TRUE(ColourNear(image.At(pixel.x(), pixel.y()), Palette::kViewpoint, 0));
    EXPECT_TRUE(ColourNear(image.At(pixel.x() - 4, pixel.y()), Palette::kMarkerBorder, 0));
  }
}

TEST_F(MapViewTest, GoalsNumberedInOrder) {
  const RgbImage image = RenderPng(options_);
  for (std::size_t index = 0; index < scene_.goals.size(); ++index) {
    const Eigen::Vector2i pixel = Pixel(scene_.goals[index]);
    // The disc, beside its number.
    EXPECT_EQ(image.At(pixel.x() + 8, pixel.y()), Palette::kGoal);
    int white = 0;
    for (int dy = -7; dy <= 7; ++dy) {
      for (int dx = -6; dx <= 6; ++dx)
        white += image.At(pixel.x() + dx, pixel.y() + dy) == Palette::kMarkerBorder;
    }
    EXPECT_GT(white, 10) << "goal " << index + 1 << " has no number";
  }
  // The arrow from goal 1 to goal 2 runs between them.
  const Eigen::Vector2i between = Pixel(0.5 * (scene_.goals[0] + scene_.goals[1]));
  bool arrow = false;
  for (int dy = -2; dy <= 2; ++dy)
    arrow = arrow || image.At(between.x(), between.y() + dy) == Palette::kGoal;
  EXPECT_TRUE(arrow);
}

TEST_F(MapViewTest, RobotPointsAlongItsHeading) {
  const RgbImage image = RenderPng(options_);
  const Eigen::Vector2i at = Pixel(scene_.robot->Translation());
  EXPECT_EQ(image.At(at.x(), at.y() - 8), Palette::kRobot);  // ahead: north is up
  EXPECT_NE(image.At(at.x() + 9, at.y() - 10), Palette::kRobot);
}

TEST_F(MapViewTest, ScaleBarInTheLowerLeft) {
  const RgbImage image = RenderPng(options_);
  int ink = 0;
  for (int row = 560; row < 600; ++row) {
    for (int col = 0; col < 200; ++col) ink += image.At(col, row) == Palette::kInk;
  }
  EXPECT_GT(ink, 100);
}

TEST_F(MapViewTest, SameInputSamePicture) {
  const RgbImage first = RenderPng(options_);
  const RgbImage second = RenderPng(options_);
  EXPECT_LE(testing::MaxDifference(first, second), 2);
}

TEST_F(MapViewTest, EmptySceneIsBackgroundAndScaleBar) {
  const Result<RgbImage> image =
      RenderMapView(*renderer_, MapScene{}, {.width_px = 64, .height_px = 64, .margin_px = 4});
  ASSERT_TRUE(image.ok());
  EXPECT_EQ(image->At(32, 20), Palette::kBackground);
}

TEST_F(MapViewTest, LargeGridsAreSubsampled) {
  scene_.grid = MakePlanningGrid(5000, 100, 0.05, {0.0, 0.0}, kFreeCell);
  const Result<DrawList> list = DrawMapView(scene_, options_);
  ASSERT_TRUE(list.ok());
  const auto* quad = std::get_if<GreyQuad>(&list->items.front().primitive);
  ASSERT_NE(quad, nullptr);
  EXPECT_LE(quad->image.width, 4096);
}

TEST_F(MapViewTest, RejectsBadOptionsNamingTheField) {
  EXPECT_EQ(DrawMapView(scene_, {.width_px = 5000}).error().field, "width_px");
  EXPECT_EQ(DrawMapView(scene_, {.height_px = 0}).error().field, "height_px");
  EXPECT_EQ(DrawMapView(scene_, {.width_px = 100, .height_px = 100, .margin_px = 30}).error().field,
            "margin_px");
}

}  // namespace
}  // namespace sceam
