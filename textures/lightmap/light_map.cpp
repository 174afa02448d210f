#include "textures/lightmap/light_map.h"

#include <algorithm>
#include <cmath>

namespace mapray {

namespace {

// Catmull-Rom weights of the taps at -1, 0, 1, 2 for a point t in [0, 1) past tap 0.
glm::vec4 catmull_rom(float t) {
  const float t2 = t * t, t3 = t2 * t;
  return 0.5f * glm::vec4(-t3 + 2.0f * t2 - t, 3.0f * t3 - 5.0f * t2 + 2.0f,
                          -3.0f * t3 + 4.0f * t2 + t, t3 - t2);
}

}  // namespace

const NamedValues<LightMap::Filter>& LightMap::filter_names() {
  static const NamedValues<Filter> names{{"bilinear", Filter::kBilinear},
                                         {"bicubic", Filter::kBicubic}};
  return names;
}

LightMap::LightMap(LightMapAtlas atlas, std::vector<std::string> lights)
    : atlas_(std::move(atlas)),
      lights_(std::move(lights)),
      values_(atlas_.luxel_count() * lights_.size(), glm::vec3(0.0f)) {}

size_t LightMap::layer_of(const std::string& light) const {
  for (size_t l = 0; l < lights_.size(); ++l)
    if (lights_[l] == light) return l;
  return kNoLayer;
}

glm::vec3 LightMap::lookup(uint32_t triangle, const glm::vec3& p, Filter filter) const {
  const LightMapChart& chart = atlas_.charts()[atlas_.chart_of(triangle)];
  // Luxel (i, j) holds the light at its centre, (i + 1/2, j + 1/2) luxels into the chart; taps
  // are clamped to the chart's gutter.
  // floor() by truncation past a bias: points more than kBias luxels outside clamp anyway.
  constexpr float kBias = 16.0f;
  // Clamped before the casts: a point far outside (a file's island beyond its square) reads the
  // nearest border.
  const glm::vec2 at = glm::clamp(chart.coordinates(p) * chart.luxels_per_unit + (kBias - 0.5f),
                                  glm::vec2(0.0f), glm::vec2(float(1 << 30)));
  const int x = static_cast<int>(at.x) - int(kBias), y = static_cast<int>(at.y) - int(kBias);
  const glm::vec2 f = glm::clamp(at - glm::vec2(x + int(kBias), y + int(kBias)), 0.0f, 1.0f);
  const auto column = [&](int i) { return std::clamp(x + i, chart.tap_min.x, chart.tap_max.x); };
  const auto row = [&](int j) { return std::clamp(y + j, chart.tap_min.y, chart.tap_max.y); };
  if (filter == Filter::kBilinear) {
    const int x0 = column(0), x1 = column(1), y0 = row(0), y1 = row(1);
    return glm::mix(
        glm::mix(irradiance(index(chart, x0, y0)), irradiance(index(chart, x1, y0)), f.x),
        glm::mix(irradiance(index(chart, x0, y1)), irradiance(index(chart, x1, y1)), f.x), f.y);
  }
  const glm::vec4 wx = catmull_rom(f.x), wy = catmull_rom(f.y);
  glm::vec3 sum(0.0f);
  for (int j = 0; j < 4; ++j) {
    glm::vec3 line(0.0f);
    for (int i = 0; i < 4; ++i) line += wx[i] * irradiance(index(chart, column(i - 1), row(j - 1)));
    sum += wy[j] * line;
  }
  return glm::max(sum, glm::vec3(0.0f));
}

}  // namespace mapray
