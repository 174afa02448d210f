// Procedural solid textures; see procedural_solid.h.
#include "textures/solid/procedural_solid.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <glm/gtc/constants.hpp>

namespace mapray {

namespace {

// A stripe or ring profile of `frequency` per unit at phase `cycles`, faded to its mean under
// the footprint as an octave of that frequency would be.
float faded_wave(float cycles, float frequency, float width) {
  const float weight = octave_weight(std::abs(frequency), width);
  if (weight <= 0.0f) return 0.5f;
  return 0.5f + 0.5f * weight * std::sin(glm::two_pi<float>() * cycles);
}

}  // namespace

const NamedValues<ProceduralSolidTexture::Pattern>& ProceduralSolidTexture::pattern_names() {
  static const NamedValues<Pattern> names = {{"fbm", Pattern::kFbm},
                                             {"turbulence", Pattern::kTurbulence},
                                             {"marble", Pattern::kMarble},
                                             {"wood", Pattern::kWood}};
  return names;
}

const NamedValues<ProceduralSolidTexture::Space>& ProceduralSolidTexture::space_names() {
  static const NamedValues<Space> names = {{"object", Space::kObject}, {"world", Space::kWorld}};
  return names;
}

const NamedValues<ProceduralSolidTexture::Filter>& ProceduralSolidTexture::filter_names() {
  static const NamedValues<Filter> names = {{"clamp", Filter::kClamp}, {"point", Filter::kPoint}};
  return names;
}

ProceduralSolidTexture::ProceduralSolidTexture(Params params, Filter filter)
    : params_(std::move(params)), filter_(filter), noise_(params_.seed) {}

float ProceduralSolidTexture::value_at(const glm::vec3& p, float width) const {
  const Octaves& octaves = params_.octaves;
  float v = 0.0f;
  switch (params_.pattern) {
    case Pattern::kFbm:
      v = 0.5f + 0.5f * fbm(noise_, p, octaves, width);
      break;
    case Pattern::kTurbulence:
      v = turbulence(noise_, p, octaves, width);
      break;
    case Pattern::kMarble: {
      const float bend = params_.distortion * turbulence(noise_, p, octaves, width);
      v = faded_wave(params_.bands * p.x + bend, params_.bands, width);
      break;
    }
    case Pattern::kWood: {
      const float r = std::sqrt(p.x * p.x + p.z * p.z);
      const float bend = params_.distortion * fbm(noise_, p, octaves, width);
      v = faded_wave(params_.rings * r + bend, params_.rings, width);
      break;
    }
  }
  return std::clamp(v, 0.0f, 1.0f);
}

glm::vec3 ProceduralSolidTexture::color(float value) const {
  const std::vector<glm::vec3>& ramp = params_.colors;
  if (ramp.empty()) return glm::vec3(value);
  if (ramp.size() == 1) return ramp.front();
  const float at = std::clamp(value, 0.0f, 1.0f) * float(ramp.size() - 1);
  const size_t i = std::min(size_t(at), ramp.size() - 2);
  return glm::mix(ramp[i], ramp[i + 1], at - float(i));
}

glm::vec3 ProceduralSolidTexture::texture_point(const TextureQuery& query) const {
  const glm::vec3& point = params_.space == Space::kObject ? query.p_object : query.p;
  return glm::vec3(params_.texture_from_space * glm::vec4(point, 1.0f));
}

float ProceduralSolidTexture::footprint_width(const TextureQuery& query) const {
  const bool object = params_.space == Space::kObject;
  const glm::mat3 linear(params_.texture_from_space);
  const glm::vec3 dx = linear * (object ? query.dp_object_dx : query.dp_dx);
  const glm::vec3 dy = linear * (object ? query.dp_object_dy : query.dp_dy);
  return std::max(glm::length(dx), glm::length(dy));
}

float ProceduralSolidTexture::value(const TextureQuery& query) const {
  const glm::vec3 p = texture_point(query);
  return value_at(p, filter_ == Filter::kPoint ? 0.0f : footprint_width(query));
}

void ProceduralSolidTexture::eval_float(std::span<const TextureQuery> queries,
                                        std::span<float> out) const {
  for (size_t i = 0; i < queries.size(); ++i) out[i] = value(queries[i]);
}

void ProceduralSolidTexture::eval_rgb(std::span<const TextureQuery> queries,
                                      std::span<glm::vec3> out) const {
  for (size_t i = 0; i < queries.size(); ++i) out[i] = color(value(queries[i]));
}

}  // namespace mapray
