#include "renderer/core/encoded_image_size.h"

#include <cstdint>
#include <cstring>

namespace mapray {

namespace {

uint32_t big_endian(const unsigned char* p, int bytes) {
  uint32_t value = 0;
  for (int i = 0; i < bytes; ++i) value = (value << 8) | p[i];
  return value;
}

// PNG: the signature, then the IHDR chunk with width and height as 32-bit big-endian numbers.
std::optional<EncodedImageSize> png_size(const unsigned char* bytes, size_t size) {
  static constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (size < 24 || std::memcmp(bytes, kSignature, 8) != 0) return std::nullopt;
  if (std::memcmp(bytes + 12, "IHDR", 4) != 0) return std::nullopt;
  const uint32_t width = big_endian(bytes + 16, 4), height = big_endian(bytes + 20, 4);
  if (width > 0x7fffffffu || height > 0x7fffffffu) return EncodedImageSize{-1, -1};
  return EncodedImageSize{int(width), int(height)};
}

// JPEG: segments after the SOI marker, up to a start-of-frame (SOF0..SOF15 but DHT, JPG and
// DAC), whose payload holds the precision, then height and width as 16-bit numbers.
std::optional<EncodedImageSize> jpeg_size(const unsigned char* bytes, size_t size) {
  if (size < 4 || bytes[0] != 0xff || bytes[1] != 0xd8) return std::nullopt;
  size_t at = 2;
  while (at + 4 <= size) {
    if (bytes[at] != 0xff) return std::nullopt;
    const unsigned char marker = bytes[at + 1];
    if (marker == 0xff) {  // fill byte
      ++at;
      continue;
    }
    const size_t length = big_endian(bytes + at + 2, 2);
    const bool frame =
        marker >= 0xc0 && marker <= 0xcf && marker != 0xc4 && marker != 0xc8 && marker != 0xcc;
    if (frame) {
      if (at + 9 > size) return std::nullopt;
      return EncodedImageSize{int(big_endian(bytes + at + 7, 2)),
                              int(big_endian(bytes + at + 5, 2))};
    }
    if (length < 2) return std::nullopt;
    at += 2 + length;
  }
  return std::nullopt;
}

}  // namespace

std::optional<EncodedImageSize> encoded_image_size(const unsigned char* bytes, size_t size) {
  if (auto png = png_size(bytes, size)) return png;
  return jpeg_size(bytes, size);
}

}  // namespace mapray
