// PUT .../floorplan JSON bodies: {outer, holes}, GeoJSON, HouseExpo, and a raster map as
// {"image_base64", "resolution", "origin", ...}.

#include <string>

#include "fuzz_input.hpp"
#include "sceam/server/floor_plan_decoder.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sceam::server::RequestBody body;
  body.media_type = "application/json";
  body.bytes = std::string(sceam::fuzz::Text(data, size));
  sceam::fuzz::Refusable([&] { sceam::server::DecodeFloorPlan(body); });
  return 0;
}
