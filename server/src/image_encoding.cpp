#include "sceam/server/image_encoding.hpp"

#include <zlib.h>

#include <cstdint>
#include <stdexcept>

#include "sceam/render/png_encoder.hpp"

namespace sceam::server {
namespace {

void Put16(std::string& out, std::uint16_t value) {
  out += static_cast<char>(value & 0xFF);
  out += static_cast<char>(value >> 8);
}

void Put32(std::string& out, std::uint32_t value) {
  Put16(out, static_cast<std::uint16_t>(value & 0xFFFF));
  Put16(out, static_cast<std::uint16_t>(value >> 16));
}

}  // namespace

std::string EncodePng(const GreyImage& image) { return sceam::EncodePng(image); }

std::string EncodeZip(const std::vector<std::pair<std::string, std::string>>& files) {
  // PKWARE APPNOTE 6.3: local header + data per file, then the central directory.
  std::string out;
  std::string directory;
  // Not a structured binding: clang 14 (the fuzz build) cannot capture one in a lambda.
  for (const auto& file : files) {
    const std::string& name = file.first;
    const std::string& data = file.second;
    const auto crc = static_cast<std::uint32_t>(
        crc32(0L, reinterpret_cast<const Bytef*>(data.data()), static_cast<uInt>(data.size())));
    const auto size = static_cast<std::uint32_t>(data.size());
    const auto offset = static_cast<std::uint32_t>(out.size());
    auto common = [&](std::string& header) {
      Put16(header, 20);    // version needed: 2.0
      Put16(header, 0);     // flags
      Put16(header, 0);     // method: stored
      Put16(header, 0);     // time
      Put16(header, 0x21);  // date: 1980-01-01
      Put32(header, crc);
      Put32(header, size);
      Put32(header, size);
      Put16(header, static_cast<std::uint16_t>(name.size()));
      Put16(header, 0);  // extra field length
    };
    Put32(out, 0x04034b50);
    common(out);
    out += name;
    out += data;

    Put32(directory, 0x02014b50);
    Put16(directory, 20);  // version made by
    common(directory);
    Put16(directory, 0);  // comment length
    Put16(directory, 0);  // disk number
    Put16(directory, 0);  // internal attributes
    Put32(directory, 0);  // external attributes
    Put32(directory, offset);
    directory += name;
  }
  const auto directory_offset = static_cast<std::uint32_t>(out.size());
  out += directory;
  Put32(out, 0x06054b50);
  Put16(out, 0);
  Put16(out, 0);
  Put16(out, static_cast<std::uint16_t>(files.size()));
  Put16(out, static_cast<std::uint16_t>(files.size()));
  Put32(out, static_cast<std::uint32_t>(directory.size()));
  Put32(out, directory_offset);
  Put16(out, 0);  // comment length
  return out;
}

}  // namespace sceam::server
