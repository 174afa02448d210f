// How an image file's samples map to linear colour.
#pragma once

namespace mapray {

// auto: integer formats (8/16-bit PNG, JPEG, TIFF) are sRGB-encoded, float formats (EXR, HDR)
// are linear, as those formats conventionally are.
enum class ColorSpace { kAuto, kSrgb, kLinear };

}  // namespace mapray
