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
      layers_(lights_.size(), std::vector<glm::vec3>(atlas_.luxel_count(), glm::vec3(0.0f))) {}

const std::vector<glm::vec3>* LightMap::layer(const std::string& light) const {
  for (size_t l = 0; l < lights_.size(); ++l)
    if (lights_[l] == light) return &layers_[l];
  return nullptr;
}

glm::vec3 LightMap::tap(const LightMapChart& chart, int x, int y) const {
  constexpr int g = LightMapAtlas::kGutter;
  x = std::clamp(x, -g, chart.luxels.x + g - 1);
  y = std::clamp(y, -g, chart.luxels.y + g - 1);
  return irradiance(index(chart, x, y));
}

glm::vec3 LightMap::lookup(uint32_t triangle, const glm::vec3& p, Filter filter) const {
  const LightMapChart& chart = atlas_.charts()[atlas_.chart_of(triangle)];
  // Luxel (i, j) holds the light at its centre, (i + 1/2, j + 1/2) luxels into the chart.
  const glm::vec2 at = chart.coordinates(p) / chart.luxel_size - 0.5f;
  const glm::vec2 base = glm::floor(at);
  const glm::vec2 f = at - base;
  const int x = static_cast<int>(base.x), y = static_cast<int>(base.y);
  if (filter == Filter::kBilinear) {
    return glm::mix(glm::mix(tap(chart, x, y), tap(chart, x + 1, y), f.x),
                    glm::mix(tap(chart, x, y + 1), tap(chart, x + 1, y + 1), f.x), f.y);
  }
  const glm::vec4 wx = catmull_rom(f.x), wy = catmull_rom(f.y);
  glm::vec3 sum(0.0f);
  for (int j = 0; j < 4; ++j) {
    glm::vec3 row(0.0f);
    for (int i = 0; i < 4; ++i) row += wx[i] * tap(chart, x - 1 + i, y - 1 + j);
    sum += wy[j] * row;
  }
  return glm::max(sum, glm::vec3(0.0f));
}

}  // namespace mapray
