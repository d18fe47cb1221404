#include "house_json.hpp"

#include <cmath>

#include "sceam/geometry/polygon.hpp"

namespace sceam::sim {
namespace {

double Round(double value, double scale) { return std::round(value * scale) / scale; }

nlohmann::json RingJson(const Ring& ring) {
  nlohmann::json points = nlohmann::json::array();
  for (const Point2& point : ring) points.push_back({Round(point.x(), 1e4), Round(point.y(), 1e4)});
  return points;
}

nlohmann::json BoxJson(const BoundingBox& box) {
  return {Round(box.min.x(), 1e3), Round(box.min.y(), 1e3), Round(box.max.x(), 1e3),
          Round(box.max.y(), 1e3)};
}

}  // namespace

nlohmann::json HouseToJson(const GeneratedHouse& house, const HouseOptions& options) {
  nlohmann::json holes = nlohmann::json::array();
  nlohmann::json outer = nlohmann::json::array();
  if (!house.free_space.empty()) {
    outer = RingJson(house.free_space.front().outer);
    for (const Ring& hole : house.free_space.front().holes) holes.push_back(RingJson(hole));
  }
  nlohmann::json rooms = nlohmann::json::array(), centres = nlohmann::json::array();
  for (const BoundingBox& room : house.rooms) {
    rooms.push_back(BoxJson(room));
    const Point2 centre = (room.min + room.max) / 2.0;
    centres.push_back({Round(centre.x(), 1e3), Round(centre.y(), 1e3)});
  }
  nlohmann::json doors = nlohmann::json::array();
  for (const HouseDoor& door : house.doors) {
    doors.push_back({door.room_a, door.room_b, door.vertical ? "x" : "y",
                     Round(door.coordinate, 1e3), Round(door.start, 1e3),
                     Round(door.width_m, 1e3)});
  }
  nlohmann::json pillars = nlohmann::json::array();
  for (const BoundingBox& pillar : house.pillars) pillars.push_back(BoxJson(pillar));
  return {{"outer", outer},
          {"holes", holes},
          {"meta",
           {{"generator", "sceam-sim make-house"},
            {"seed", options.seed},
            {"footprint", {house.footprint.x(), house.footprint.y()}},
            {"rooms", rooms},
            {"room_centres", centres},
            {"corridor", house.corridor_room >= 0 ? nlohmann::json(house.corridor_room)
                                                  : nlohmann::json(nullptr)},
            {"doors", doors},
            {"pillars", pillars},
            {"wall", options.wall_m},
            {"door", {options.door_min_m, options.door_max_m}},
            {"area_m2", Round(Area(house.free_space), 1e3)}}}};
}

std::optional<std::vector<BoundingBox>> MetaRoomBoxes(std::string_view plan_json) {
  const nlohmann::json plan = nlohmann::json::parse(plan_json, nullptr, false);
  if (!plan.is_object() || !plan.contains("meta") || !plan["meta"].is_object()) return std::nullopt;
  const nlohmann::json& rooms = plan["meta"].value("rooms", nlohmann::json());
  if (!rooms.is_array()) return std::nullopt;
  std::vector<BoundingBox> boxes;
  for (const nlohmann::json& room : rooms) {
    if (!room.is_array() || room.size() != 4) return std::nullopt;
    for (const nlohmann::json& value : room) {
      if (!value.is_number()) return std::nullopt;
    }
    boxes.push_back({{room[0].get<double>(), room[1].get<double>()},
                     {room[2].get<double>(), room[3].get<double>()}});
  }
  return boxes;
}

}  // namespace sceam::sim
