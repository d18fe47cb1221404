#include "sceam/simulation/house_generator.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "sceam/polygon/polygon_ops.hpp"
#include "sceam/simulation/room_partition.hpp"
#include "sceam/simulation/seeded_uniform.hpp"

namespace sceam {
namespace {

// Attempts at a connected layout before giving up on the adjacency (never seen to need more
// than a few; each attempt continues the same random stream, so the result is still seeded).
constexpr int kMaxAttempts = 100;

Ring BoxRing(const BoundingBox& box) {
  return {box.min, {box.max.x(), box.min.y()}, box.max, {box.min.x(), box.max.y()}};
}

double Round4(double value) { return std::round(value * 1e4) / 1e4; }

// Drops vertices on a straight line through their neighbours (Clipper keeps some), and
// rounds to 0.1 mm, the precision the JSON output keeps.
Ring Cleaned(const Ring& ring) {
  Ring out = ring;
  bool changed = true;
  while (changed && out.size() > 3) {
    changed = false;
    for (std::size_t i = 0; i < out.size() && out.size() > 3; ++i) {
      const Point2& prev = out[(i + out.size() - 1) % out.size()];
      const Point2& next = out[(i + 1) % out.size()];
      const Point2 a = out[i] - prev, b = next - out[i];
      if (std::abs(a.x() * b.y() - a.y() * b.x()) < 1e-9) {
        out.erase(out.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
      }
    }
  }
  for (Point2& point : out) point = {Round4(point.x()), Round4(point.y())};
  return out;
}

int Find(std::vector<int>& parent, int a) {
  while (parent[a] != a) a = parent[a] = parent[parent[a]];
  return a;
}

std::vector<BoundingBox> Layout(const HouseOptions& options, SeededUniform& random,
                                GeneratedHouse& house) {
  const double area =
      options.rooms * random.Between(options.room_area_min_m2, options.room_area_max_m2);
  const double aspect = random.Between(1.2, 1.8);
  const double width = QuantizeLayout(std::sqrt(area * aspect));
  const double height = QuantizeLayout(area / width);
  house.footprint = {width, height};
  const double side = options.min_room_side_m;
  const double corridor =
      QuantizeLayout(random.Between(options.corridor_min_m, options.corridor_max_m));
  house.corridor_room = -1;
  if (!options.corridor || options.rooms < 4 || height - corridor < 2.0 * side) {
    return PartitionRooms({{0.0, 0.0}, {width, height}}, options.rooms, side, random);
  }
  const double free_height = height - corridor;
  const double low =
      std::clamp(QuantizeLayout(random.Between(0.4, 0.6) * free_height), side, free_height - side);
  const int below = std::clamp(static_cast<int>(std::lround(options.rooms * low / free_height)), 1,
                               options.rooms - 1);
  std::vector<BoundingBox> rooms = PartitionRooms({{0.0, 0.0}, {width, low}}, below, side, random);
  house.corridor_room = static_cast<int>(rooms.size());
  rooms.push_back({{0.0, low}, {width, QuantizeLayout(low + corridor)}});
  const std::vector<BoundingBox> above =
      PartitionRooms({{0.0, QuantizeLayout(low + corridor)}, {width, height}},
                     options.rooms - below, side, random);
  rooms.insert(rooms.end(), above.begin(), above.end());
  return rooms;
}

// A spanning tree of the shared walls in random order, plus a few loop-closing ones; empty
// when the rooms are not connected.
std::vector<SharedWall> DoorWalls(const std::vector<BoundingBox>& rooms,
                                  const std::vector<SharedWall>& walls, int extra,
                                  SeededUniform& random) {
  std::vector<std::size_t> order(walls.size());
  std::iota(order.begin(), order.end(), 0);
  random.Shuffle(order);
  std::vector<int> parent(rooms.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<SharedWall> tree, rest;
  for (std::size_t k : order) {
    const int a = Find(parent, walls[k].room_a), b = Find(parent, walls[k].room_b);
    if (a != b) {
      parent[a] = b;
      tree.push_back(walls[k]);
    } else {
      rest.push_back(walls[k]);
    }
  }
  if (tree.size() + 1 != rooms.size()) return {};
  for (int i = 0; i < extra && i < static_cast<int>(rest.size()); ++i) tree.push_back(rest[i]);
  return tree;
}

void AddPillars(const HouseOptions& options, SeededUniform& random, GeneratedHouse& house) {
  const double half_wall = options.wall_m / 2.0;
  for (int k = 0; k < options.pillars; ++k) {
    const int room = random.Integer(0, static_cast<int>(house.rooms.size()) - 1);
    const BoundingBox& box = house.rooms[room];
    const double side = std::round(random.Between(0.3, 0.5) * 20.0) / 20.0;
    // At least 1 m of floor on every side, so that a pillar never closes a passage.
    const double margin = half_wall + 1.0 + side / 2.0;
    const double x = random.Between(box.min.x() + margin, box.max.x() - margin);
    const double y = random.Between(box.min.y() + margin, box.max.y() - margin);
    if (room == house.corridor_room || box.Width() * box.Height() < 16.0 ||
        box.Width() < 2.0 * margin || box.Height() < 2.0 * margin) {
      continue;
    }
    const Point2 centre(QuantizeLayout(x), QuantizeLayout(y));
    const bool crowded = std::any_of(house.pillars.begin(), house.pillars.end(), [&](auto& other) {
      return ((other.min + other.max) / 2.0 - centre).norm() < 2.0;
    });
    if (crowded) continue;
    house.pillars.push_back(
        {centre - Point2::Constant(side / 2), centre + Point2::Constant(side / 2)});
    Ring hole = BoxRing(house.pillars.back());
    std::reverse(hole.begin(), hole.end());  // holes run clockwise
    house.free_space.front().holes.push_back(Cleaned(hole));
  }
}

}  // namespace

GeneratedHouse GenerateHouse(const HouseOptions& options) {
  SeededUniform random(options.seed);
  GeneratedHouse house;
  const double half_wall = options.wall_m / 2.0;
  const double door_span = options.door_max_m + 2.0 * options.door_margin_m + options.wall_m;
  std::vector<SharedWall> door_walls;
  for (int attempt = 0; attempt < kMaxAttempts && door_walls.empty(); ++attempt) {
    house.rooms = Layout(options, random, house);
    const int extra = random.Integer(0, options.extra_doors_max);
    door_walls = DoorWalls(house.rooms, SharedWalls(house.rooms, door_span), extra, random);
    if (house.rooms.size() == 1) break;
  }
  MultiPolygon shapes;
  for (const BoundingBox& room : house.rooms) {
    shapes.push_back(
        {BoxRing({room.min + Point2::Constant(half_wall), room.max - Point2::Constant(half_wall)}),
         {}});
  }
  for (const SharedWall& wall : door_walls) {
    HouseDoor door{wall.room_a, wall.room_b, wall.vertical, wall.coordinate, 0.0, 0.0};
    door.width_m = std::round(random.Between(options.door_min_m, options.door_max_m) * 20.0) / 20.0;
    const double first = wall.low + half_wall + options.door_margin_m;
    const double last = wall.high - half_wall - options.door_margin_m - door.width_m;
    door.start = std::clamp(QuantizeLayout(first + random.Next() * std::max(0.0, last - first)),
                            first, std::max(first, last));
    const double reach = half_wall + 0.05;  // overlaps both rooms so that the union merges
    const BoundingBox opening =
        wall.vertical ? BoundingBox{{wall.coordinate - reach, door.start},
                                    {wall.coordinate + reach, door.start + door.width_m}}
                      : BoundingBox{{door.start, wall.coordinate - reach},
                                    {door.start + door.width_m, wall.coordinate + reach}};
    shapes.push_back({BoxRing(opening), {}});
    house.doors.push_back(door);
  }
  house.free_space = Normalize(shapes);
  for (Polygon& polygon : house.free_space) {
    polygon.outer = Cleaned(polygon.outer);
    for (Ring& hole : polygon.holes) hole = Cleaned(hole);
  }
  if (!house.free_space.empty()) AddPillars(options, random, house);
  return house;
}

}  // namespace sceam
