#include "sceam/server/geometry_codec.hpp"

#include <cmath>

#include "sceam/server/api_error.hpp"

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
  const JsonReader theta = reader.Required("theta");
  const Pose2 pose{reader.Required("x").Number(), reader.Required("y").Number(), theta.Number()};
  // Unwrapped odometry may count many turns; the bound keeps the heading's precision far
  // below a microradian (near 1e16 rad the spacing of doubles exceeds a whole turn).
  constexpr double kMaxThetaRad = 1e6;
  if (!(std::abs(pose.theta) <= kMaxThetaRad)) {
    throw ApiError::Unprocessable(theta.path(), "|theta| must not exceed 1e6 rad");
  }
  return pose;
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
