#include "textures/ramp_texture.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mapray {

RampTexture::RampTexture(std::vector<glm::vec3> colors, WrapMode wrap, glm::vec2 uv_scale)
    : colors_(std::move(colors)), wrap_(wrap), uv_scale_(uv_scale) {
  if (colors_.empty()) throw std::invalid_argument("RampTexture: no colours");
}

glm::vec3 RampTexture::at(float u) const {
  float s = u * uv_scale_.x;
  if (!std::isfinite(s)) return colors_.front();  // no position on the ramp: its start
  switch (wrap_) {
    case WrapMode::kRepeat:
      s -= std::floor(s);
      break;
    case WrapMode::kMirror:
      s = 1.0f - std::abs(1.0f - (s - 2.0f * std::floor(0.5f * s)));
      break;
    case WrapMode::kClamp:
    default:
      s = std::clamp(s, 0.0f, 1.0f);
      break;
  }
  if (colors_.size() == 1) return colors_[0];
  const float x = s * float(colors_.size() - 1);
  const size_t i = std::min(size_t(x), colors_.size() - 2);
  return glm::mix(colors_[i], colors_[i + 1], x - float(i));
}

void RampTexture::eval_rgb(std::span<const TextureQuery> queries, std::span<glm::vec3> out) const {
  for (size_t i = 0; i < queries.size(); ++i) out[i] = at(queries[i].uv.x);
}

}  // namespace mapray
