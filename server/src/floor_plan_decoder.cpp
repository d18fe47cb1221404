#include "sceam/server/floor_plan_decoder.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <string_view>

#include "sceam/geometry/polygon_containment.hpp"
#include "sceam/io/floor_plan_json.hpp"
#include "sceam/io/map_yaml.hpp"
#include "sceam/io/raster_floor_plan.hpp"
#include "sceam/server/api_error.hpp"
#include "sceam/server/base64.hpp"
#include "sceam/server/json_reader.hpp"

namespace sceam::server {
namespace {

std::span<const std::uint8_t> Bytes(std::string_view text) {
  return {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()};
}

// Where a plan may lie and how long its boundary may be: the depth stage densifies the
// boundary every few centimetres, so a kilometres-long one would take gigabytes. The
// coordinate bound is the one poses of scans have.
constexpr double kMaxPlanCoordinateM = 10'000.0;
constexpr double kMaxPlanBoundaryM = 100'000.0;

// Field names as core's ValidatePolygons writes them.
std::string RingField(const MultiPolygon& regions, std::size_t polygon, const std::string& ring) {
  return regions.size() == 1 ? ring : "polygons[" + std::to_string(polygon) + "]." + ring;
}

double DistanceToSegment(const Point2& p, const Point2& a, const Point2& b) {
  const Point2 ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

bool OnRing(const Point2& p, const Ring& ring) {
  const double tolerance = 1e-9 * std::max(1.0, p.cwiseAbs().maxCoeff());
  for (std::size_t i = 0; i < ring.size(); ++i) {
    if (DistanceToSegment(p, ring[i], ring[(i + 1) % ring.size()]) <= tolerance) return true;
  }
  return false;
}

// What core's validation leaves to us: a plan within the bounds above, and holes inside
// their outer ring (a hole outside would be subtracted from an area it is not part of).
// `extent_field` names the field at fault for a plan too large as a whole, and
// `coordinate_field`, when not empty, for a vertex too far out (a traced raster's vertices
// come from its origin and resolution, not from the request).
void CheckPlanExtent(const MultiPolygon& regions, const std::string& extent_field,
                     const std::string& coordinate_field = "") {
  for (std::size_t k = 0; k < regions.size(); ++k) {
    const Polygon& polygon = regions[k];
    // The ring, not the vertex: core has reoriented the rings, so indices into them are
    // not the request's.
    auto check_ring = [&](const Ring& ring, const std::string& name) {
      for (const Point2& vertex : ring) {
        if (!(vertex.cwiseAbs().maxCoeff() <= kMaxPlanCoordinateM)) {
          const std::string field =
              coordinate_field.empty() ? RingField(regions, k, name) : coordinate_field;
          throw ApiError::Unprocessable(field, "has a vertex (" + std::to_string(vertex.x()) +
                                                   ", " + std::to_string(vertex.y()) +
                                                   ") beyond 10000 m of the origin");
        }
      }
    };
    check_ring(polygon.outer, "outer");
    for (std::size_t h = 0; h < polygon.holes.size(); ++h) {
      check_ring(polygon.holes[h], "holes[" + std::to_string(h) + "]");
    }
    if (polygon.holes.empty()) continue;
    const PolygonContainment outer(MultiPolygon{Polygon{polygon.outer, {}}});
    for (std::size_t h = 0; h < polygon.holes.size(); ++h) {
      for (const Point2& vertex : polygon.holes[h]) {
        if (!outer.Contains(vertex) && !OnRing(vertex, polygon.outer)) {
          throw ApiError::Unprocessable(RingField(regions, k, "holes[" + std::to_string(h) + "]"),
                                        "lies outside its outer ring");
        }
      }
    }
  }
  double boundary_m = 0.0;
  ForEachEdge(regions, [&](const Point2& a, const Point2& b) { boundary_m += (b - a).norm(); });
  if (!(boundary_m <= kMaxPlanBoundaryM)) {
    throw ApiError::Unprocessable(extent_field, "the boundary is " + std::to_string(boundary_m) +
                                                    " m long, above the limit of 100 km");
  }
}

std::string RasterCoordinateField(const MapMetadata& metadata, const std::string& prefix) {
  const bool far_origin = !(std::max(std::abs(metadata.origin_x_m),
                                     std::abs(metadata.origin_y_m)) <= kMaxPlanCoordinateM);
  return prefix + (far_origin ? "origin" : "resolution");
}

// Before tracing: core's polygon clean-up overflows on coordinates near 1e300, which a
// huge resolution or origin would produce. What passes may still fail CheckPlanExtent.
void CheckRasterScale(const MapMetadata& metadata, const std::string& prefix) {
  if (!(std::max(std::abs(metadata.origin_x_m), std::abs(metadata.origin_y_m)) <=
        kMaxPlanCoordinateM)) {
    throw ApiError::Unprocessable(prefix + "origin",
                                  "must lie within 10000 m of the map frame's origin");
  }
  if (!(metadata.resolution_m <= kMaxPlanCoordinateM)) {
    throw ApiError::Unprocessable(prefix + "resolution", "above 10000 m per pixel");
  }
}

MultiPolygon TraceRaster(std::span<const std::uint8_t> image, const MapMetadata& metadata,
                         const std::string& field_prefix) {
  Result<MultiPolygon> regions = ParseRasterFloorPlan(image, metadata);
  if (!regions) throw ApiError::FromInputError(regions.error(), field_prefix);
  return std::move(regions).value();
}

double Fraction(const JsonReader& reader) {
  const double value = reader.Number();
  if (!(value >= 0.0 && value <= 1.0)) {
    throw ApiError::Unprocessable(reader.path(), "must lie in [0, 1]");
  }
  return value;
}

// {"image_base64", "resolution", "origin", ...}: the map_server YAML keys as JSON.
MultiPolygon DecodeRasterJson(const JsonReader& plan) {
  plan.OnlyKeys({"image_base64", "image", "resolution", "origin", "negate", "occupied_thresh",
                 "free_thresh", "mode"});
  MapMetadata metadata;
  if (auto image = plan.Optional("image")) metadata.image = image->String();
  metadata.resolution_m = plan.Required("resolution").Number();
  const JsonReader origin = plan.Required("origin");
  const std::size_t origin_size = origin.ArraySize();
  if (origin_size != 2 && origin_size != 3) {
    throw ApiError::Unprocessable(origin.path(), "expected [x, y] or [x, y, yaw]");
  }
  metadata.origin_x_m = origin.Element(0).Number();
  metadata.origin_y_m = origin.Element(1).Number();
  if (origin_size == 3) metadata.origin_yaw_rad = origin.Element(2).Number();
  if (auto negate = plan.Optional("negate")) {
    if (negate->json().is_boolean()) {
      metadata.negate = negate->Boolean();
    } else {
      const std::int64_t value = negate->Integer();
      if (value != 0 && value != 1) throw ApiError::Unprocessable(negate->path(), "must be 0 or 1");
      metadata.negate = value == 1;
    }
  }
  if (auto value = plan.Optional("occupied_thresh")) metadata.occupied_thresh = Fraction(*value);
  if (auto value = plan.Optional("free_thresh")) metadata.free_thresh = Fraction(*value);
  if (auto mode = plan.Optional("mode")) {
    const std::string text = mode->String();
    if (text == "trinary") {
      metadata.mode = MapMetadata::Mode::kTrinary;
    } else if (text == "scale") {
      metadata.mode = MapMetadata::Mode::kScale;
    } else if (text == "raw") {
      metadata.mode = MapMetadata::Mode::kRaw;
    } else {
      throw ApiError::Unprocessable(mode->path(),
                                    "'" + text + "' is not one of: trinary, scale, raw");
    }
  }
  const JsonReader encoded = plan.Required("image_base64");
  const auto image = DecodeBase64(encoded.String());
  if (!image) throw ApiError::BadRequest(encoded.path(), "not valid base64");
  CheckRasterScale(metadata, "");
  MultiPolygon regions = TraceRaster(*image, metadata, "");
  CheckPlanExtent(regions, "resolution", RasterCoordinateField(metadata, ""));
  return regions;
}

FloorPlanUpload DecodeJson(const std::string& text) {
  const nlohmann::json document = ParseJsonBody(text);
  if (document.is_object() && document.contains("image_base64")) {
    return {DecodeRasterJson(JsonReader(document, "")), "raster"};
  }
  Result<FloorPlan> plan = ParseFloorPlanJson(text);
  if (!plan) {
    // Core leaves the field empty when the document as a whole is not a plan.
    if (plan.error().field.empty()) throw ApiError::Unprocessable("body", plan.error().message);
    throw ApiError::FromInputError(plan.error());
  }
  CheckPlanExtent(plan->regions, RingField(plan->regions, 0, "outer"));
  return {std::move(plan->regions), "polygon"};
}

FloorPlanUpload DecodeMultipart(const RequestBody& body) {
  const FormPart* image = body.Part("image");
  const FormPart* yaml = body.Part("yaml");
  if (image == nullptr) throw ApiError::BadRequest("image", "multipart part 'image' is missing");
  if (yaml == nullptr) throw ApiError::BadRequest("yaml", "multipart part 'yaml' is missing");
  for (const FormPart& part : body.parts) {
    if (part.name != "image" && part.name != "yaml") {
      throw ApiError::BadRequest(part.name, "unknown multipart part");
    }
  }
  Result<MapMetadata> metadata = ParseMapYaml(yaml->content);
  if (!metadata) throw ApiError::FromInputError(metadata.error(), "yaml");
  CheckRasterScale(*metadata, "yaml.");
  MultiPolygon regions = TraceRaster(Bytes(image->content), *metadata, "");
  CheckPlanExtent(regions, "yaml.resolution", RasterCoordinateField(*metadata, "yaml."));
  return {std::move(regions), "raster"};
}

}  // namespace

void CheckFloorPlanRegions(const MultiPolygon& regions, const std::string& field_prefix) {
  try {
    CheckPlanExtent(regions, RingField(regions, 0, "outer"));
  } catch (const ApiError& error) {
    throw ApiError::Unprocessable(
        field_prefix.empty() ? error.field() : field_prefix + "." + error.field(), error.detail());
  }
}

FloorPlanUpload DecodeFloorPlan(const RequestBody& body) {
  if (body.media_type == "multipart/form-data") return DecodeMultipart(body);
  if (body.media_type == "application/json" || body.media_type == "application/geo+json") {
    return DecodeJson(body.bytes);
  }
  throw ApiError::UnsupportedMediaType(
      "expected application/json, application/geo+json or multipart/form-data, got '" +
      body.media_type + "'");
}

}  // namespace sceam::server
