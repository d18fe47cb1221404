// PGM (P2, P5) and PNG images traced into a floor plan with fixed map metadata.

#include "fuzz_input.hpp"
#include "sceam/io/raster_floor_plan.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sceam::MapMetadata metadata;
  metadata.resolution_m = 0.05;
  (void)sceam::ParseRasterFloorPlan(sceam::fuzz::Bytes(data, size), metadata);
  return 0;
}
