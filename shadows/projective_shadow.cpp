#include "shadows/projective_shadow.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "renderer/core/bounds.h"
#include "shadows/light_view.h"
#include "shadows/object_selection.h"

namespace mapray {

std::string ProjectiveShadow::missing_keys(const ShadowSettings& settings) {
  if (!settings.occluders.empty()) return "";
  return "projective shadows need 'occluders': the objects in the image";
}

uint64_t ProjectiveShadow::estimated_bytes(const ShadowSettings& settings, bool) {
  return uint64_t(settings.resolution) * uint64_t(settings.resolution) * sizeof(uint8_t);
}

ProjectiveShadow::ProjectiveShadow(const ShadowSettings& settings)
    : settings_(settings), resolution_(std::max(1, settings.resolution)) {}

namespace {

// The orthographic view-projection fitted to the box seen along the light's travel, padded so
// that occluders on the box's faces stay inside the image.
glm::mat4 orthographic_frustum(const glm::vec3& direction, glm::vec3 lower, glm::vec3 upper) {
  const glm::vec3 centre = 0.5f * (lower + upper);
  const glm::vec3 travel = glm::normalize(direction);
  const glm::mat4 light_from_world =
      glm::lookAt(centre, centre + travel, axis_not_parallel_to(travel));
  const Bounds view = transformed_bounds(light_from_world, lower, upper);
  const glm::vec3 view_lower = view.lower, view_upper = view.upper;
  const float pad = 1e-3f * std::max(1.0f, glm::length(view_upper - view_lower));
  const glm::mat4 clip_from_light =
      glm::ortho(view_lower.x - pad, view_upper.x + pad, view_lower.y - pad, view_upper.y + pad,
                 -1.0f, 1.0f);  // depth unused
  return clip_from_light * light_from_world;
}

}  // namespace

void ProjectiveShadow::build(const ShadowBuildContext& context) {
  warnings_.clear();
  light_view_rays_ = 0;
  const std::vector<bool> occluders = select_roles(context.shapes);

  // The occluders alone, for the image.
  EmbreeScene scene(context.device);
  bool any = false;
  for (size_t id = 0; id < context.shapes.size(); ++id) {
    if (!occluders[id]) continue;
    if (!context.shapes[id]) continue;
    context.shapes[id]->add_to(scene);
    any = true;
  }
  scene.commit();
  image_.assign(static_cast<size_t>(resolution_) * resolution_, 0);
  if (!any) return;
  const glm::vec3 lower = scene.bounds_lower(), upper = scene.bounds_upper();
  clip_from_world_ = context.light.directional
                         ? orthographic_frustum(context.light.direction, lower, upper)
                         : perspective_frustum(context.light, lower, upper);
  render_image(scene, context.light, lower, upper);
}

std::vector<bool> ProjectiveShadow::select_roles(
    const std::vector<std::shared_ptr<const Shape>>& shapes) {
  // Receivers: the named objects, or everything that is not a named occluder.
  std::vector<bool> occluders;
  if (settings_.receivers.empty()) {
    occluders = select_objects(shapes, settings_.occluders, "occluder");
    receiver_.assign(shapes.size(), false);
    for (size_t id = 0; id < shapes.size(); ++id) receiver_[id] = !occluders[id];
  } else {
    receiver_ = select_objects(shapes, settings_.receivers, "receiver");
    occluders = select_occluders(shapes, settings_.occluders, receiver_);
  }
  return occluders;
}

glm::mat4 ProjectiveShadow::perspective_frustum(const ShadowLight& light, glm::vec3 lower,
                                                glm::vec3 upper) {
  glm::vec3 forward;
  float half_angle;
  if (light.has_cone()) {
    forward = glm::normalize(light.direction);
    half_angle = std::min(light.cone_half_angle_rad, 0.5f * kMaxFieldOfView);
  } else {
    forward = 0.5f * (lower + upper) - light.position;
    forward = glm::length(forward) > 0.0f ? glm::normalize(forward) : glm::vec3(0, -1, 0);
    half_angle = bounding_half_angle(light.position, forward, lower, upper);
  }
  const glm::mat4 light_from_world =
      glm::lookAt(light.position, light.position + forward, axis_not_parallel_to(forward));
  const glm::mat4 clip_from_light =
      glm::perspective(2.0f * half_angle, 1.0f, 1e-3f, 1e3f);  // depth unused
  return clip_from_light * light_from_world;
}

float ProjectiveShadow::bounding_half_angle(const glm::vec3& eye, const glm::vec3& forward,
                                            glm::vec3 lower, glm::vec3 upper) {
  // The narrowest square frustum around the box: its corners' largest angle off the axis
  // towards the box's centre, in x and y of the light's view.
  const glm::mat4 view = glm::lookAt(eye, eye + forward, axis_not_parallel_to(forward));
  float max_tan = 0.0f;
  bool behind = false;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 v = glm::vec3(view * glm::vec4(box_corner(lower, upper, corner), 1.0f));
    if (!(v.z < 0.0f)) {
      behind = true;
      continue;
    }
    max_tan = std::max({max_tan, std::abs(v.x / v.z), std::abs(v.y / v.z)});
  }
  // At least a milliradian: a box seen as a point still gets a frustum.
  const float half_angle = std::max(std::atan(max_tan * 1.001f), 1e-3f);
  if (behind || half_angle > 0.5f * kMaxFieldOfView) {
    warnings_.push_back(
        "projective shadows: the occluders reach or surround the light; the image covers "
        "only a 160-degree cone towards them");
    return 0.5f * kMaxFieldOfView;
  }
  return half_angle;
}

void ProjectiveShadow::render_image(const EmbreeScene& occluders, const ShadowLight& light,
                                    glm::vec3 lower, glm::vec3 upper) {
  const glm::mat4 world_from_clip = glm::inverse(clip_from_world_);
  const int n = resolution_;
  light_view_rays_ = static_cast<uint64_t>(n) * n;
  render_light_view(n, [&](int i, int j, glm::vec2 ndc) {
    Ray ray;
    if (light.directional) {
      glm::vec4 near = world_from_clip * glm::vec4(ndc.x, ndc.y, -1.0f, 1.0f);
      ray.origin = glm::vec3(near) / near.w;
      // Start before the occluders: back along the light by the bounds' size.
      ray.direction = glm::normalize(light.direction);
      ray.origin -= ray.direction * (2.0f * glm::length(upper - lower) + 1.0f);
    } else {
      glm::vec4 far = world_from_clip * glm::vec4(ndc.x, ndc.y, 1.0f, 1.0f);
      ray.origin = light.position;
      ray.direction = glm::normalize(glm::vec3(far) / far.w - light.position);
    }
    ray.tmin = 0.0f;
    ray.tmax = kInfinity;
    if (occluders.occluded(ray)) image_[static_cast<size_t>(j) * n + i] = 1;
  });
}

float ProjectiveShadow::coverage(float x, float y) const {
  const int n = resolution_;
  const float fx = x - 0.5f, fy = y - 0.5f;  // texel centres at half-integers
  const int i0 = static_cast<int>(std::floor(fx)), j0 = static_cast<int>(std::floor(fy));
  const float tx = fx - i0, ty = fy - j0;
  auto at = [&](int i, int j) {
    i = std::clamp(i, 0, n - 1);
    j = std::clamp(j, 0, n - 1);
    return static_cast<float>(image_[static_cast<size_t>(j) * n + i]);
  };
  return (1.0f - ty) * ((1.0f - tx) * at(i0, j0) + tx * at(i0 + 1, j0)) +
         ty * ((1.0f - tx) * at(i0, j0 + 1) + tx * at(i0 + 1, j0 + 1));
}

float ProjectiveShadow::visibility_at(const ShadingPoint& point, const LightSample& /*sample*/,
                                      ShadowQueryStats& /*stats*/) const {
  if (point.geometry_id >= receiver_.size() || !receiver_[point.geometry_id]) return 1.0f;
  const glm::vec4 clip = clip_from_world_ * glm::vec4(point.position, 1.0f);
  if (!(clip.w > 0.0f)) return 1.0f;  // behind the light: no anti-shadow
  const glm::vec2 ndc = glm::vec2(clip) / clip.w;
  if (!(std::abs(ndc.x) <= 1.0f && std::abs(ndc.y) <= 1.0f)) return 1.0f;
  const float scale = 0.5f * resolution_;
  return 1.0f - coverage((ndc.x + 1.0f) * scale, (ndc.y + 1.0f) * scale);
}

TechniqueStats ProjectiveShadow::stats() const {
  TechniqueStats stats;
  stats.memory_bytes = image_.size() * sizeof(image_[0]);
  stats.light_view_rays = light_view_rays_;
  stats.warnings = warnings_;
  return stats;
}

}  // namespace mapray
