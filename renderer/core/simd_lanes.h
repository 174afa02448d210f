// W lanes of floats and ints as GCC vector extensions, for the kernels that run a span W
// records at a time (shadows/shadow_map_wide.cpp, renderer/lights/point_light_wide.cpp, ...),
// and the run-time choice of W.
//
// A wide kernel does its scalar twin's arithmetic operation for operation, in the same order
// (glm's: a dot product is (x + y) + z), and its file is compiled without floating-point
// contraction (no fused multiply-adds where AVX2 and AVX-512 have them), so each lane's answer
// is the scalar answer bit for bit; a test checks every kernel against its scalar path.
#pragma once

#include <cstddef>
#include <cstdint>

namespace mapray {

// How many records a wide kernel takes at once.
enum class SimdLanes { kScalar, k8, k16 };
// What the processor runs best, chosen once per process: AVX2's 8 lanes, else one record at a
// time (16 lanes, with AVX-512, when MAPRAY_SIMD_LANES=16 asks for them; MAPRAY_SIMD_LANES=1
// forces the scalar path).
SimdLanes process_simd_lanes();

// A span of n records in whole groups of the lanes' width, wide16(first) or wide8(first) for
// each, then scalar(i) for the records left over (all of them with SimdLanes::kScalar).
template <typename Wide8, typename Wide16, typename Scalar>
void in_lane_groups(SimdLanes lanes, size_t n, Wide8&& wide8, Wide16&& wide16, Scalar&& scalar) {
  const size_t width = lanes == SimdLanes::k16 ? 16 : lanes == SimdLanes::k8 ? 8 : 0;
  size_t i = 0;
  for (; width > 0 && i + width <= n; i += width) {
    if (width == 16) {
      wide16(i);
    } else {
      wide8(i);
    }
  }
  for (; i < n; ++i) scalar(i);
}

template <int W>
struct Lanes {
  typedef float F __attribute__((vector_size(4 * W)));
  typedef int32_t I __attribute__((vector_size(4 * W)));
};

// The lane helpers take and return vectors but always inline into the wide kernels (functions
// with a target attribute), so the ABI GCC warns about never applies.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

// std::max / std::min as the scalar code calls them (b when a < b, else a), std::abs.
template <typename F>
[[gnu::always_inline]] inline F max_of(const F& a, const F& b) {
  return a < b ? b : a;
}
template <typename F>
[[gnu::always_inline]] inline F min_of(const F& a, const F& b) {
  return b < a ? b : a;
}
template <typename F, typename I>
[[gnu::always_inline]] inline F abs_of(const F& a) {
  return (F)((I)a & 0x7fffffff);
}

#pragma GCC diagnostic pop

}  // namespace mapray
