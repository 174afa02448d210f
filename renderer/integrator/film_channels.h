// The film's channels: their layout, shared by the integrator, compare and bench.
#pragma once

#include <cstddef>
#include <limits>

namespace mapray {

// A colour-only film's channels: R, G, B.
inline constexpr int kColourChannels = 3;

// After the fixed channels: vis.NAME for every light (mean visibility over the light samples
// that can reach the pixel's shading points, 0 when none can), then reach.NAME for every light
// (the fraction of light samples that can: outside a spot cone or facing away it is 0).
// kLod: the mean mip level of the textured albedo lookups at the pixel's camera-ray hits (mirror
// reflections' lookups are not included). Last, in scenes that declare environment maps:
// mirror_in_mirror, the fraction of the pixel's samples whose camera ray met a mirror whose
// traced reflection met a mirror again (itself or another: what a map of the surroundings
// cannot show), 0 where mirrors look their reflections up.
enum FilmChannel : int {
  kR,
  kG,
  kB,
  kCoverage,
  kDepth,
  kNormalX,
  kNormalY,
  kNormalZ,
  kLod,
  kFirstLight
};

// Radiance a sample may carry: the largest finite float (lights, textures and the background
// are finite, but their products and sums may not be).
inline constexpr float kMaxRadiance = std::numeric_limits<float>::max();

// The film's channels for a scene with `lights` lights: the fixed ones, then vis and reach, then
// mirror_in_mirror when the scene declares environment maps.
inline int film_channel_count(size_t lights, bool mirror_channel) {
  return kFirstLight + 2 * static_cast<int>(lights) + (mirror_channel ? 1 : 0);
}
inline constexpr const char* kMirrorInMirrorChannel = "mirror_in_mirror";

}  // namespace mapray
