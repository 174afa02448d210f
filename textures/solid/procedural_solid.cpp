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
  return ramp_color(params_.colors, value);
}

float ProceduralSolidTexture::value(const TextureQuery& query) const {
  const SolidPlacement& at = params_.placement;
  return value_at(at.point(query), filter_ == Filter::kPoint ? 0.0f : at.footprint_width(query));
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
