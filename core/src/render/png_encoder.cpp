#include "sceam/render/png_encoder.hpp"

#include <png.h>

#include <cstdint>
#include <stdexcept>

namespace sceam {
namespace {

void AppendToString(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::string*>(png_get_io_ptr(png));
  out->append(reinterpret_cast<const char*>(data), length);
}

// Rows of `channels` bytes a pixel, row 0 at the top.
std::string Encode(const std::uint8_t* pixels, int width, int height, int channels,
                   int compression_level) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    throw std::runtime_error("png: out of memory");
  }
  std::string out;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("png: encoding failed");
  }
  png_set_write_fn(png, &out, AppendToString, nullptr);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               channels == 1 ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, compression_level);
  png_write_info(png, info);
  const std::size_t stride = static_cast<std::size_t>(width) * static_cast<std::size_t>(channels);
  for (int row = 0; row < height; ++row) {
    png_write_row(png, const_cast<png_bytep>(pixels + static_cast<std::size_t>(row) * stride));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

}  // namespace

std::string EncodePng(const GreyImage& image, int compression_level) {
  return Encode(image.pixels.data(), image.width, image.height, 1, compression_level);
}

std::string EncodePng(const RgbImage& image, int compression_level) {
  return Encode(image.pixels.data(), image.width, image.height, 3, compression_level);
}

}  // namespace sceam
