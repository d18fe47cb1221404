// POST .../scans bodies: one scan or {"scans": [...]}, decoded and validated.

#include "fuzz_input.hpp"
#include "sceam/server/json_reader.hpp"
#include "sceam/server/scan_codec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sceam::fuzz::Refusable([&] {
    const nlohmann::json body = sceam::server::ParseJsonBody(sceam::fuzz::Text(data, size));
    sceam::server::DecodeScanBatch(sceam::server::JsonReader(body, ""), sceam::ScanLimits{});
  });
  return 0;
}
