// Blinn's perturbed normal and Chiang et al.'s terminator term; see bump.h.
#include "textures/bump.h"

#include <algorithm>
#include <cmath>

namespace mapray {

const NamedValues<BumpTerminator>& bump_terminator_names() {
  static const NamedValues<BumpTerminator> names = {{"chiang", BumpTerminator::kChiang},
                                                    {"none", BumpTerminator::kNone}};
  return names;
}

namespace {

// The height at uv + offset, over the query's footprint: the points move with uv along the
// surface's tangents, for heights that read them (solid textures).
float height_at(const Texture& height, const SurfaceHit& hit, const TextureQuery& query,
                glm::vec2 offset) {
  TextureQuery moved = query;
  moved.uv += offset;
  const glm::vec3 along = offset.x * hit.dpdu + offset.y * hit.dpdv;
  moved.p += along;
  if (query.object_from_world) moved.p_object += glm::mat3(*query.object_from_world) * along;
  return height.eval_scalar(moved);
}

}  // namespace

glm::vec3 bumped_normal(const BumpMap& bump, const SurfaceHit& hit, const TextureQuery& query) {
  const glm::vec3 area = glm::cross(hit.dpdu, hit.dpdv);
  const float area_length = glm::length(area);
  if (!(area_length > 0.0f) || !std::isfinite(area_length)) return hit.shading_normal;
  // The outward shading normal (what a displacement moves along), and whether uv's tangents
  // turn the other way round it (sigma = -1 then: the tilt changes sign).
  const float outward = hit.front_face ? 1.0f : -1.0f;
  const glm::vec3 n = outward * hit.shading_normal;
  const float sigma = glm::dot(area, n) < 0.0f ? -1.0f : 1.0f;
  const glm::vec2 step = bump.height->difference_step(query);
  const Texture& h = *bump.height;
  const float h_u =
      (height_at(h, hit, query, {step.x, 0.0f}) - height_at(h, hit, query, {-step.x, 0.0f})) /
      (2.0f * step.x);
  const float h_v =
      (height_at(h, hit, query, {0.0f, step.y}) - height_at(h, hit, query, {0.0f, -step.y})) /
      (2.0f * step.y);
  const glm::vec3 tilt = (sigma * bump.scale / area_length) *
                         (h_u * glm::cross(n, hit.dpdv) - h_v * glm::cross(n, hit.dpdu));
  const glm::vec3 bumped = n + tilt;
  const float length = glm::length(bumped);
  if (!(length > 0.0f) || !std::isfinite(length)) return hit.shading_normal;
  return outward * (bumped / length);
}

float bump_shadowing(const glm::vec3& smooth_normal, const glm::vec3& bumped_normal,
                     const glm::vec3& wi) {
  const float cos_bumped = glm::dot(bumped_normal, wi);
  const float cos_between = glm::dot(smooth_normal, bumped_normal);
  if (!(cos_bumped > 0.0f) || !(cos_between > 0.0f)) return 1.0f;
  const float g = std::clamp(glm::dot(smooth_normal, wi) / (cos_bumped * cos_between), 0.0f, 1.0f);
  return g * (g * (1.0f - g) + 1.0f);  // -g^3 + g^2 + g
}

}  // namespace mapray
