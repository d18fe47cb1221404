// map_server YAML files.

#include "fuzz_input.hpp"
#include "sceam/io/map_yaml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)sceam::ParseMapYaml(sceam::fuzz::Text(data, size));
  return 0;
}
