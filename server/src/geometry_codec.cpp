#include "sceam/server/geometry_codec.hpp"

namespace sceam::server {
namespace {

nlohmann::json EncodeRing(const Ring& ring) {
  nlohmann::json coordinates = nlohmann::json::array();
  for (const Point2& point : ring) coordinates.push_back(EncodePoint(point));
  if (!ring.empty()) coordinates.push_back(EncodePoint(ring.front()));
  return coordinates;
}

Ring DecodeRing(const nlohmann::json& coordinates) {
  Ring ring;
  ring.reserve(coordinates.size());
  for (const auto& point : coordinates)
    ring.emplace_back(point[0].get<double>(), point[1].get<double>());
  if (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
  return ring;
}

}  // namespace

nlohmann::json EncodePose(const Pose2& pose) {
  return {{"x", pose.x}, {"y", pose.y}, {"theta", pose.theta}};
}

Pose2 DecodePose(const JsonReader& reader) {
  reader.OnlyKeys({"x", "y", "theta"});
  return {reader.Required("x").Number(), reader.Required("y").Number(),
          reader.Required("theta").Number()};
}

nlohmann::json EncodePoint(const Point2& point) { return {point.x(), point.y()}; }

nlohmann::json EncodeBounds(const BoundingBox& box) {
  return {{"min", EncodePoint(box.min)}, {"max", EncodePoint(box.max)}};
}

nlohmann::json EncodeMultiPolygon(const MultiPolygon& polygons) {
  nlohmann::json coordinates = nlohmann::json::array();
  for (const Polygon& polygon : polygons) {
    nlohmann::json rings = nlohmann::json::array({EncodeRing(polygon.outer)});
    for (const Ring& hole : polygon.holes) rings.push_back(EncodeRing(hole));
    coordinates.push_back(std::move(rings));
  }
  return {{"type", "MultiPolygon"}, {"coordinates", std::move(coordinates)}};
}

MultiPolygon DecodeMultiPolygon(const nlohmann::json& geometry) {
  MultiPolygon polygons;
  for (const auto& rings : geometry.at("coordinates")) {
    Polygon polygon;
    polygon.outer = DecodeRing(rings.at(0));
    for (std::size_t i = 1; i < rings.size(); ++i) polygon.holes.push_back(DecodeRing(rings[i]));
    polygons.push_back(std::move(polygon));
  }
  return polygons;
}

}  // namespace sceam::server
