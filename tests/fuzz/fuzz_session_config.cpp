// POST /v1/sessions bodies: {"name", "config"} through every options struct.

#include <string>

#include "fuzz_input.hpp"
#include "sceam/server/response_codec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sceam::fuzz::Refusable([&] {
    sceam::server::DecodeCreateSession(std::string(sceam::fuzz::Text(data, size)), 16'000'000);
  });
  return 0;
}
