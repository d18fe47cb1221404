#include "sceam/io/raster_floor_plan.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <optional>
#include <queue>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "../test_data.hpp"
#include "sceam/polygon/polygon_validation.hpp"

namespace sceam {
namespace {

std::vector<std::uint8_t> ReadSharedBytes(const std::string& relative) {
  const std::string contents = testing::ReadSharedFile(relative);
  EXPECT_FALSE(contents.empty()) << relative;
  return {contents.begin(), contents.end()};
}

// Rows top first: '.' free (254), '?' unknown (205), anything else a wall (0).
GreyImage ImageFromRows(const std::vector<std::string>& rows) {
  GreyImage image{static_cast<int>(rows.front().size()), static_cast<int>(rows.size()), {}};
  for (const std::string& row : rows) {
    for (char c : row) image.pixels.push_back(c == '.' ? 254 : c == '?' ? 205 : 0);
  }
  return image;
}

MapMetadata Metadata(double resolution_m, double origin_x_m = 0.0, double origin_y_m = 0.0) {
  MapMetadata map;
  map.resolution_m = resolution_m;
  map.origin_x_m = origin_x_m;
  map.origin_y_m = origin_y_m;
  return map;
}

// The slow obvious oracle: the region as the contract describes it, by breadth-first search.
std::vector<bool> ExpectedRegion(const GreyImage& image, const MapMetadata& map) {
  const int width = image.width;
  const int height = image.height;
  std::vector<bool> free(image.pixels.size());
  for (std::size_t i = 0; i < free.size(); ++i) {
    const int v = image.pixels[i];
    const double p = map.negate ? v / 255.0 : (255.0 - v) / 255.0;
    free[i] = map.mode == MapMetadata::Mode::kRaw ? v == 0 : p < map.free_thresh;
  }
  std::vector<int> label(free.size(), -1);
  std::vector<std::size_t> sizes;
  for (std::size_t seed = 0; seed < free.size(); ++seed) {
    if (!free[seed] || label[seed] >= 0) continue;
    const int id = static_cast<int>(sizes.size());
    sizes.push_back(0);
    std::queue<std::size_t> queue;
    queue.push(seed);
    label[seed] = id;
    while (!queue.empty()) {
      const std::size_t at = queue.front();
      queue.pop();
      ++sizes.back();
      const int x = static_cast<int>(at % width);
      const int y = static_cast<int>(at / width);
      for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        if (x + dx < 0 || x + dx >= width || y + dy < 0 || y + dy >= height) continue;
        const std::size_t next = static_cast<std::size_t>((y + dy) * width + x + dx);
        if (free[next] && label[next] < 0) {
          label[next] = id;
          queue.push(next);
        }
      }
    }
  }
  int chosen = -1;
  const Point2 local = Eigen::Rotation2Dd(-map.origin_yaw_rad) *
                       Point2(-map.origin_x_m, -map.origin_y_m) / map.resolution_m;
  const int column = static_cast<int>(std::floor(local.x()));
  const int row = height - 1 - static_cast<int>(std::floor(local.y()));
  if (column >= 0 && column < width && row >= 0 && row < height) {
    chosen = label[static_cast<std::size_t>(row * width + column)];
  }
  for (std::size_t id = 0; chosen < 0 && id < sizes.size(); ++id) {
    if (sizes[id] == *std::max_element(sizes.begin(), sizes.end())) chosen = static_cast<int>(id);
  }
  std::vector<bool> region(free.size());
  for (std::size_t i = 0; i < region.size(); ++i) region[i] = chosen >= 0 && label[i] == chosen;
  return region;
}

// Even-odd crossing test over every ring; pixel centres never lie on traced edges.
bool Contains(const MultiPolygon& polygons, const Point2& p) {
  bool inside = false;
  ForEachEdge(polygons, [&](const Point2& a, const Point2& b) {
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y())) {
      inside = !inside;
    }
  });
  return inside;
}

Point2 PixelCentre(const GreyImage& image, const MapMetadata& map, int column, int row) {
  const Point2 local((column + 0.5) * map.resolution_m,
                     (image.height - row - 0.5) * map.resolution_m);
  return Point2(map.origin_x_m, map.origin_y_m) + Eigen::Rotation2Dd(map.origin_yaw_rad) * local;
}

std::size_t Count(const std::vector<bool>& region) {
  return static_cast<std::size_t>(std::count(region.begin(), region.end(), true));
}

// Valid output: ValidatePolygons accepts it, no ring passes through a vertex twice (pinches were
// split) and the area and the inside of every sampled pixel centre agree with the oracle.
void ExpectMatchesOracle(const GreyImage& image, const MapMetadata& map, const MultiPolygon& traced,
                         int pixel_stride = 1) {
  const std::vector<bool> region = ExpectedRegion(image, map);
  const double cell_area = map.resolution_m * map.resolution_m;
  EXPECT_NEAR(Area(traced), Count(region) * cell_area, 1e-3 * Count(region) * cell_area);
  const std::optional<InputError> invalid = ValidatePolygons(traced, "traced");
  EXPECT_FALSE(invalid.has_value()) << invalid->ToString();
  auto check_ring = [](const Ring& ring) {
    std::set<std::pair<double, double>> seen;
    for (const Point2& p : ring) EXPECT_TRUE(seen.emplace(p.x(), p.y()).second) << p.transpose();
  };
  for (const Polygon& polygon : traced) {
    check_ring(polygon.outer);
    EXPECT_GT(SignedArea(polygon.outer), 0.0);
    for (const Ring& hole : polygon.holes) {
      check_ring(hole);
      EXPECT_LT(SignedArea(hole), 0.0);
    }
  }
  for (int row = 0; row < image.height; row += pixel_stride) {
    for (int column = (row * 7) % pixel_stride; column < image.width; column += pixel_stride) {
      ASSERT_EQ(Contains(traced, PixelCentre(image, map, column, row)),
                region[static_cast<std::size_t>(row * image.width + column)])
          << "pixel " << column << ", " << row;
    }
  }
}

class RasterFloorPlanTest : public ::testing::Test {};

TEST_F(RasterFloorPlanTest, TracesFreeSquareInsideWallsAtItsMapPosition) {
  std::vector<std::string> rows(12, "############");
  for (int row = 1; row <= 10; ++row) rows[row] = "#..........#";
  const GreyImage image = ImageFromRows(rows);
  const MapMetadata map = Metadata(0.1, -0.6, -0.6);
  const Result<MultiPolygon> traced = TraceFreeSpace(image, map);
  ASSERT_TRUE(traced.ok()) << traced.error().ToString();
  ASSERT_EQ(traced->size(), 1u);
  EXPECT_TRUE(traced->front().holes.empty());
  EXPECT_EQ(traced->front().outer.size(), 4u);  // collinear edges merged
  EXPECT_NEAR(Area(*traced), 1.0, 0.01);
  const BoundingBox box = Bounds(*traced);
  EXPECT_NEAR(box.min.x(), -0.5, 1e-4);
  EXPECT_NEAR(box.min.y(), -0.5, 1e-4);
  EXPECT_NEAR(box.max.x(), 0.5, 1e-4);
  EXPECT_NEAR(box.max.y(), 0.5, 1e-4);
}

// 1 mm pixels 900 km from the origin: in metres the shoelace sum of a ring cancels to
// rounding, so the outer ring is told from the holes on the pixel lattice. (The hole itself
// may still be lost there: Normalize orients rings in metres.)
TEST_F(RasterFloorPlanTest, TinyPixelsFarFromTheOriginKeepTheirOuterRing) {
  std::vector<std::string> rows(6, "######");
  for (int row = 1; row <= 4; ++row) rows[row] = "#....#";
  rows[2] = "#.#..#";
  for (int shift = 0; shift < 8; ++shift) {  // in metres, most of these flip the sign
    const double origin = 9e5 + 0.377 * shift;
    const Result<MultiPolygon> traced =
        TraceFreeSpace(ImageFromRows(rows), Metadata(1e-3, origin, origin));
    ASSERT_TRUE(traced.ok()) << traced.error().ToString();
    ASSERT_EQ(traced->size(), 1u);
    const BoundingBox box = Bounds(*traced);
    EXPECT_NEAR(box.max.x() - box.min.x(), 0.004, 1e-5);
    EXPECT_NEAR(box.max.y() - box.min.y(), 0.004, 1e-5);
  }
}

TEST_F(RasterFloorPlanTest, ObstacleBlockBecomesOneHole) {
  std::vector<std::string> rows(12, "############");
  for (int row = 1; row <= 10; ++row)
    rows[row] = row == 5 || row == 6 ? "#....##....#" : "#..........#";
  const GreyImage image = ImageFromRows(rows);
  const MapMetadata map = Metadata(0.5, 10.0, 20.0);  // (0, 0) is off the map: largest region
  const Result<MultiPolygon> traced = TraceFreeSpace(image, map);
  ASSERT_TRUE(traced.ok()) << traced.error().ToString();
  ASSERT_EQ(traced->size(), 1u);
  ASSERT_EQ(traced->front().holes.size(), 1u);
  EXPECT_EQ(traced->front().holes.front().size(), 4u);
  EXPECT_NEAR(std::abs(SignedArea(traced->front().holes.front())), 4 * 0.25, 1e-6);
  EXPECT_NEAR(Area(*traced), 96 * 0.25, 1e-6);
  ExpectMatchesOracle(image, map, *traced);
}

TEST_F(RasterFloorPlanTest, DiagonalPinchesComeOutValid) {
  // The island at (2, 2) touches the wall at (3, 3) only diagonally, and so do the free
  // pixels (3, 2) and (2, 3): one region, its boundary pinched at one lattice corner.
  const GreyImage pinched = ImageFromRows({"#####", "#...#", "#.#.#", "#..##", "#####"});
  const MapMetadata map = Metadata(1.0);
  const Result<MultiPolygon> traced = TraceFreeSpace(pinched, map);
  ASSERT_TRUE(traced.ok()) << traced.error().ToString();
  EXPECT_NEAR(Area(*traced), 7.0, 1e-6);
  ExpectMatchesOracle(pinched, map, *traced);

  // Two islands touching diagonally inside one room.
  const GreyImage islands =
      ImageFromRows({"######", "#....#", "#.#..#", "#..#.#", "#....#", "######"});
  const Result<MultiPolygon> holes = TraceFreeSpace(islands, map);
  ASSERT_TRUE(holes.ok()) << holes.error().ToString();
  EXPECT_NEAR(Area(*holes), 14.0, 1e-6);
  ExpectMatchesOracle(islands, map, *holes);
}

TEST_F(RasterFloorPlanTest, RoomsTouchingDiagonallyAreSeparateRegions) {
  const GreyImage image = ImageFromRows({"#####", "#..##", "#..##", "###.#", "#####"});
  const Result<MultiPolygon> largest = TraceFreeSpace(image, Metadata(1.0, 10.0, 10.0));
  ASSERT_TRUE(largest.ok()) << largest.error().ToString();
  EXPECT_NEAR(Area(*largest), 4.0, 1e-6);
  // The map-frame point (0, 0) lies in the single free pixel at column 3, row 3.
  const Result<MultiPolygon> at_zero = TraceFreeSpace(image, Metadata(1.0, -3.5, -1.5));
  ASSERT_TRUE(at_zero.ok()) << at_zero.error().ToString();
  EXPECT_NEAR(Area(*at_zero), 1.0, 1e-6);
  EXPECT_TRUE(Contains(*at_zero, Point2(0.0, 0.0)));
}

TEST_F(RasterFloorPlanTest, MatchesOracleOnSeededRandomImages) {
  std::mt19937 random(20240611);
  for (int trial = 0; trial < 40; ++trial) {
    GreyImage image{3 + static_cast<int>(random() % 30), 3 + static_cast<int>(random() % 20), {}};
    std::bernoulli_distribution is_free(0.55 + 0.01 * (trial % 30));
    for (int i = 0; i < image.width * image.height; ++i) {
      image.pixels.push_back(is_free(random) ? 254 : (random() % 2 ? 205 : 0));
    }
    MapMetadata map = Metadata(0.05 * (1 + trial % 3), -0.3 * (trial % 5), 0.2 * (trial % 4));
    map.origin_yaw_rad = trial % 4 == 0 ? 0.3 * trial : 0.0;
    const Result<MultiPolygon> traced = TraceFreeSpace(image, map);
    if (std::count(image.pixels.begin(), image.pixels.end(), 254) == 0) continue;
    ASSERT_TRUE(traced.ok()) << traced.error().ToString();
    SCOPED_TRACE("trial " + std::to_string(trial));
    ExpectMatchesOracle(image, map, *traced);
  }
}

TEST_F(RasterFloorPlanTest, RotatesAboutTheOriginWhenYawIsSet) {
  std::vector<std::string> rows(12, "############");
  for (int row = 1; row <= 10; ++row) rows[row] = "#..........#";
  MapMetadata map = Metadata(0.1, 1.0, 2.0);
  map.origin_yaw_rad = std::numbers::pi / 2;
  const Result<MultiPolygon> traced = TraceFreeSpace(ImageFromRows(rows), map);
  ASSERT_TRUE(traced.ok()) << traced.error().ToString();
  const BoundingBox box = Bounds(*traced);
  EXPECT_NEAR(box.min.x(), 1.0 - 1.1, 1e-4);
  EXPECT_NEAR(box.max.x(), 1.0 - 0.1, 1e-4);
  EXPECT_NEAR(box.min.y(), 2.0 + 0.1, 1e-4);
  EXPECT_NEAR(box.max.y(), 2.0 + 1.1, 1e-4);
}

TEST_F(RasterFloorPlanTest, AppliesThresholdsNegateAndRawMode) {
  // 205 is unknown with the common free_thresh 0.196 but free with nav2_depot's 0.25.
  const GreyImage image = ImageFromRows({"#####", "#.??#", "#####"});
  MapMetadata map = Metadata(1.0);
  EXPECT_NEAR(Area(*TraceFreeSpace(image, map)), 1.0, 1e-6);
  map.free_thresh = 0.25;
  EXPECT_NEAR(Area(*TraceFreeSpace(image, map)), 3.0, 1e-6);

  GreyImage inverted = image;
  for (std::uint8_t& v : inverted.pixels) v = static_cast<std::uint8_t>(255 - v);
  map.negate = true;
  EXPECT_NEAR(Area(*TraceFreeSpace(inverted, map)), 3.0, 1e-6);

  map = Metadata(1.0);
  map.mode = MapMetadata::Mode::kRaw;  // the value is the cell: 0 free, 100 occupied
  const GreyImage raw{4, 1, {0, 0, 100, 0}};
  EXPECT_NEAR(Area(*TraceFreeSpace(raw, map)), 2.0, 1e-6);
}

TEST_F(RasterFloorPlanTest, RejectsMapsWithoutFreeSpaceOrTooManyVertices) {
  const Result<MultiPolygon> walls = TraceFreeSpace(ImageFromRows({"###", "#?#"}), Metadata(1.0));
  ASSERT_FALSE(walls.ok());
  EXPECT_EQ(walls.error().field, "image");
  EXPECT_NE(walls.error().message.find("no free pixel"), std::string::npos);

  // A free 320 x 320 field with a wall pixel at every odd row and column: 4 vertices each.
  GreyImage dotted{320, 320, std::vector<std::uint8_t>(320 * 320, 254)};
  for (int row = 1; row < 320; row += 2) {
    for (int column = 1; column < 320; column += 2) dotted.pixels[row * 320 + column] = 0;
  }
  const Result<MultiPolygon> dense = TraceFreeSpace(dotted, Metadata(0.05));
  ASSERT_FALSE(dense.ok());
  EXPECT_EQ(dense.error().field, "image");
  EXPECT_NE(dense.error().message.find("vertices, more than the limit of 100000"),
            std::string::npos)
      << dense.error().message;

  EXPECT_EQ(TraceFreeSpace(dotted, Metadata(0.0)).error().field, "resolution");
  // Finer than the polygons' 10 µm could hold (a fuzzed 0.5 nm once left no outer ring).
  EXPECT_EQ(TraceFreeSpace(dotted, Metadata(5e-10, -1.0, -2.0)).error().field, "resolution");
  // Coordinates near 1e300 once crashed the polygon clean-up; they are refused before it.
  const GreyImage free_square{3, 3, std::vector<std::uint8_t>(9, 254)};
  ASSERT_TRUE(TraceFreeSpace(free_square, Metadata(1000.0)).ok());
  EXPECT_EQ(TraceFreeSpace(free_square, Metadata(1e300)).error().field, "resolution");
  EXPECT_EQ(TraceFreeSpace(free_square, Metadata(0.05, -1e300)).error().field, "origin");
  EXPECT_EQ(TraceFreeSpace(GreyImage{2, 2, {254}}, Metadata(1.0)).error().field, "image");
  const std::vector<std::uint8_t> garbage = {'G', 'I', 'F', '8'};
  EXPECT_EQ(ParseRasterFloorPlan(garbage, Metadata(1.0)).error().field, "image");
}

TEST_F(RasterFloorPlanTest, ParsesPgmBytes) {
  const std::string header = "P5\n# test\n3 3\n255\n";
  std::vector<std::uint8_t> bytes(header.begin(), header.end());
  bytes.insert(bytes.end(), {254, 254, 0, 254, 0, 0, 0, 0, 0});
  const Result<MultiPolygon> traced = ParseRasterFloorPlan(bytes, Metadata(0.5));
  ASSERT_TRUE(traced.ok()) << traced.error().ToString();
  EXPECT_NEAR(Area(*traced), 3 * 0.25, 1e-6);
  EXPECT_TRUE(Contains(*traced, Point2(0.25, 1.25)));  // pixel (0, 1), above the wall row
}

// Every map_server map shipped in the shared data traces to its chosen region.
TEST_F(RasterFloorPlanTest, TracesEveryRealMapServerMap) {
  int maps = 0;
  for (const auto& folder : std::filesystem::directory_iterator(testing::SharedPath("data/maps"))) {
    for (const auto& entry : std::filesystem::directory_iterator(folder.path())) {
      if (entry.path().extension() != ".yaml") continue;
      const std::string relative =
          "data/maps/" + folder.path().filename().string() + "/" + entry.path().filename().string();
      SCOPED_TRACE(relative);
      const Result<MapMetadata> map = ParseMapYaml(testing::ReadSharedFile(relative));
      ASSERT_TRUE(map.ok()) << map.error().ToString();
      const Result<GreyImage> image = DecodeGreyImage(
          ReadSharedBytes("data/maps/" + folder.path().filename().string() + "/" + map->image));
      ASSERT_TRUE(image.ok()) << image.error().ToString();
      const Result<MultiPolygon> traced = TraceFreeSpace(*image, *map);
      ASSERT_TRUE(traced.ok()) << traced.error().ToString();
      ASSERT_FALSE(traced->empty());
      ExpectMatchesOracle(*image, *map, *traced, 37);
      ++maps;
    }
  }
  EXPECT_GE(maps, 5);
}

// The ipa room-segmentation PNGs at 0.05 m, origin (0, 0), with map_server's default
// thresholds and with the package's own rule (grey >= 250 free).
TEST_F(RasterFloorPlanTest, TracesIpaRoomSegmentationPngs) {
  for (const std::string name :
       {"Freiburg79_scan", "lab_b_scan", "lab_f_scan", "office_a", "office_d", "office_g"}) {
    SCOPED_TRACE(name);
    const Result<GreyImage> image = DecodeGreyImage(ReadSharedBytes(
        "data/room_segmentation/ipa_room_segmentation/" + name + "/" + name + ".png"));
    ASSERT_TRUE(image.ok()) << image.error().ToString();
    for (double free_thresh : {0.196, 0.02}) {
      MapMetadata map = Metadata(0.05);
      map.free_thresh = free_thresh;
      const Result<MultiPolygon> traced = TraceFreeSpace(*image, map);
      ASSERT_TRUE(traced.ok()) << traced.error().ToString();
      ASSERT_FALSE(traced->empty());
      ExpectMatchesOracle(*image, map, *traced, 53);
    }
  }
}

}  // namespace
}  // namespace sceam
