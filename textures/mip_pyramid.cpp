// Mip-map pyramid by exact area-weighted box reduction; see mip_pyramid.h for the method and its
// failure modes.
#include "textures/mip_pyramid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mapray {

namespace {

// The source texels destination texel `i` covers along one axis, with their covered fractions
// normalised to sum to 1. A destination texel spans n / m <= 3 source texels (3 -> 1 is the
// widest), so it touches at most 4.
struct Taps {
  int first = 0;
  int count = 0;
  float weight[4] = {0.0f, 0.0f, 0.0f, 0.0f};
};

std::vector<Taps> box_taps(int n, int m) {
  std::vector<Taps> taps(static_cast<size_t>(m));
  for (int i = 0; i < m; ++i) {
    // Exact in double: i * n / m has at most ~2^31 * 2^31 magnitude before the division.
    const double lo = double(i) * double(n) / double(m);
    const double hi = double(i + 1) * double(n) / double(m);
    Taps& t = taps[size_t(i)];
    t.first = int(std::floor(lo));
    const int last = std::min(n - 1, int(std::ceil(hi)) - 1);
    for (int j = t.first; j <= last; ++j) {
      const double covered = std::min(hi, double(j + 1)) - std::max(lo, double(j));
      if (covered <= 0.0) continue;
      t.weight[t.count++] = float(covered * double(m) / double(n));
    }
  }
  return taps;
}

// The 2x2 box: each axis halves exactly or stays 1 wide. A 1-wide axis reads its texel twice,
// so one scale of 1/4 serves every case.
void reduce_even(const TexelGrid& src, glm::vec3* dst, int dst_width, int dst_height) {
  const bool pair_x = src.width != dst_width;
  const bool pair_y = src.height != dst_height;
  for (int y = 0; y < dst_height; ++y) {
    const glm::vec3* row0 = src.row(pair_y ? 2 * y : y);
    const glm::vec3* row1 = src.row(pair_y ? 2 * y + 1 : y);
    glm::vec3* out = dst + size_t(y) * dst_width;
    for (int x = 0; x < dst_width; ++x) {
      const int x0 = pair_x ? 2 * x : x;
      const int x1 = pair_x ? 2 * x + 1 : x;
      out[x] = 0.25f * ((row0[x0] + row0[x1]) + (row1[x0] + row1[x1]));
    }
  }
}

// Exact area-weighted box for any size: a horizontal pass, then a vertical one.
void reduce_area(const TexelGrid& src, glm::vec3* dst, int dst_width, int dst_height) {
  const std::vector<Taps> x_taps = box_taps(src.width, dst_width);
  const std::vector<Taps> y_taps = box_taps(src.height, dst_height);
  std::vector<glm::vec3> rows(size_t(dst_width) * size_t(src.height));
  for (int y = 0; y < src.height; ++y) {
    const glm::vec3* in = src.row(y);
    glm::vec3* out = rows.data() + size_t(y) * dst_width;
    for (int x = 0; x < dst_width; ++x) {
      const Taps& t = x_taps[size_t(x)];
      glm::vec3 sum(0.0f);
      for (int k = 0; k < t.count; ++k) sum += t.weight[k] * in[t.first + k];
      out[x] = sum;
    }
  }
  for (int y = 0; y < dst_height; ++y) {
    const Taps& t = y_taps[size_t(y)];
    glm::vec3* out = dst + size_t(y) * dst_width;
    for (int x = 0; x < dst_width; ++x) {
      glm::vec3 sum(0.0f);
      for (int k = 0; k < t.count; ++k) {
        sum += t.weight[k] * rows[size_t(t.first + k) * dst_width + x];
      }
      out[x] = sum;
    }
  }
}

std::vector<glm::vec3> rgb_texels(const Image& image) {
  const int width = image.width();
  const int height = image.height();
  const int channels = image.channels();
  if (width <= 0 || height <= 0 || channels <= 0) {
    throw std::invalid_argument("MipPyramid: empty image");
  }
  const bool grey = channels < 3;  // 1: grey, 2: grey + alpha
  std::vector<glm::vec3> texels(size_t(width) * size_t(height));
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const float* p = image.pixel(x, y);
      texels[size_t(y) * width + x] = grey ? glm::vec3(p[0]) : glm::vec3(p[0], p[1], p[2]);
    }
  }
  return texels;
}

}  // namespace

MipPyramid::MipPyramid(std::vector<glm::vec3> level0, int width, int height, Levels levels)
    : texels_(std::move(level0)) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("MipPyramid: empty image");
  if (texels_.size() != size_t(width) * size_t(height)) {
    throw std::invalid_argument("MipPyramid: texel count does not match width x height");
  }
  levels_.push_back({0, width, height});
  build(levels);
}

MipPyramid::MipPyramid(const Image& linear, Levels levels)
    : MipPyramid(rgb_texels(linear), linear.width(), linear.height(), levels) {}

void MipPyramid::build(Levels levels) {
  if (levels == Levels::kBaseOnly) return;
  // Sizes first, so the array is allocated once and the level pointers stay valid.
  size_t total = texels_.size();
  while (levels_.back().width > 1 || levels_.back().height > 1) {
    const LevelInfo& prev = levels_.back();
    const LevelInfo next{total, std::max(1, prev.width / 2), std::max(1, prev.height / 2)};
    total += size_t(next.width) * size_t(next.height);
    levels_.push_back(next);
  }
  texels_.resize(total);
  texels_.shrink_to_fit();
  for (size_t l = 1; l < levels_.size(); ++l) {
    const TexelGrid src = grid(int(l - 1));
    const LevelInfo& dst = levels_[l];
    glm::vec3* out = texels_.data() + dst.offset;
    const bool halves_x = src.width == 2 * dst.width || src.width == dst.width;
    const bool halves_y = src.height == 2 * dst.height || src.height == dst.height;
    if (halves_x && halves_y) {
      reduce_even(src, out, dst.width, dst.height);
    } else {
      reduce_area(src, out, dst.width, dst.height);
    }
  }
}

}  // namespace mapray
