#include "renderer/materials/mirror_material.h"

#include "renderer/core/ray.h"
#include "renderer/scene/value_checks.h"

namespace mapray {

namespace {

void read_reflection(TableReader& r, const std::vector<std::string>& envmap_names,
                     MirrorMaterialDesc& mirror) {
  mirror.reflection_loc = r.loc();
  mirror.reflection = r.required_choice<ReflectionMethod>(
      "method", {{"ray", ReflectionMethod::kRay}, {"envmap", ReflectionMethod::kEnvmap}});
  if (mirror.reflection == ReflectionMethod::kEnvmap) {
    mirror.envmap = r.required_string("map");
    check_reference(r, "map", mirror.envmap, envmap_names, "environment map");
  } else if (r.get("map")) {
    // A traced reflection keeps the map named (a sweep or the reference switches methods).
    mirror.envmap = r.string("map", "");
    check_reference(r, "map", mirror.envmap, envmap_names, "environment map");
  }
  r.finish();
}

}  // namespace

std::shared_ptr<MaterialDesc> MirrorMaterialDesc::read(MaterialReading& reading) {
  TableReader& r = reading.table;
  auto desc = std::make_shared<MirrorMaterialDesc>();
  desc->reflectance = r.vec3("reflectance", desc->reflectance, Range::closed(0, 1));
  if (std::optional<TableReader> reflection = r.table("reflection"))
    read_reflection(*reflection, reading.envmap_names, *desc);
  return desc;
}

std::shared_ptr<const Material> MirrorMaterialDesc::make(const MaterialContext& context) const {
  auto mirror = std::make_shared<MirrorMaterial>(reflectance);
  // Its map is made once the objects exist (a capture renders them).
  if (reflection == ReflectionMethod::kEnvmap) context.reads_map(envmap, mirror);
  return mirror;
}

std::string MirrorMaterialDesc::reflection_map() const {
  return reflection == ReflectionMethod::kEnvmap ? envmap : std::string();
}

std::shared_ptr<const MaterialDesc> MirrorMaterialDesc::with_traced_reflections() const {
  if (reflection == ReflectionMethod::kRay) return nullptr;
  auto traced = std::make_shared<MirrorMaterialDesc>(*this);
  traced->reflection = ReflectionMethod::kRay;
  return traced;
}

namespace {

// `traced`, which met `hit`, reflected about its shading normal.
void reflect_ray(const SurfaceHit& hit, TracedRay& traced) {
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

}  // namespace

void MirrorMaterial::scatter(std::span<const SurfaceHit> hits, std::span<const uint32_t> which,
                             std::span<TracedRay> rays) const {
  for (const uint32_t i : which) reflect_ray(hits[i], rays[i]);
}

}  // namespace mapray
