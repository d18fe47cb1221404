#include "sceam/render/mesh_view.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <thread>
#include <vector>

#include "png_test_util.hpp"
#include "sceam/render/colormap.hpp"
#include "sceam/render/palette.hpp"
#include "sceam/render/png_encoder.hpp"

namespace sceam {
namespace {

using testing::ColourNear;
using testing::DecodePngRgb;

// A 10 m x 6 m room whose mesh is the distance to the nearest wall: a hipped roof with
// known values everywhere, 0 at the walls and 3 m along the ridge.
class MeshViewTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { renderer_ = std::make_unique<OffscreenRenderer>(); }
  static void TearDownTestSuite() { renderer_.reset(); }

  static double Depth(const Point2& p) {
    return std::min({p.x(), 10.0 - p.x(), p.y(), 6.0 - p.y()});
  }

  MeshViewTest() {
    room_ = {Polygon{{{0, 0}, {10, 0}, {10, 6}, {0, 6}}, {}}};
    mesh_.grid = {{{0.0, 0.0}, {10.0, 6.0}}, 51, 31};
    mesh_.mean.resize(31, 51);
    mesh_.inside.resize(31, 51);
    for (int row = 0; row < 31; ++row) {
      for (int col = 0; col < 51; ++col) {
        mesh_.mean(row, col) = static_cast<float>(Depth(mesh_.grid.CellCenter(col, row)));
        mesh_.inside(row, col) = true;
      }
    }
  }

  RgbImage RenderPng(const MeshViewOptions& options) {
    Result<RgbImage> image = RenderMeshView(*renderer_, mesh_, room_, viewpoints_, options);
    EXPECT_TRUE(image.ok());
    if (!image) return {};
    return DecodePngRgb(EncodePng(*image));
  }

  // The top-down view's pixel of a map point: the room's box, widened by the view's
  // margin (6 % a side) and to the picture's aspect, fills the picture.
  static Eigen::Vector2i TopDownPixel(const Point2& p, int width, int height) {
    double half_x = 5.0 * 1.12, half_y = 3.0 * 1.12;
    const double aspect = static_cast<double>(width) / height;
    if (half_x / half_y < aspect) {
      half_x = half_y * aspect;
    } else {
      half_y = half_x / aspect;
    }
    return {static_cast<int>((p.x() - 5.0) / half_x * width / 2 + width / 2.0),
            static_cast<int>(height / 2.0 - (p.y() - 3.0) / half_y * height / 2)};
  }

  static inline std::unique_ptr<OffscreenRenderer> renderer_;
  MultiPolygon room_;
  Mesh mesh_;
  std::vector<Point2> viewpoints_{{5.0, 3.0}, {2.0, 4.0}};
  const MeshViewOptions top_down_{
      .width_px = 400, .height_px = 300, .azimuth_deg = -90.0, .elevation_deg = 90.0};
};

TEST_F(MeshViewTest, BackgroundWhereNothingIs) {
  const RgbImage image = RenderPng(top_down_);
  ASSERT_EQ(image.width, 400);
  ASSERT_EQ(image.height, 300);
  for (const Eigen::Vector2i& corner : {Eigen::Vector2i(0, 0), Eigen::Vector2i(399, 0),
                                        Eigen::Vector2i(0, 299), Eigen::Vector2i(399, 299)}) {
    EXPECT_EQ(image.At(corner.x(), corner.y()), Palette::kBackground);
  }
  // Just outside the room, within the margin.
  const Eigen::Vector2i outside = TopDownPixel({10.25, 3.0}, 400, 300);
  EXPECT_EQ(image.At(outside.x(), outside.y()), Palette::kBackground);
}

TEST_F(MeshViewTest, MeshColoursOverTheInterior) {
  const RgbImage image = RenderPng(top_down_);
  for (const Point2& point :
       {Point2(4.0, 1.0), Point2(5.0, 2.0), Point2(1.0, 3.0), Point2(8.5, 4.0), Point2(7.5, 1.5)}) {
    const Eigen::Vector2i pixel = TopDownPixel(point, 400, 300);
    const Rgb actual = image.At(pixel.x(), pixel.y());
    const Rgb palette = Viridis(Depth(point) / 3.0);
    // Lighting only darkens or brightens the colour map's colour: some shade fits.
    int best = 255;
    for (double shade = 0.3; shade <= 1.05; shade += 0.01) {
      best = std::min(best, testing::ChannelDistance(actual, Shade(palette, shade)));
    }
    EXPECT_LE(best, 8) << "at (" << point.x() << ", " << point.y() << ")";
    EXPECT_NE(actual, Palette::kBackground);
  }
}

TEST_F(MeshViewTest, HigherCellsAreLighterInTheColourMap) {
  // Viridis' green channel grows with t: the ridge is greener than near the walls.
  const RgbImage image = RenderPng(top_down_);
  const Eigen::Vector2i low = TopDownPixel({5.0, 0.5}, 400, 300);
  const Eigen::Vector2i high = TopDownPixel({4.0, 2.6}, 400, 300);
  EXPECT_GT(image.At(high.x(), high.y()).g, image.At(low.x(), low.y()).g + 60);
}

TEST_F(MeshViewTest, MarkerAtEachViewpoint) {
  const RgbImage image = RenderPng(top_down_);
  for (const Point2& viewpoint : viewpoints_) {
    const Eigen::Vector2i pixel = TopDownPixel(viewpoint, 400, 300);
    EXPECT_TRUE(ColourNear(image.At(pixel.x(), pixel.y()), Palette::kViewpoint, 0));
    // The white border, 4 pixels out.
    EXPECT_TRUE(ColourNear(image.At(pixel.x() + 4, pixel.y()), Palette::kMarkerBorder, 0));
  }
}

TEST_F(MeshViewTest, OutlineAlongTheWalls) {
  const RgbImage image = RenderPng(top_down_);
  for (const Point2& wall : {Point2(5.0, 0.0), Point2(10.0, 3.0), Point2(2.0, 6.0)}) {
    const Eigen::Vector2i pixel = TopDownPixel(wall, 400, 300);
    bool found = false;
    for (int dy = -2; dy <= 2; ++dy) {
      for (int dx = -2; dx <= 2; ++dx) {
        found = found || image.At(pixel.x() + dx, pixel.y() + dy) == Palette::kOutline;
      }
    }
    EXPECT_TRUE(found) << "no outline near (" << wall.x() << ", " << wall.y() << ")";
  }
}

TEST_F(MeshViewTest, SameInputSamePicture) {
  const MeshViewOptions oblique{.width_px = 320, .height_px = 240};
  const RgbImage first = RenderPng(oblique);
  const RgbImage second = RenderPng(oblique);
  ASSERT_EQ(first.pixels.size(), second.pixels.size());
  EXPECT_LE(testing::MaxDifference(first, second), 2);
}

TEST_F(MeshViewTest, CameraChangesThePicture) {
  const RgbImage top = RenderPng({.width_px = 320, .height_px = 240, .elevation_deg = 90.0});
  const RgbImage side = RenderPng({.width_px = 320, .height_px = 240, .elevation_deg = 20.0});
  std::size_t mesh_pixels = 0;
  for (int row = 0; row < side.height; ++row) {
    for (int col = 0; col < side.width; ++col)
      mesh_pixels += side.At(col, row) != Palette::kBackground;
  }
  EXPECT_GT(mesh_pixels, side.pixels.size() / 3 / 5);  // the oblique mesh still fills the view
  EXPECT_GT(testing::MaxDifference(top, side), 50);
}

TEST_F(MeshViewTest, SeveralThreadsRenderAtOnce) {
  const MeshViewOptions options{.width_px = 256, .height_px = 192};
  const Result<RgbImage> alone = RenderMeshView(*renderer_, mesh_, room_, viewpoints_, options);
  ASSERT_TRUE(alone.ok());
  std::vector<RgbImage> images(4);
  std::vector<std::thread> threads;
  OffscreenRenderer second;  // a second context in the same process, used at the same time
  for (std::size_t i = 0; i < images.size(); ++i) {
    threads.emplace_back([&, i] {
      OffscreenRenderer& renderer = i % 2 == 0 ? *renderer_ : second;
      images[i] = *RenderMeshView(renderer, mesh_, room_, viewpoints_, options);
    });
  }
  for (std::thread& thread : threads) thread.join();
  for (const RgbImage& image : images) EXPECT_LE(testing::MaxDifference(image, *alone), 2);
}

TEST_F(MeshViewTest, LargestSizeRenders) {
  const Result<RgbImage> image =
      RenderMeshView(*renderer_, mesh_, room_, viewpoints_,
                     {.width_px = kMaxRenderSide, .height_px = kMaxRenderSide});
  ASSERT_TRUE(image.ok());
  EXPECT_EQ(image->width, kMaxRenderSide);
  EXPECT_EQ(image->At(0, 0), Palette::kBackground);
  EXPECT_NE(image->At(kMaxRenderSide / 2, kMaxRenderSide / 2), Palette::kBackground);
}

TEST_F(MeshViewTest, RejectsBadOptionsNamingTheField) {
  auto field = [&](const MeshViewOptions& options) {
    const Result<DrawList> list = DrawMeshView(mesh_, room_, viewpoints_, options);
    return list.ok() ? std::string() : list.error().field;
  };
  EXPECT_EQ(field({.width_px = 15}), "width_px");
  EXPECT_EQ(field({.height_px = kMaxRenderSide + 1}), "height_px");
  EXPECT_EQ(field({.azimuth_deg = 400.0}), "azimuth_deg");
  EXPECT_EQ(field({.elevation_deg = 91.0}), "elevation_deg");
  EXPECT_EQ(field({.elevation_deg = -1.0}), "elevation_deg");
  EXPECT_EQ(field({}), "");
}

TEST_F(MeshViewTest, EmptyMeshDrawsOutlineAndMarkersOnly) {
  mesh_.inside.setConstant(false);
  const RgbImage image = RenderPng(top_down_);
  const Eigen::Vector2i interior = TopDownPixel({4.0, 1.0}, 400, 300);
  EXPECT_EQ(image.At(interior.x(), interior.y()), Palette::kBackground);
  const Eigen::Vector2i viewpoint = TopDownPixel(viewpoints_[0], 400, 300);
  EXPECT_EQ(image.At(viewpoint.x(), viewpoint.y()), Palette::kViewpoint);
}

}  // namespace
}  // namespace sceam
