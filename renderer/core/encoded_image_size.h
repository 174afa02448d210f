// The width and height a PNG or JPEG claims in its header, read before it is decoded: a
// decoder allocates what the header says, so a few hundred bytes can ask for gigabytes.
#pragma once

#include <cstddef>
#include <optional>

namespace mapray {

struct EncodedImageSize {
  int width = 0, height = 0;
};

// nullopt when the bytes are neither a PNG nor a JPEG with a frame header (the decoder then
// reports what they are).
std::optional<EncodedImageSize> encoded_image_size(const unsigned char* bytes, size_t size);

}  // namespace mapray
