// Floor plans arrive as text; nlohmann-json stays inside this file.
#include "sceam/io/floor_plan_json.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <optional>

#include "sceam/polygon/polygon_validation.hpp"

namespace sceam {
namespace {

using Json = nlohmann::json;

InputError Error(std::string field, std::string message) {
  return InputError{std::move(field), std::move(message)};
}

std::string Member(const std::string& field, const std::string& name) {
  return field.empty() ? name : field + "." + name;
}

Result<Point2> ParsePoint(const Json& value, const std::string& field) {
  if (!value.is_array() || value.size() < 2 || !value[0].is_number() || !value[1].is_number()) {
    return Error(field, "expected a point [x, y] of two numbers");
  }
  const Point2 point(value[0].get<double>(), value[1].get<double>());
  if (!std::isfinite(point.x()) || !std::isfinite(point.y())) {
    return Error(field, "coordinates must be finite");
  }
  return point;
}

Result<Ring> ParseRing(const Json& value, const std::string& field) {
  if (!value.is_array()) return Error(field, "expected an array of points");
  if (value.size() > kMaxPlanVertices) {
    return Error(field, "has " + std::to_string(value.size()) + " vertices, more than " +
                            std::to_string(kMaxPlanVertices));
  }
  Ring ring;
  ring.reserve(value.size());
  for (std::size_t i = 0; i < value.size(); ++i) {
    Result<Point2> point = ParsePoint(value[i], field + "[" + std::to_string(i) + "]");
    if (!point) return point.error();
    ring.push_back(*point);
  }
  return WithoutRepeatedVertices(ring);
}

Result<Polygon> ParseRings(const Json& rings, const std::string& field) {
  if (!rings.is_array() || rings.empty())
    return Error(field, "expected a non-empty array of rings");
  Polygon polygon;
  for (std::size_t i = 0; i < rings.size(); ++i) {
    Result<Ring> ring = ParseRing(rings[i], field + "[" + std::to_string(i) + "]");
    if (!ring) return ring.error();
    (i == 0 ? polygon.outer : polygon.holes.emplace_back()) = std::move(ring).value();
  }
  return polygon;
}

Result<MultiPolygon> ParseOuterAndHoles(const Json& plan) {
  Result<Ring> outer = ParseRing(plan["outer"], "outer");
  if (!outer) return outer.error();
  Polygon polygon{std::move(outer).value(), {}};
  if (plan.contains("holes") && !plan["holes"].is_null()) {
    const Json& holes = plan["holes"];
    if (!holes.is_array()) return Error("holes", "expected an array of rings");
    for (std::size_t i = 0; i < holes.size(); ++i) {
      Result<Ring> hole = ParseRing(holes[i], "holes[" + std::to_string(i) + "]");
      if (!hole) return hole.error();
      polygon.holes.push_back(std::move(hole).value());
    }
  }
  return MultiPolygon{std::move(polygon)};
}

Result<MultiPolygon> ParseGeoJsonGeometry(const Json& geometry, const std::string& field) {
  if (!geometry.is_object() || !geometry.contains("type") || !geometry["type"].is_string()) {
    return Error(Member(field, "type"), "expected a GeoJSON geometry with a type");
  }
  const std::string type = geometry["type"].get<std::string>();
  if (!geometry.contains("coordinates")) return Error(Member(field, "coordinates"), "missing");
  const Json& coordinates = geometry["coordinates"];
  if (type == "Polygon") {
    Result<Polygon> polygon = ParseRings(coordinates, Member(field, "coordinates"));
    if (!polygon) return polygon.error();
    return MultiPolygon{std::move(polygon).value()};
  }
  if (type == "MultiPolygon") {
    if (!coordinates.is_array() || coordinates.empty()) {
      return Error(Member(field, "coordinates"), "expected a non-empty array of polygons");
    }
    MultiPolygon polygons;
    for (std::size_t i = 0; i < coordinates.size(); ++i) {
      Result<Polygon> polygon =
          ParseRings(coordinates[i], Member(field, "coordinates[" + std::to_string(i) + "]"));
      if (!polygon) return polygon.error();
      polygons.push_back(std::move(polygon).value());
    }
    return polygons;
  }
  return Error(Member(field, "type"), "'" + type + "' is not a Polygon or MultiPolygon");
}

Result<std::vector<RoomAnnotation>> ParseHouseExpoRooms(const Json& plan) {
  std::vector<RoomAnnotation> rooms;
  if (!plan.contains("room_category")) return rooms;
  const Json& categories = plan["room_category"];
  if (!categories.is_object()) return Error("room_category", "expected an object");
  for (const auto& [category, boxes] : categories.items()) {
    const std::string field = "room_category." + category;
    if (!boxes.is_array()) return Error(field, "expected an array of boxes");
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      const Json& box = boxes[i];
      const std::string box_field = field + "[" + std::to_string(i) + "]";
      if (!box.is_array() || box.size() != 4) {
        return Error(box_field, "expected [x_min, y_min, x_max, y_max]");
      }
      double values[4];
      for (int k = 0; k < 4; ++k) {
        if (!box[k].is_number() || !std::isfinite(box[k].get<double>())) {
          return Error(box_field, "expected four finite numbers");
        }
        values[k] = box[k].get<double>();
      }
      rooms.push_back({category, BoundingBox{{values[0], values[1]}, {values[2], values[3]}}});
    }
  }
  return rooms;
}

Result<FloorPlan> ParsePlanObject(const Json& plan) {
  FloorPlan floor_plan;
  Result<MultiPolygon> regions = Error("", "");
  if (plan.contains("outer")) {
    regions = ParseOuterAndHoles(plan);
  } else if (plan.contains("verts")) {
    Result<Ring> outer = ParseRing(plan["verts"], "verts");
    if (!outer) return outer.error();
    regions = MultiPolygon{Polygon{std::move(outer).value(), {}}};
    Result<std::vector<RoomAnnotation>> rooms = ParseHouseExpoRooms(plan);
    if (!rooms) return rooms.error();
    floor_plan.rooms = std::move(rooms).value();
  } else if (plan.contains("type") && plan["type"] == "Feature") {
    if (!plan.contains("geometry")) return Error("geometry", "a Feature needs a geometry");
    regions = ParseGeoJsonGeometry(plan["geometry"], "geometry");
  } else if (plan.contains("type")) {
    regions = ParseGeoJsonGeometry(plan, "");
  } else {
    return Error("",
                 "expected \"outer\" (+\"holes\"), HouseExpo \"verts\", or a GeoJSON "
                 "Polygon, MultiPolygon or Feature");
  }
  if (!regions) return regions.error();
  if (std::optional<InputError> invalid = ValidatePolygons(*regions, "")) return *invalid;
  floor_plan.regions = std::move(regions).value();
  OrientRings(floor_plan.regions);
  return floor_plan;
}

}  // namespace

Result<FloorPlan> ParseFloorPlanJson(std::string_view text) {
  Json plan = Json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (plan.is_discarded()) return Error("", "not valid JSON");
  if (!plan.is_object()) return Error("", "expected a JSON object");
  return ParsePlanObject(plan);
}

}  // namespace sceam
