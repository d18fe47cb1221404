#include "sceam/io/grey_image.hpp"

#include <png.h>

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <optional>
#include <string>

namespace sceam {
namespace {

constexpr std::uint8_t kPngSignature[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

InputError ImageError(std::string message) { return InputError{"image", std::move(message)}; }

// Both sides within the limit; checked before any pixel buffer is allocated.
std::optional<InputError> CheckSize(long long width, long long height) {
  if (width <= 0 || height <= 0) return ImageError("image has zero width or height");
  if (width > kMaxGreyImageSide || height > kMaxGreyImageSide) {
    return ImageError("image is " + std::to_string(width) + " x " + std::to_string(height) +
                      " pixels, larger than the limit of " + std::to_string(kMaxGreyImageSide) +
                      " x " + std::to_string(kMaxGreyImageSide));
  }
  return std::nullopt;
}

// Reads the whitespace-separated decimal tokens of a netpbm header (and of P2 pixel data),
// skipping `#` comments that run to the end of their line.
class NetpbmTokens {
 public:
  explicit NetpbmTokens(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}

  // The next unsigned number, or nullopt at the end of the data or on a non-digit.
  std::optional<long long> Next() {
    SkipSpaceAndComments();
    if (position_ >= bytes_.size() || !std::isdigit(bytes_[position_])) return std::nullopt;
    long long value = 0;
    while (position_ < bytes_.size() && std::isdigit(bytes_[position_])) {
      // Saturating keeps absurd header values from overflowing; the size check rejects them.
      value = std::min(value * 10 + (bytes_[position_] - '0'), 1'000'000'000'000LL);
      ++position_;
    }
    return value;
  }

  std::size_t position() const { return position_; }

 private:
  void SkipSpaceAndComments() {
    while (position_ < bytes_.size()) {
      if (bytes_[position_] == '#') {
        while (position_ < bytes_.size() && bytes_[position_] != '\n') ++position_;
      } else if (std::isspace(bytes_[position_])) {
        ++position_;
      } else {
        return;
      }
    }
  }

  std::span<const std::uint8_t> bytes_;
  std::size_t position_ = 2;  // after the magic number
};

Result<GreyImage> DecodePgm(std::span<const std::uint8_t> bytes, bool binary) {
  NetpbmTokens tokens(bytes);
  const std::optional<long long> width = tokens.Next();
  const std::optional<long long> height = tokens.Next();
  const std::optional<long long> maxval = tokens.Next();
  if (!width || !height || !maxval) {
    return ImageError("PGM header is truncated or malformed: expected width, height, maxval");
  }
  if (std::optional<InputError> error = CheckSize(*width, *height)) return *error;
  if (*maxval < 1 || *maxval > 255) {
    return ImageError("PGM maxval " + std::to_string(*maxval) +
                      " is not supported: only 8-bit images (maxval 1..255)");
  }
  GreyImage image{static_cast<int>(*width), static_cast<int>(*height), {}};
  const std::size_t count = static_cast<std::size_t>(*width) * static_cast<std::size_t>(*height);
  image.pixels.resize(count);
  // Values are rescaled so that maxval is white whatever the file's maxval.
  auto rescale = [&](long long value) {
    return static_cast<std::uint8_t>((value * 255 + *maxval / 2) / *maxval);
  };
  if (binary) {
    // Exactly one whitespace byte separates maxval from the raster.
    const std::size_t start = tokens.position() + 1;
    const std::size_t available = bytes.size() > start ? bytes.size() - start : 0;
    if (available < count) {
      return ImageError("PGM data is truncated: expected " + std::to_string(count) +
                        " pixel bytes, got " + std::to_string(available));
    }
    for (std::size_t i = 0; i < count; ++i) {
      const std::uint8_t value = bytes[start + i];
      if (value > *maxval) {
        return ImageError("PGM value " + std::to_string(value) + " at pixel " + std::to_string(i) +
                          " exceeds maxval " + std::to_string(*maxval));
      }
      image.pixels[i] = rescale(value);
    }
    return image;
  }
  for (std::size_t i = 0; i < count; ++i) {
    const std::optional<long long> value = tokens.Next();
    if (!value) {
      return ImageError("PGM data is truncated or malformed: expected " + std::to_string(count) +
                        " values, got " + std::to_string(i));
    }
    if (*value > *maxval) {
      return ImageError("PGM value " + std::to_string(*value) + " at pixel " + std::to_string(i) +
                        " exceeds maxval " + std::to_string(*maxval));
    }
    image.pixels[i] = rescale(*value);
  }
  return image;
}

Result<GreyImage> DecodePng(std::span<const std::uint8_t> bytes) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  // On failure libpng releases its own state; otherwise png_image_finish_read does.
  if (!png_image_begin_read_from_memory(&png, bytes.data(), bytes.size())) {
    return ImageError(std::string("PNG header is not readable: ") + png.message);
  }
  if (std::optional<InputError> error = CheckSize(png.width, png.height)) {
    png_image_free(&png);
    return *error;
  }
  // map_server's trinary mode uses the colour and ignores alpha; asking libpng for grey
  // without alpha would composite transparent pixels onto a background instead.
  const bool has_alpha = (png.format & PNG_FORMAT_FLAG_ALPHA) != 0;
  png.format = has_alpha ? PNG_FORMAT_GA : PNG_FORMAT_GRAY;
  std::vector<std::uint8_t> samples(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, samples.data(), 0, nullptr)) {
    return ImageError(std::string("PNG data is truncated or corrupt: ") + png.message);
  }
  GreyImage image{static_cast<int>(png.width), static_cast<int>(png.height), {}};
  if (!has_alpha) {
    image.pixels = std::move(samples);
    return image;
  }
  image.pixels.resize(samples.size() / 2);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = samples[2 * i];
  return image;
}

bool StartsWith(std::span<const std::uint8_t> bytes, std::span<const std::uint8_t> prefix) {
  return bytes.size() >= prefix.size() && std::equal(prefix.begin(), prefix.end(), bytes.begin());
}

}  // namespace

Result<GreyImage> DecodeGreyImage(std::span<const std::uint8_t> bytes) {
  if (bytes.empty()) return ImageError("no image data");
  if (StartsWith(bytes, kPngSignature)) return DecodePng(bytes);
  // A netpbm magic number must be followed by whitespace (or a comment).
  if (bytes.size() >= 3 && bytes[0] == 'P' && (bytes[1] == '5' || bytes[1] == '2') &&
      (std::isspace(bytes[2]) || bytes[2] == '#')) {
    return DecodePgm(bytes, bytes[1] == '5');
  }
  return ImageError("unknown image format: expected a PGM (P5 or P2) or a PNG file");
}

}  // namespace sceam
