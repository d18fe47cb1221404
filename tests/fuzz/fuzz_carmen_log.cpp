// CARMEN log lines (FLASER, ROBOTLASER1, ODOM, PARAM, ...).

#include "fuzz_input.hpp"
#include "sceam/io/carmen_log.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)sceam::ParseCarmenLog(sceam::fuzz::Text(data, size));
  return 0;
}
