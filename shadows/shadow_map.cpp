#include "shadows/shadow_map.h"

#include <algorithm>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <glm/gtc/matrix_transform.hpp>

namespace mapray {

namespace {

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Cube faces in the order face_of() returns them: +x, -x, +y, -y, +z, -z.
constexpr int kCubeFaces = 6;
const glm::vec3 kCubeForward[kCubeFaces] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                            {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};

}  // namespace

ShadowMap::ShadowMap(const ShadowSettings& settings)
    : resolution_(std::max(1, settings.resolution)),
      constant_bias_(settings.constant_bias),
      slope_bias_(settings.slope_bias),
      normal_offset_(settings.normal_offset),
      pcf_radius_(settings.filter == "pcf" ? std::max(0, settings.pcf_size / 2) : 0) {}

void ShadowMap::add_perspective_face(const glm::vec3& eye, const glm::vec3& forward,
                                     const glm::vec3& up, float half_angle) {
  Face& face = faces_[face_count_++];
  face.orthographic = false;
  face.light_from_world = glm::lookAt(eye, eye + forward, up);
  // Only x and y of the projection are used (depth is the Euclidean distance), so near and far
  // only need to be positive and ordered.
  face.clip_from_light = glm::perspective(2.0f * half_angle, 1.0f, 1e-3f, 1e3f);
  face.world_from_light_rotation = glm::transpose(glm::mat3(face.light_from_world));
  face.light_from_clip = glm::inverse(face.clip_from_light);
  face.clip_from_world = face.clip_from_light * face.light_from_world;
  face.tan_half_fov = std::tan(half_angle);
}

void ShadowMap::build_cube(const glm::vec3& eye) {
  cube_ = true;
  for (int f = 0; f < kCubeFaces; ++f) {
    add_perspective_face(eye, kCubeForward[f], axis_not_parallel_to(kCubeForward[f]),
                         glm::radians(45.0f));
  }
}

void ShadowMap::build_orthographic(const ShadowBuildContext& context) {
  const glm::vec3 lower = context.scene_lower, upper = context.scene_upper;
  const glm::vec3 centre = 0.5f * (lower + upper);
  Face& face = faces_[face_count_++];
  face.orthographic = true;
  face.light_from_world =
      glm::lookAt(centre, centre + light_direction_, axis_not_parallel_to(light_direction_));
  face.world_from_light_rotation = glm::transpose(glm::mat3(face.light_from_world));
  glm::vec3 view_lower(kInfinity), view_upper(-kInfinity);
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 world((corner & 1) ? upper.x : lower.x, (corner & 2) ? upper.y : lower.y,
                          (corner & 4) ? upper.z : lower.z);
    const glm::vec3 view = glm::vec3(face.light_from_world * glm::vec4(world, 1.0f));
    view_lower = glm::min(view_lower, view);
    view_upper = glm::max(view_upper, view);
  }
  // A margin so that surfaces on the bounds fall inside the map, not on its edge.
  const float pad = 1e-3f * std::max(1.0f, glm::length(view_upper - view_lower));
  view_lower -= pad;
  view_upper += pad;
  face.near_z = view_upper.z;  // view space looks down -z: the largest z is nearest the light
  face.clip_from_light = glm::ortho(view_lower.x, view_upper.x, view_lower.y, view_upper.y,
                                    -view_upper.z, -view_lower.z);
  face.light_from_clip = glm::inverse(face.clip_from_light);
  face.clip_from_world = face.clip_from_light * face.light_from_world;
  face.ortho_texel_size =
      std::max(view_upper.x - view_lower.x, view_upper.y - view_lower.y) / resolution_;
}

void ShadowMap::render_face(Face& face, const EmbreeScene& scene) const {
  const int n = resolution_;
  face.depth.assign(static_cast<size_t>(n) * n, kInfinity);
  const glm::mat4 world_from_light = glm::inverse(face.light_from_world);
  tbb::parallel_for(tbb::blocked_range<int>(0, n), [&](const tbb::blocked_range<int>& rows) {
    for (int j = rows.begin(); j < rows.end(); ++j) {
      const float ndc_y = 2.0f * (j + 0.5f) / n - 1.0f;
      for (int i = 0; i < n; ++i) {
        const float ndc_x = 2.0f * (i + 0.5f) / n - 1.0f;
        Ray ray;
        if (face.orthographic) {
          glm::vec4 view = face.light_from_clip * glm::vec4(ndc_x, ndc_y, 0.0f, 1.0f);
          view.z = face.near_z;
          view.w = 1.0f;
          ray.origin = glm::vec3(world_from_light * view);
          ray.direction = light_direction_;
        } else {
          const glm::vec3 view_dir = glm::normalize(
              glm::vec3(ndc_x * face.tan_half_fov, ndc_y * face.tan_half_fov, -1.0f));
          ray.origin = light_position_;
          ray.direction = glm::normalize(face.world_from_light_rotation * view_dir);
        }
        ray.tmin = 0.0f;
        ray.tmax = kInfinity;
        HitRecord hit;
        if (scene.intersect(ray, hit)) face.depth[static_cast<size_t>(j) * n + i] = hit.t;
      }
    }
  });
}

void ShadowMap::build(const ShadowBuildContext& context) {
  face_count_ = 0;
  cube_ = false;
  for (Face& face : faces_) face.depth.clear();
  kind_ = context.light.kind;
  light_position_ = context.light.position;
  light_direction_ = glm::normalize(context.light.direction);
  switch (kind_) {
    case ShadowLight::Kind::kSpot:
      if (context.light.outer_angle_rad <= kMaxSpotHalfAngle) {
        add_perspective_face(light_position_, light_direction_,
                             axis_not_parallel_to(light_direction_), context.light.outer_angle_rad);
      } else {
        build_cube(light_position_);
      }
      break;
    case ShadowLight::Kind::kPoint:
    case ShadowLight::Kind::kRect:  // the centre as a point light (approximation, see header)
      build_cube(light_position_);
      break;
    case ShadowLight::Kind::kDirectional:
      build_orthographic(context);
      break;
  }
  for (int f = 0; f < face_count_; ++f) render_face(faces_[f], context.scene);
}

int ShadowMap::face_of(const glm::vec3& p) const {
  if (!cube_) return 0;
  const glm::vec3 v = p - light_position_;
  const glm::vec3 a = glm::abs(v);
  if (a.x >= a.y && a.x >= a.z) return v.x >= 0.0f ? 0 : 1;
  if (a.y >= a.z) return v.y >= 0.0f ? 2 : 3;
  return v.z >= 0.0f ? 4 : 5;
}

float ShadowMap::texel_world_size(const Face& face, const glm::vec3& p) const {
  if (face.orthographic) return face.ortho_texel_size;
  const float view_depth = -(face.light_from_world * glm::vec4(p, 1.0f)).z;
  return 2.0f * face.tan_half_fov * std::max(view_depth, 0.0f) / resolution_;
}

float ShadowMap::depth_of(const Face& face, const glm::vec3& p) const {
  if (face.orthographic) return face.near_z - (face.light_from_world * glm::vec4(p, 1.0f)).z;
  return glm::length(p - light_position_);
}

float ShadowMap::visibility(const ShadingPoint& point, const LightSample& /*sample*/,
                            ShadowQueryStats& /*stats*/) const {
  if (face_count_ == 0 || !finite(point.position)) return 1.0f;
  const bool directional = kind_ == ShadowLight::Kind::kDirectional;
  // The map's own light position (a rect light's centre), not the sample's.
  glm::vec3 to_light = directional ? -light_direction_ : light_position_ - point.position;
  const float distance = glm::length(to_light);
  if (!(distance > 0.0f)) return 1.0f;
  to_light /= distance;
  glm::vec3 normal = point.geometric_normal;
  if (glm::dot(normal, to_light) < 0.0f) normal = -normal;

  const float texel = texel_world_size(faces_[face_of(point.position)], point.position);
  const glm::vec3 q = point.position + normal * (normal_offset_ * texel);
  const Face& face = faces_[face_of(q)];
  const glm::vec4 clip = face.clip_from_world * glm::vec4(q, 1.0f);
  if (!(clip.w > 0.0f)) return 1.0f;  // behind the light (w = -view z; ortho w = 1)
  const glm::vec2 ndc = glm::vec2(clip) / clip.w;
  if (!cube_ && !(std::abs(ndc.x) <= 1.0f && std::abs(ndc.y) <= 1.0f)) return 1.0f;
  const float depth = depth_of(face, q);
  if (face.orthographic && depth < 0.0f) return 1.0f;

  const float cos_theta = glm::dot(normal, to_light);
  float tan_theta = kMaxBiasTan;
  if (cos_theta > 0.0f) {
    tan_theta =
        std::min(std::sqrt(std::max(0.0f, 1.0f - cos_theta * cos_theta)) / cos_theta, kMaxBiasTan);
  }
  const float threshold = depth - (constant_bias_ + slope_bias_ * texel * tan_theta);

  const int n = resolution_;
  const int ci = std::clamp(static_cast<int>(std::floor((ndc.x + 1.0f) * 0.5f * n)), 0, n - 1);
  const int cj = std::clamp(static_cast<int>(std::floor((ndc.y + 1.0f) * 0.5f * n)), 0, n - 1);
  const float* depths = face.depth.data();
  if (pcf_radius_ == 0) return depths[static_cast<size_t>(cj) * n + ci] >= threshold ? 1.0f : 0.0f;
  // Each tap compares against the depth the receiver's tangent plane has along that tap's
  // texel-centre ray (receiver-plane depth): without it, taps k texels out on a plane tilted by
  // theta sit k * w * tan(theta) deeper and a wide kernel brings acne back.
  const glm::vec3 view_q = glm::vec3(face.light_from_world * glm::vec4(q, 1.0f));
  const glm::vec3 view_normal = glm::transpose(face.world_from_light_rotation) * normal;
  const float plane_offset = glm::dot(view_q, view_normal);  // the light is the view origin
  const float max_change = (pcf_radius_ + 1) * 1.5f * texel * kMaxBiasTan;
  const float bias = threshold - depth;  // negative of the total bias
  const float scale = 2.0f / n;
  // The plane's depth along the ray through texel (i, j).
  auto plane_depth = [&](int i, int j) {
    const float tap_x = (i + 0.5f) * scale - 1.0f;
    const float tap_y = (j + 0.5f) * scale - 1.0f;
    if (face.orthographic) {
      const glm::vec4 view = face.light_from_clip * glm::vec4(tap_x, tap_y, 0.0f, 1.0f);
      const glm::vec3 lateral(view.x - view_q.x, view.y - view_q.y, 0.0f);
      const float denominator = -view_normal.z;  // the light travels along view -z
      return denominator < -1e-6f ? depth - glm::dot(lateral, view_normal) / denominator : depth;
    }
    const glm::vec3 dir(tap_x * face.tan_half_fov, tap_y * face.tan_half_fov, -1.0f);
    const float denominator = glm::dot(dir, view_normal);
    return denominator < -1e-6f ? plane_offset / denominator * glm::length(dir) : depth;
  };
  // Across a few texels the plane's depth is linear in the texel offset (exactly so for the
  // orthographic map; to second order in the kernel's angle for perspective ones), so three
  // evaluations give every tap's depth and the loop is a load and a compare.
  const float centre_depth = plane_depth(ci, cj);
  const float step_i = plane_depth(ci + 1, cj) - centre_depth;
  const float step_j = plane_depth(ci, cj + 1) - centre_depth;
  int lit = 0;
  for (int dj = -pcf_radius_; dj <= pcf_radius_; ++dj) {
    const int j = std::clamp(cj + dj, 0, n - 1);
    const size_t row = static_cast<size_t>(j) * n;
    const float row_depth = centre_depth + step_j * static_cast<float>(j - cj);
    for (int di = -pcf_radius_; di <= pcf_radius_; ++di) {
      const int i = std::clamp(ci + di, 0, n - 1);
      const float tap_depth = std::clamp(row_depth + step_i * static_cast<float>(i - ci),
                                         depth - max_change, depth + max_change);
      lit += depths[row + i] >= tap_depth + bias ? 1 : 0;
    }
  }
  const int taps = (2 * pcf_radius_ + 1) * (2 * pcf_radius_ + 1);
  return static_cast<float>(lit) / static_cast<float>(taps);
}

TechniqueStats ShadowMap::stats() const {
  TechniqueStats stats;
  for (int f = 0; f < face_count_; ++f)
    stats.memory_bytes += faces_[f].depth.size() * sizeof(float);
  stats.extra_primitives = 0;
  return stats;
}

}  // namespace mapray
