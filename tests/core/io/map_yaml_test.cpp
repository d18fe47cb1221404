#include "sceam/io/map_yaml.hpp"

#include <gtest/gtest.h>

#include <string>

namespace sceam {
namespace {

class MapYamlTest : public ::testing::Test {};

TEST_F(MapYamlTest, ParsesMapSaverOutput) {
  // turtlebot3_world/map.yaml verbatim, ending with an empty line.
  const Result<MapMetadata> map = ParseMapYaml(
      "image: map.pgm\nresolution: 0.050000\norigin: [-10.000000, -10.000000, 0.000000]\n"
      "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n\n");
  ASSERT_TRUE(map.ok()) << map.error().ToString();
  EXPECT_EQ(map->image, "map.pgm");
  EXPECT_DOUBLE_EQ(map->resolution_m, 0.05);
  EXPECT_DOUBLE_EQ(map->origin_x_m, -10.0);
  EXPECT_DOUBLE_EQ(map->origin_y_m, -10.0);
  EXPECT_DOUBLE_EQ(map->origin_yaw_rad, 0.0);
  EXPECT_FALSE(map->negate);
  EXPECT_DOUBLE_EQ(map->occupied_thresh, 0.65);
  EXPECT_DOUBLE_EQ(map->free_thresh, 0.196);
  EXPECT_EQ(map->mode, MapMetadata::Mode::kTrinary);
}

TEST_F(MapYamlTest, IgnoresTrailingCommentOnOriginLine) {
  // UMA_236_237.yaml verbatim.
  const Result<MapMetadata> map = ParseMapYaml(
      "image: UMA_236_237.pgm\nresolution: 0.050000\n"
      "origin: [-4.0, -4.0, 0.000000]   #The 2-D pose of the lower-left pixel in the map\n"
      "occupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: 0\n");
  ASSERT_TRUE(map.ok()) << map.error().ToString();
  EXPECT_DOUBLE_EQ(map->origin_x_m, -4.0);
  EXPECT_DOUBLE_EQ(map->origin_y_m, -4.0);
}

TEST_F(MapYamlTest, AppliesDefaultsForOptionalKeys) {
  const Result<MapMetadata> map = ParseMapYaml("image: a.png\nresolution: 1\norigin: [0, 0, 0]");
  ASSERT_TRUE(map.ok()) << map.error().ToString();
  EXPECT_FALSE(map->negate);
  EXPECT_DOUBLE_EQ(map->occupied_thresh, 0.65);
  EXPECT_DOUBLE_EQ(map->free_thresh, 0.196);
  EXPECT_EQ(map->mode, MapMetadata::Mode::kTrinary);
}

TEST_F(MapYamlTest, AcceptsQuotesCommentsUnknownKeysAndCrlf) {
  const Result<MapMetadata> map = ParseMapYaml(
      "---\r\n# a map\r\n\r\nimage: \"floor #2.pgm\"  # quoted, with a hash\r\n"
      "mode: 'scale'\r\nresolution: +2.5e-2\r\norigin: [ 1.5 ,-2,0.25 ]\r\nnegate: 1\r\n"
      "free_thresh: 0\r\noccupied_thresh: 1\r\nextra:\r\n  nested: [1, 2]\r\nextra2: x\r\n");
  ASSERT_TRUE(map.ok()) << map.error().ToString();
  EXPECT_EQ(map->image, "floor #2.pgm");
  EXPECT_EQ(map->mode, MapMetadata::Mode::kScale);
  EXPECT_DOUBLE_EQ(map->resolution_m, 0.025);
  EXPECT_DOUBLE_EQ(map->origin_x_m, 1.5);
  EXPECT_DOUBLE_EQ(map->origin_y_m, -2.0);
  EXPECT_DOUBLE_EQ(map->origin_yaw_rad, 0.25);
  EXPECT_TRUE(map->negate);
  EXPECT_DOUBLE_EQ(map->free_thresh, 0.0);
  EXPECT_DOUBLE_EQ(map->occupied_thresh, 1.0);

  const Result<MapMetadata> raw =
      ParseMapYaml("image: 'm.pgm'\nmode: raw\nresolution: 0.1\norigin: [0.0, 0.0, 0]\n");
  ASSERT_TRUE(raw.ok()) << raw.error().ToString();
  EXPECT_EQ(raw->image, "m.pgm");
  EXPECT_EQ(raw->mode, MapMetadata::Mode::kRaw);
}

struct BadYaml {
  std::string replace_line;  // replaces the key's line in a valid file; empty = drop it
  std::string key;           // the key the valid line starts with
  std::string field;         // expected InputError::field
  std::string words;         // expected in the message
};

TEST_F(MapYamlTest, RejectsBadValuesNamingTheKey) {
  const std::vector<BadYaml> cases = {
      {"", "resolution", "resolution", "is missing"},
      {"resolution: 0", "resolution", "resolution", "'0' is not a positive finite number"},
      {"resolution: -0.05", "resolution", "resolution", "positive"},
      {"resolution: nan", "resolution", "resolution", "positive"},
      {"resolution: inf", "resolution", "resolution", "positive"},
      {"resolution: five", "resolution", "resolution", "positive"},
      {"", "origin", "origin", "is missing"},
      {"origin: [1, 2]", "origin", "origin", "'[1, 2]' is not a list [x, y, yaw]"},
      {"origin: [1, 2, 3, 4]", "origin", "origin", "three finite numbers"},
      {"origin: [a, 2, 3]", "origin", "origin", "three finite numbers"},
      {"origin: [1, , 3]", "origin", "origin", "three finite numbers"},
      {"origin: [1, 2, nan]", "origin", "origin", "three finite numbers"},
      {"origin: 1, 2, 3", "origin", "origin", "three finite numbers"},
      {"origin:", "origin", "origin", "three finite numbers"},
      {"occupied_thresh: 1.5", "occupied_thresh", "occupied_thresh", "not a number in [0, 1]"},
      {"free_thresh: -0.1", "free_thresh", "free_thresh", "not a number in [0, 1]"},
      {"free_thresh: 0.7", "free_thresh", "free_thresh", "must be below occupied_thresh"},
      {"free_thresh: 0.65", "free_thresh", "free_thresh", "must be below occupied_thresh"},
      {"negate: 2", "negate", "negate", "'2' is neither 0 nor 1"},
      {"negate: yes", "negate", "negate", "neither 0 nor 1"},
      {"mode: binary", "mode", "mode", "'binary' is not one of trinary, scale, raw"},
      {"", "image", "image", "is missing"},
      {"image: ''", "image", "image", "is not an image name"},
      {"image: a.pgm\nimage: b.pgm", "image", "image", "is given twice (line 2)"},
      {"just some words", "negate", "yaml", "line 5 'just some words' is not a 'key: value'"},
  };
  const std::vector<std::pair<std::string, std::string>> valid = {
      {"image", "image: map.pgm"},     {"resolution", "resolution: 0.05"},
      {"origin", "origin: [0, 0, 0]"}, {"occupied_thresh", "occupied_thresh: 0.65"},
      {"negate", "negate: 0"},         {"free_thresh", "free_thresh: 0.196"},
      {"mode", "mode: trinary"}};
  for (const BadYaml& bad : cases) {
    std::string text;
    for (const auto& [key, line] : valid) {
      const std::string& chosen = key == bad.key ? bad.replace_line : line;
      if (!chosen.empty()) text += chosen + "\n";
    }
    const Result<MapMetadata> map = ParseMapYaml(text);
    ASSERT_FALSE(map.ok()) << text;
    EXPECT_EQ(map.error().field, bad.field) << text;
    EXPECT_NE(map.error().message.find(bad.words), std::string::npos)
        << text << " -> " << map.error().message;
  }
}

}  // namespace
}  // namespace sceam
