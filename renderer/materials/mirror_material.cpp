#include "renderer/materials/mirror_material.h"

#include "renderer/core/ray.h"

namespace mapray {

void MirrorMaterial::scatter(const SurfaceHit& hit, TracedRay& traced) const {
  Ray& ray = traced.ray;
  Ray reflected;
  reflected.direction = glm::normalize(reflect(ray.direction, hit.shading_normal));
  reflected.origin = spawn_origin(hit.position, hit.geometric_normal, reflected.direction,
                                  spawn_offset(hit.position, hit.t));
  if (traced.diff.valid) {
    traced.diff = reflect_differential(ray, traced.diff, hit.dp, hit.shading_normal, hit.dn_dx,
                                       hit.dn_dy);
  }
  if (traced.cone.valid) {
    // The normal's turn per unit length across the footprint's minor axis, signed: it
    // turns with the step on a convex surface, against it on a concave one.
    float across = glm::length(hit.dp.dp_dy);
    float curvature = across > 0.0f ? glm::length(hit.dn_dy) / across : 0.0f;
    if (glm::dot(hit.dn_dy, hit.dp.dp_dy) < 0.0f) curvature = -curvature;
    traced.cone = reflect_cone(traced.cone, hit.t, curvature);
  }
  ray = reflected;
}

}  // namespace mapray
