#include "sceam/server/floor_plan_decoder.hpp"

#include <span>
#include <string_view>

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
  return TraceRaster(*image, metadata, "");
}

FloorPlanUpload DecodeJson(const std::string& text) {
  const nlohmann::json document = ParseJsonBody(text);
  if (document.is_object() && document.contains("image_base64")) {
    return {DecodeRasterJson(JsonReader(document, "")), "raster"};
  }
  Result<FloorPlan> plan = ParseFloorPlanJson(text);
  if (!plan) throw ApiError::FromInputError(plan.error());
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
  return {TraceRaster(Bytes(image->content), *metadata, ""), "raster"};
}

}  // namespace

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
