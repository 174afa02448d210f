#include "shadows/planar_shadow.h"

#include <algorithm>
#include <cmath>

#include "shadows/object_selection.h"

namespace mapray {

namespace {

struct Plane {
  glm::vec3 normal{0.0f, 1.0f, 0.0f};  // unit, towards the light
  float offset = 0.0f;                 // normal . x on the plane
  float height(const glm::vec3& p) const { return glm::dot(normal, p) - offset; }
};

// The receiver's plane from its largest triangle; every vertex must lie on it.
Plane receiver_plane(const TriangleMesh& mesh, const std::string& name) {
  Plane plane;
  float best_area = 0.0f;
  glm::vec3 lower(kInfinity), upper(-kInfinity);
  for (const glm::vec3& p : mesh.positions) {
    lower = glm::min(lower, p);
    upper = glm::max(upper, p);
  }
  for (const glm::uvec3& t : mesh.triangles) {
    const glm::vec3 a = mesh.positions[t.x], b = mesh.positions[t.y], c = mesh.positions[t.z];
    const glm::vec3 n = glm::cross(b - a, c - a);
    const float area = glm::length(n);
    if (area > best_area) {
      best_area = area;
      plane.normal = n / area;
      plane.offset = glm::dot(plane.normal, a);
    }
  }
  if (!(best_area > 0.0f))
    throw ShadowSetupError("planar shadows: receiver '" + name + "' has no area");
  const float tolerance = 1e-4f * std::max(1.0f, glm::length(upper - lower));
  for (const glm::vec3& p : mesh.positions) {
    if (std::abs(plane.height(p)) > tolerance)
      throw ShadowSetupError("planar shadows: receiver '" + name + "' is not flat (a vertex lies " +
                             std::to_string(plane.height(p)) +
                             " off the plane of its largest triangle)");
  }
  return plane;
}

// Sutherland-Hodgman: the part of `polygon` where keep(p) >= 0 (keep is affine).
template <class Keep>
std::vector<glm::vec3> clip(const std::vector<glm::vec3>& polygon, Keep keep) {
  std::vector<glm::vec3> out;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const glm::vec3& a = polygon[i];
    const glm::vec3& b = polygon[(i + 1) % polygon.size()];
    const float ka = keep(a), kb = keep(b);
    if (ka >= 0.0f) out.push_back(a);
    if ((ka >= 0.0f) != (kb >= 0.0f)) out.push_back(a + (b - a) * (ka / (ka - kb)));
  }
  return out;
}

}  // namespace

PlanarShadow::PlanarShadow(const ShadowSettings& settings) : settings_(settings) {
  if (!settings_.receiver.empty()) settings_.receivers = {settings_.receiver};
}

std::string PlanarShadow::missing_keys(const ShadowSettings& settings) {
  return settings.receiver.empty() ? "planar shadows need 'receiver': the plane they fall on" : "";
}

void PlanarShadow::build(const ShadowBuildContext& context) {
  if (settings_.receivers.size() != 1)
    throw ShadowSetupError("planar shadows need exactly one receiver plane");
  const std::string& name = settings_.receivers.front();
  receiver_ = select_objects(context.shapes, settings_.receivers, "receiver");
  for (size_t id = 0; id < context.shapes.size(); ++id) {
    if (!receiver_[id]) continue;
    if (context.shapes[id]->tessellated())
      throw ShadowSetupError("planar shadows: receiver '" + name + "' is not a plane");
  }
  const TriangleMesh receiver_mesh = selected_triangles(context.shapes, receiver_);
  Plane plane = receiver_plane(receiver_mesh, name);

  const ShadowLight& light = context.light;
  const bool directional = light.directional;
  const glm::vec3 travel = glm::normalize(light.direction);
  // Turn the plane's normal towards the light; a light in the plane (or shining along it)
  // casts nothing.
  const float side = directional ? -glm::dot(plane.normal, travel) : plane.height(light.position);
  if (side < 0.0f) {
    plane.normal = -plane.normal;
    plane.offset = -plane.offset;
  }
  const float light_height = directional ? 0.0f : std::abs(side);

  TriangleMesh projected;
  if (side != 0.0f) {
    const TriangleMesh occluders = selected_triangles(
        context.shapes, select_occluders(context.shapes, settings_.occluders, receiver_));
    // Above the plane and, for a point light, below the height where projection runs away.
    const float ceiling = light_height * (1.0f - 1.0f / kMaxProjectionScale);
    auto project = [&](const glm::vec3& v) {
      const float h = plane.height(v);
      if (directional) return v - travel * (h / glm::dot(plane.normal, travel));
      return light.position + (v - light.position) * (light_height / (light_height - h));
    };
    for (const glm::uvec3& t : occluders.triangles) {
      std::vector<glm::vec3> polygon = {occluders.positions[t.x], occluders.positions[t.y],
                                        occluders.positions[t.z]};
      polygon = clip(polygon, [&](const glm::vec3& p) { return plane.height(p); });
      if (!directional)
        polygon = clip(polygon, [&](const glm::vec3& p) { return ceiling - plane.height(p); });
      if (polygon.size() < 3) continue;
      const unsigned base = static_cast<unsigned>(projected.positions.size());
      for (const glm::vec3& p : polygon) projected.positions.push_back(project(p));
      for (unsigned k = 1; k + 1 < polygon.size(); ++k)
        projected.triangles.push_back({base, base + k, base + k + 1});
    }
  }
  projected_ = std::make_unique<EmbreeScene>(context.device);
  if (!projected.triangles.empty()) projected_->add_triangles(projected);
  projected_->commit();
  projected_triangles_ = projected.triangles.size();
}

float PlanarShadow::visibility_at(const ShadingPoint& point, const LightSample& /*sample*/,
                                  ShadowQueryStats& /*stats*/) const {
  if (point.geometry_id >= receiver_.size() || !receiver_[point.geometry_id]) return 1.0f;
  // Across the plane at the point: the projected triangles lie in it.
  const float reach = std::max(point.spawn_offset, 1e-5f * (1.0f + glm::length(point.position)));
  Ray ray;
  ray.origin = point.position + point.geometric_normal * reach;
  ray.direction = -point.geometric_normal;
  ray.tmin = 0.0f;
  ray.tmax = 2.0f * reach;
  return projected_->occluded(ray) ? 0.0f : 1.0f;
}

TechniqueStats PlanarShadow::stats() const {
  TechniqueStats stats;
  stats.memory_bytes = projected_ ? projected_->memory_bytes() : 0;
  stats.extra_primitives = projected_triangles_;
  return stats;
}

}  // namespace mapray
