// PUT .../floorplan as multipart/form-data: a map_server YAML, then a NUL byte, then the
// image (PGM or PNG), as the "yaml" and "image" parts.

#include <algorithm>
#include <string>

#include "fuzz_input.hpp"
#include "sceam/server/floor_plan_decoder.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = sceam::fuzz::Text(data, size);
  const std::size_t split = std::min(text.find('\0'), text.size());
  sceam::server::RequestBody body;
  body.media_type = "multipart/form-data";
  body.parts.push_back({"yaml", "map.yaml", "", std::string(text.substr(0, split))});
  body.parts.push_back(
      {"image", "map.pgm", "", std::string(text.substr(std::min(split + 1, text.size())))});
  sceam::fuzz::Refusable([&] { sceam::server::DecodeFloorPlan(body); });
  return 0;
}
