// A mip-map pyramid: the image at every level of detail down to 1x1 (Williams 1983; the
// lecture's mip-mapping slides; the filtered pyramid of gluBuild2DMipMaps).
//
// Method: level l + 1 has max(1, floor(size_l / 2)) texels per axis, so no level is skipped and
// the last is 1x1 (floor(log2(max(w, h))) + 1 levels). Each destination texel is the exact
// area-weighted mean of the level-l area it covers: in each axis destination texel i covers
// [i * n / m, (i + 1) * n / m) of the n source texels (m destination texels), whole texels inside
// weigh 1 and the partly covered ones at the ends their covered fraction. The 2D weights are the
// product of the two 1D ones, so it is done as two separable passes. For even sizes (every
// level of a power-of-two image) this is exactly the 2x2 box of gluBuild2DMipMaps; for odd
// sizes it is still a box over the covered area, so every level keeps level 0's mean exactly
// (up to float rounding) and the 1x1 level is the image mean.
//
// Storage: all levels in one array of linear RGB floats, level after level, 12 bytes a texel;
// 4/3 of level 0 for a square power-of-two image.
//
// Known failure modes: a box is a poor low-pass filter (it passes some frequencies above the
// new Nyquist limit and attenuates some below), so coarse levels keep a little aliasing and blur
// a little more than a windowed sinc would. On odd sizes the box is wider than 2 texels (up to
// 3 for 3 -> 1) and the level's texels no longer line up 2:1 with the level above, so a level's
// texel is not exactly the footprint the level-selection formula assumes. Averaging happens in
// linear RGB as it should, but an image that is not seamless still averages across its
// opposite edges under repeat (the pyramid itself never wraps; lookups do).
#pragma once

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "renderer/core/image.h"

namespace mapray {

// A pyramid's texels over its base level's: each level adds a quarter of the one before, a
// third in all (memory estimates use it).
inline constexpr double kPyramidFactor = 4.0 / 3.0;

// A read-only view of one level's texels, row-major, row 0 at v = 0.
struct TexelGrid {
  const glm::vec3* texels = nullptr;
  int width = 0;
  int height = 0;

  const glm::vec3& at(int x, int y) const { return texels[size_t(y) * size_t(width) + x]; }
  const glm::vec3* row(int y) const { return texels + size_t(y) * size_t(width); }
};

class MipPyramid {
 public:
  // Which levels to build. kBaseOnly keeps level 0 alone (levels() == 1), for filters that never
  // read coarser levels, so a texture holds one copy of its texels whatever its filter.
  enum class Levels { kAll, kBaseOnly };

  // `level0` is width x height linear RGB, row-major. Throws std::invalid_argument when empty or
  // when the size does not match.
  MipPyramid(std::vector<glm::vec3> level0, int width, int height, Levels levels = Levels::kAll);
  // `linear` holds linear values: 1 channel is grey, 2 grey + alpha, 3 RGB, 4 or more RGB + extra
  // channels; alpha and extra channels are dropped. Throws std::invalid_argument when empty.
  explicit MipPyramid(const Image& linear, Levels levels = Levels::kAll);

  int levels() const { return int(levels_.size()); }
  int width(int level) const { return levels_[size_t(level)].width; }
  int height(int level) const { return levels_[size_t(level)].height; }
  // x and y must be inside the level.
  const glm::vec3& texel(int level, int x, int y) const { return grid(level).at(x, y); }
  TexelGrid grid(int level) const {
    const LevelInfo& info = levels_[size_t(level)];
    return {texels_.data() + info.offset, info.width, info.height};
  }
  // Bytes of texels held, level 0 included.
  size_t memory_bytes() const { return texels_.size() * sizeof(glm::vec3); }

 private:
  struct LevelInfo {
    size_t offset = 0;
    int width = 0;
    int height = 0;
  };
  void build(Levels levels);

  std::vector<LevelInfo> levels_;
  std::vector<glm::vec3> texels_;
};

}  // namespace mapray
